#include "bluefoot/apps/hal_demo/hal_demo_app.h"

#include "bluefoot/exi/packets.h"

namespace bluefoot::apps {

namespace {
constexpr int kJoints = 16;
constexpr size_t kReadChunk = 64;     // bytes read per call
constexpr int kMaxReadsPerStep = 16;  // bounded loop: at most 1 KiB per step
}  // namespace

int16_t demo_pattern(uint8_t seq, int j, DemoRole sender) {
  const int base = sender == DemoRole::kLowerBrain ? 1000 : -1000;
  return static_cast<int16_t>(base + 100 * j + seq);
}

HalDemoApp::HalDemoApp(const hal::Hal& hal, DemoRole role, float divider)
    : hal_(hal),
      role_(role),
      divider_(divider),
      uart_(hal.uart_for(role == DemoRole::kLowerBrain ? hal::UartId::kMotionBrain
                                                       : hal::UartId::kLowerBrain)),
      decoder_(&HalDemoApp::on_frame, this) {}

void HalDemoApp::on_frame(void* context, const exi::Frame& frame) {
  static_cast<HalDemoApp*>(context)->handle(frame);
}

void HalDemoApp::handle(const exi::Frame& frame) {
  if (role_ == DemoRole::kMotionBrain) {
    exi::Tm4cToRm48 p{};
    if (!exi::decode(frame, &p)) {
      ++counters_.wrong_type;
      return;
    }
    ++counters_.frames_received;
    counters_.last_battery_dV = p.status.battery_voltage_dV;
    counters_.last_contacts = p.status.feedback_toggles;
    for (int j = 0; j < kJoints; ++j) {
      if (p.joint_position_100urad[j] != demo_pattern(frame.seq, j, DemoRole::kLowerBrain)) {
        ++counters_.content_errors;
        return;
      }
    }
  } else {
    exi::Rm48ToTm4c p{};
    if (!exi::decode(frame, &p)) {
      ++counters_.wrong_type;
      return;
    }
    ++counters_.frames_received;
    for (int j = 0; j < kJoints; ++j) {
      if (p.joint_command_100urad[j] != demo_pattern(frame.seq, j, DemoRole::kMotionBrain)) {
        ++counters_.content_errors;
        return;
      }
    }
  }
}

void HalDemoApp::send() {
  uint8_t buf[exi::kMaxFrame];
  size_t n = 0;
  if (role_ == DemoRole::kLowerBrain) {
    exi::Tm4cToRm48 p{};
    if (hal_.adc != nullptr && divider_ > 0.0f) {
      const float v = hal_.adc->read_pin_volts(hal::AnalogIn::kBatteryMotorNet) / divider_;
      const float dv = v * 10.0f + 0.5f;
      p.status.battery_voltage_dV = static_cast<uint8_t>(dv < 0.0f     ? 0.0f
                                                         : dv > 255.0f ? 255.0f
                                                                       : dv);
    }
    if (hal_.gpio != nullptr) {
      uint8_t contacts = 0;
      for (int leg = 0; leg < 4; ++leg) {
        const auto pin =
            static_cast<hal::DigitalIn>(static_cast<int>(hal::DigitalIn::kFootContact1) + leg);
        contacts = static_cast<uint8_t>(contacts | (hal_.gpio->read(pin) ? (1u << leg) : 0u));
      }
      p.status.feedback_toggles = contacts;
    }
    for (int j = 0; j < kJoints; ++j) {
      p.joint_position_100urad[j] = demo_pattern(seq_, j, role_);
    }
    n = exi::encode(p, seq_, buf, sizeof(buf));
  } else {
    exi::Rm48ToTm4c p{};
    for (int j = 0; j < kJoints; ++j) {
      p.joint_command_100urad[j] = demo_pattern(seq_, j, role_);
    }
    n = exi::encode(p, seq_, buf, sizeof(buf));
  }
  if (n == 0) {
    return;
  }
  const size_t accepted = uart_->write(buf, n);
  counters_.bytes_refused += static_cast<uint32_t>(n - accepted);
  ++counters_.frames_sent;
  seq_ = static_cast<uint8_t>(seq_ + 1);
  if (hal_.gpio != nullptr) {
    led_ = !led_;
    hal_.gpio->write(hal::DigitalOut::kStatusLed, led_);
  }
}

void HalDemoApp::step() {
  ++counters_.steps;
  if (uart_ == nullptr) {
    return;
  }
  uint8_t chunk[kReadChunk];
  for (int i = 0; i < kMaxReadsPerStep; ++i) {
    const size_t n = uart_->read(chunk, sizeof(chunk));
    if (n == 0) {
      break;
    }
    decoder_.push(chunk, n);
  }
  send();
}

}  // namespace bluefoot::apps
