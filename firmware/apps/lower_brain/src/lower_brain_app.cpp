// The lower brain's tick: links in, inputs, safety, power and torque out, the servo bus,
// feedback out (the EXI handlers and the feedback packets are in lower_brain_links.cpp).
#include "bluefoot/apps/lower_brain/lower_brain_app.h"

namespace bluefoot::apps {

namespace {
constexpr hal::DigitalOut kSwitch[6] = {hal::DigitalOut::kLegPower1, hal::DigitalOut::kLegPower2,
                                        hal::DigitalOut::kLegPower3, hal::DigitalOut::kLegPower4,
                                        hal::DigitalOut::kAuxPower1, hal::DigitalOut::kAuxPower2};
constexpr size_t kBusReadChunk = 64;
}  // namespace

LowerBrainApp::LowerBrainApp(const hal::Hal& hal, const LowerBrainModel& model,
                             const RobotModel& robot, bool after_watchdog_reset)
    : hal_(hal),
      model_(model),
      robot_(robot),
      bus_(model.bus, robot.servo),
      safety_(model.power_off_delay_us),
      gs_decoder_(&LowerBrainApp::on_gs_frame, this),
      rm48_decoder_(&LowerBrainApp::on_rm48_frame, this),
      power_fault_(model.power_fault_debounce_us, false),
      battery_{BatteryMonitor(model.battery_filter_tau_s, model.battery_low_V,
                              model.battery_recover_V, model.battery_trip_us),
               BatteryMonitor(model.battery_filter_tau_s, model.battery_low_V,
                              model.battery_recover_V, model.battery_trip_us)} {
  for (Debounced& f : feet_) {
    f = Debounced(model.foot_debounce_us, false);
  }
  // Power-up and every reset start here: switches off, torque off (the port drove the pins off
  // before the application existed; this makes it the application's state too).
  if (hal_.gpio != nullptr) {
    for (hal::DigitalOut o : kSwitch) {
      hal_.gpio->write(o, false);
    }
  }
  if (after_watchdog_reset) {
    safety_.report(kCauseWatchdog, hal_.clock != nullptr ? hal_.clock->now_us() : 0U);
  }
}

void LowerBrainApp::step() {
  now_us_ = hal_.clock->now_us();
  const uint32_t dt_us = started_ ? static_cast<uint32_t>(now_us_ - last_step_us_) : model_.tick_us;
  last_step_us_ = now_us_;
  started_ = true;
  ++counters_.steps;
  read_link(hal_.uart_for(hal::UartId::kGroundStation), gs_decoder_, counters_.gs);
  read_link(hal_.uart_for(hal::UartId::kMotionBrain), rm48_decoder_, counters_.rm48);
  read_inputs(dt_us);
  run_safety();
  poll_bus();
  send_feedback();
}

void LowerBrainApp::read_inputs(uint32_t dt_us) {
  if (hal_.gpio != nullptr) {
    uint8_t c = 0;
    for (int leg = 0; leg < kLegCount; ++leg) {
      const auto pin =
          static_cast<hal::DigitalIn>(static_cast<int>(hal::DigitalIn::kFootContact1) + leg);
      c = static_cast<uint8_t>(c |
                               (feet_[leg].update(hal_.gpio->read(pin), dt_us) ? 1u << leg : 0u));
    }
    contacts_ = c;
    power_fault_.update(hal_.gpio->read(hal::DigitalIn::kPowerFault), dt_us);
  }
  if (hal_.adc != nullptr && model_.adc_divider > 0.0f) {
    battery_[0].update(
        hal_.adc->read_pin_volts(hal::AnalogIn::kBatteryComputeNet) / model_.adc_divider, dt_us);
    battery_[1].update(
        hal_.adc->read_pin_volts(hal::AnalogIn::kBatteryMotorNet) / model_.adc_divider, dt_us);
  }
}

void LowerBrainApp::run_safety() {
  gs_ok_ = gs_heard_ && now_us_ - gs_last_us_ <= model_.gs_link_timeout_us;
  rm48_ok_ = rm48_heard_ && now_us_ - rm48_last_us_ <= model_.rm48_link_timeout_us;
  const bool low = battery_[0].low() || battery_[1].low();
  const auto bit = [](bool on, uint8_t cause) { return on ? cause : uint8_t{0}; };
  const auto causes = static_cast<uint8_t>(
      bit(low, kCauseLowBattery) | bit(power_fault_.state(), kCausePowerFault) |
      bit(!gs_ok_, kCauseGsLinkLost) | bit(!rm48_ok_, kCauseRm48LinkLost) |
      bit(estop_, kCauseEstop));
  const SafetyState before = safety_.state();
  const SafetyInputs in{causes, enable_pending_, gs_power_request_, targets_valid_ && rm48_ok_};
  enable_pending_ = false;
  out_ = safety_.update(in, now_us_);
  if (before == SafetyState::kArmed && safety_.state() != SafetyState::kArmed) {
    gs_prev_state_ = 2;  // the operator must command online again (a fresh transition)
  }
  // Torque first (the bus sends Torque Enable 0 on its next transaction), then the switches.
  bus_.set_torque(out_.torque_on);
  if (out_.torque_on) {
    for (int k = 0; k < kJointCount; ++k) {
      bus_.set_goal_rad(k, target_rad_[k]);
    }
  }
  if (hal_.gpio != nullptr) {
    for (int ch = 0; ch < 6; ++ch) {
      hal_.gpio->write(kSwitch[ch], (out_.power_on & (1u << ch)) != 0);
    }
  }
  // A servo lost while its leg is powered is reported upstream (it holds nothing, the others
  // hold the pose); an unpowered leg's servos are silent by design.
  uint16_t lost = 0;
  for (int k = 0; k < kJointCount; ++k) {
    const bool powered = (out_.power_on & (1u << (k / kJointsPerLeg))) != 0;
    lost = static_cast<uint16_t>(lost | (powered && bus_.servo(k).lost ? 1u << k : 0u));
  }
  if ((lost & ~lost_reported_) != 0) {
    safety_.report(kCauseServoLost, now_us_);
  }
  lost_reported_ = lost;
}

void LowerBrainApp::poll_bus() {
  hal::Uart* uart = hal_.uart_for(hal::UartId::kServoBus);
  if (uart == nullptr || hal_.clock == nullptr) {
    return;
  }
  ++counters_.bus_polls;
  uint8_t rx[kBusReadChunk];
  const size_t n = uart->read(rx, sizeof rx);
  uint8_t tx[ax12::BusScheduler::kMaxTxBytes];
  const size_t m = bus_.step(hal_.clock->now_us(), rx, n, tx, sizeof tx);
  if (m != 0) {
    send(uart, tx, m);
  }
}

void LowerBrainApp::send(hal::Uart* uart, const uint8_t* frame, size_t n) {
  if (uart == nullptr || n == 0) {
    return;
  }
  const size_t w = uart->write(frame, n);
  counters_.tx_refused += static_cast<uint32_t>(n - w);
}

}  // namespace bluefoot::apps
