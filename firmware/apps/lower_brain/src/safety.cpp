#include "bluefoot/apps/lower_brain/safety.h"

namespace bluefoot::apps {

const char* safety_cause_name(uint8_t cause) {
  switch (cause) {
    case kCauseLowBattery:
      return "low_battery";
    case kCausePowerFault:
      return "power_fault";
    case kCauseGsLinkLost:
      return "gs_link_lost";
    case kCauseRm48LinkLost:
      return "rm48_link_lost";
    case kCauseServoLost:
      return "servo_lost";
    case kCauseWatchdog:
      return "watchdog";
    case kCauseEstop:
      return "estop";
    default:
      return "none";
  }
}

const char* safety_action_name(SafetyAction a) {
  switch (a) {
    case SafetyAction::kTorqueOff:
      return "torque_off";
    case SafetyAction::kPowerOff:
      return "power_off";
    case SafetyAction::kEnable:
      return "enable";
    case SafetyAction::kReport:
      return "report";
  }
  return "report";
}

void Safety::log(uint64_t t, uint8_t cause, SafetyAction a) {
  log_[total_ % kLogSize] = SafetyEvent{t, cause, a};
  ++total_;
}

const SafetyEvent& Safety::event(int i) const {
  const uint32_t first = total_ < kLogSize ? 0U : total_ - kLogSize;
  return log_[(first + static_cast<uint32_t>(i)) % kLogSize];
}

SafetyOutputs Safety::update(const SafetyInputs& in, uint64_t now_us) {
  // Report-only causes never stop the robot.
  const uint8_t stopping =
      static_cast<uint8_t>(in.active_causes & ~(kCauseServoLost | kCauseWatchdog));
  switch (state_) {
    case SafetyState::kArmed:
      if (stopping != 0) {
        // Torque off now; one event per cause, lowest bit first (deterministic order).
        tripped_ = stopping;
        for (uint8_t bit = 1; bit != 0; bit = static_cast<uint8_t>(bit << 1)) {
          if ((stopping & bit) != 0) {
            log(now_us, bit, SafetyAction::kTorqueOff);
          }
        }
        power_held_ = in.power_request;
        stop_start_us_ = now_us;
        state_ = SafetyState::kStopping;
        break;
      }
      return SafetyOutputs{in.targets_valid && (in.power_request & 0x0Fu) != 0, in.power_request};
    case SafetyState::kStopping:
      tripped_ = static_cast<uint8_t>(tripped_ | stopping);
      break;
    case SafetyState::kSafe:
      if (in.enable_command) {
        if (stopping == 0) {
          state_ = SafetyState::kArmed;
          tripped_ = 0;
          log(now_us, 0, SafetyAction::kEnable);
          return SafetyOutputs{in.targets_valid && (in.power_request & 0x0Fu) != 0,
                               in.power_request};
        }
        ++refused_enables_;
      }
      return SafetyOutputs{false, 0};
  }
  // Stopping: torque is off; power goes off once the torque-off has had time to reach the bus.
  if (now_us - stop_start_us_ >= power_off_delay_us_) {
    for (uint8_t bit = 1; bit != 0; bit = static_cast<uint8_t>(bit << 1)) {
      if ((tripped_ & bit) != 0) {
        log(now_us, bit, SafetyAction::kPowerOff);
      }
    }
    state_ = SafetyState::kSafe;
    power_held_ = 0;
    return SafetyOutputs{false, 0};
  }
  return SafetyOutputs{false, static_cast<uint8_t>(power_held_ & in.power_request)};
}

}  // namespace bluefoot::apps
