// The lower brain's EXI side: what it accepts from the ground station and the RM48 (every check
// beyond the decoder's CRC), the scripts it routes, and the feedback it sends (Tables 5-6).
#include <cmath>

#include "bluefoot/apps/lower_brain/lower_brain_app.h"

namespace bluefoot::apps {

namespace {
constexpr size_t kReadChunk = 64;
constexpr int kMaxReadsPerStep = 16;  // bounded: at most 1 KiB per link per step
constexpr uint8_t kStateOnline = 2;
constexpr uint8_t kStateSuspended = 3;
constexpr uint8_t kSenderTm4c = 2;

bool script_byte_ok(char c) {
  const auto b = static_cast<uint8_t>(c);
  return (b >= 0x20 && b <= 0x7E) || b == '\t' || b == '\n' || b == '\r';
}

int16_t joint_field(const ax12::ServoState& s) {
  // A servo that never answered has no position yet (0 would read as a real, straight joint).
  if (s.lost || !s.seen) {
    return kJointLost;
  }
  const float v = std::round(s.position_rad * 1e4f);
  return static_cast<int16_t>(std::fmax(-32767.0f, std::fmin(32767.0f, v)));
}
}  // namespace

void LowerBrainApp::on_gs_frame(void* ctx, const exi::Frame& f) {
  static_cast<LowerBrainApp*>(ctx)->handle_gs(f);
}
void LowerBrainApp::on_rm48_frame(void* ctx, const exi::Frame& f) {
  static_cast<LowerBrainApp*>(ctx)->handle_rm48(f);
}

void LowerBrainApp::read_link(hal::Uart* uart, exi::StreamDecoder& dec, LinkCounters& c) {
  if (uart == nullptr) {
    return;
  }
  uint8_t chunk[kReadChunk];
  for (int i = 0; i < kMaxReadsPerStep; ++i) {
    const size_t n = uart->read(chunk, sizeof chunk);
    if (n == 0) {
      break;
    }
    c.bytes += static_cast<uint32_t>(n);
    dec.push(chunk, n);
  }
}

void LowerBrainApp::handle_gs(const exi::Frame& f) {
  exi::GsToTm4c p{};
  if (!exi::decode(f, &p)) {
    ++counters_.gs.wrong_type;
    return;
  }
  // Bits the schema leaves unused must be zero: a packet that sets them is not understood.
  if ((p.status.master_toggles & 0x7Cu) != 0 || (p.status.power_toggles & 0xC0u) != 0) {
    ++counters_.gs.out_of_range;
    return;
  }
  for (int i = 0; i < p.script_len; ++i) {
    if (!script_byte_ok(p.script[i])) {
      ++counters_.gs.bad_script;
      return;
    }
  }
  // Accepted: only now may it touch the link timer, the toggles or the scripts.
  ++counters_.gs.accepted;
  gs_heard_ = true;
  gs_last_us_ = now_us_;
  gs_master_ = p.status.master_toggles;
  const uint8_t state = p.status.master_toggles & 0x03u;
  estop_ = (p.status.master_toggles & 0x80u) != 0;
  if (state == kStateOnline && gs_prev_state_ != kStateOnline) {
    enable_pending_ = true;  // the explicit enable: a transition to online
  }
  gs_prev_state_ = state;
  gs_power_request_ = p.status.power_toggles & 0x3Fu;
  if (p.script_len > 0) {
    if (script_pending_) {
      ++counters_.scripts_dropped;
    }
    script_ = exi::Tm4cToRm48Script{};
    script_.script_len = p.script_len;
    for (int i = 0; i < p.script_len; ++i) {
      script_.script[i] = p.script[i];
    }
    script_pending_ = true;
  }
}

void LowerBrainApp::handle_rm48(const exi::Frame& f) {
  exi::Rm48ToTm4c p{};
  if (!exi::decode(f, &p)) {
    ++counters_.rm48.wrong_type;
    return;
  }
  float q[kJointCount];
  for (int k = 0; k < kJointCount; ++k) {
    q[k] = static_cast<float>(p.joint_command_100urad[k]) * 1e-4f;
    const JointLimit& lim = robot_.joint_limit[k % kJointsPerLeg];
    if (!(q[k] >= lim.min_rad && q[k] <= lim.max_rad)) {
      ++counters_.rm48.out_of_range;  // the whole packet is refused, the last targets stay
      return;
    }
  }
  ++counters_.rm48.accepted;
  rm48_heard_ = true;
  rm48_last_us_ = now_us_;
  for (int k = 0; k < kJointCount; ++k) {
    target_rad_[k] = q[k];
  }
  // The RM48's master state says what to do with them (protocol.md, master_toggles): online
  // drives them, suspended holds its last safe pose (also driven), offline or standby leaves the
  // servos without torque (the motion brain is off and its targets are not a pose).
  const uint8_t state = p.status.master_toggles & 0x03u;
  targets_valid_ = state == kStateOnline || state == kStateSuspended;
}

exi::StatusVector LowerBrainApp::status_vector() const {
  exi::StatusVector s{};
  s.master_toggles = gs_master_;  // routed from the ground station
  s.power_toggles = out_.power_on;
  const float v = std::fmin(battery_[0].volts(), battery_[1].volts());
  s.battery_voltage_dV = static_cast<uint8_t>(std::fmax(0.0f, std::fmin(255.0f, v * 10.0f + 0.5f)));
  s.power_faults = static_cast<uint8_t>((power_fault_.state() ? 0x3Fu : 0u) |
                                        ((battery_[0].low() || battery_[1].low()) ? 0x40u : 0u) |
                                        (gs_ok_ ? 0u : 0x80u));
  s.feedback_toggles = contacts_;
  s.network_info =
      static_cast<uint16_t>(kSenderTm4c | (gs_ok_ ? 0x100u : 0u) | (rm48_ok_ ? 0x200u : 0u));
  return s;
}

void LowerBrainApp::send_feedback() {
  uint8_t buf[exi::kMaxFrame];
  hal::Uart* rm48 = hal_.uart_for(hal::UartId::kMotionBrain);
  hal::Uart* gs = hal_.uart_for(hal::UartId::kGroundStation);
  if (script_pending_) {
    script_.status = status_vector();
    send(rm48, buf, exi::encode(script_, seq_rm48_++, buf, sizeof buf));
    ++counters_.scripts_routed;
    script_pending_ = false;
  }
  if (now_us_ >= next_rm48_fb_us_) {
    exi::Tm4cToRm48 p{};
    p.status = status_vector();
    for (int k = 0; k < kJointCount; ++k) {
      p.joint_position_100urad[k] = joint_field(bus_.servo(k));
    }
    send(rm48, buf, exi::encode(p, seq_rm48_++, buf, sizeof buf));
    ++counters_.feedback_rm48;
    next_rm48_fb_us_ = next_rm48_fb_us_ + model_.rm48_feedback_us > now_us_
                           ? next_rm48_fb_us_ + model_.rm48_feedback_us
                           : now_us_ + model_.rm48_feedback_us;
  }
  if (now_us_ >= next_gs_fb_us_) {
    exi::Tm4cToGs p{};
    p.status = status_vector();
    for (int k = 0; k < kJointCount; ++k) {
      p.joint_position_100urad[k] = joint_field(bus_.servo(k));
    }
    send(gs, buf, exi::encode(p, seq_gs_++, buf, sizeof buf));
    ++counters_.feedback_gs;
    next_gs_fb_us_ = next_gs_fb_us_ + model_.gs_feedback_us > now_us_
                         ? next_gs_fb_us_ + model_.gs_feedback_us
                         : now_us_ + model_.gs_feedback_us;
  }
}

}  // namespace bluefoot::apps
