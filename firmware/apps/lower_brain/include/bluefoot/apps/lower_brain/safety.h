// The lower brain's safety routine (thesis 3.1.1; docs/lower_brain.md "Safety"): a plain state
// machine over plain inputs. Any active cause while armed turns the servo torque off at once and
// the leg power off power_off_delay_us later; from the safe state only an explicit enable
// command from the ground station arms again, and only while no cause is active. It starts safe
// (power-up and every reset, including the watchdog's).
#pragma once

#include <cstdint>

namespace bluefoot::apps {

/// Why the safety routine acted (bits, so several can be active at once).
enum SafetyCause : uint8_t {
  kCauseLowBattery = 1u << 0,
  kCausePowerFault = 1u << 1,
  kCauseGsLinkLost = 1u << 2,
  kCauseRm48LinkLost = 1u << 3,
  kCauseServoLost = 1u << 4,  ///< reported only: the robot holds its pose with the others
  kCauseWatchdog = 1u << 5,   ///< the last reset was the watchdog's (reported at start-up)
  kCauseEstop = 1u << 6,      ///< the ground station's emergency-stop bit
};
/// "low_battery", "power_fault", "gs_link_lost", "rm48_link_lost", "servo_lost", "watchdog",
/// "estop" for a single bit; "none" otherwise.
const char* safety_cause_name(uint8_t cause);

enum class SafetyAction : uint8_t { kTorqueOff, kPowerOff, kEnable, kReport };
/// "torque_off", "power_off", "enable", "report".
const char* safety_action_name(SafetyAction a);

struct SafetyEvent {
  uint64_t time_us;
  uint8_t cause;  ///< one SafetyCause bit (kEnable: 0)
  SafetyAction action;
};

enum class SafetyState : uint8_t { kSafe, kArmed, kStopping };

struct SafetyInputs {
  uint8_t active_causes;  ///< SafetyCause bits true now (servo_lost and watchdog excluded)
  bool enable_command;    ///< the ground station's explicit enable (an edge, once)
  uint8_t power_request;  ///< switch channels the ground station wants on (bit k: channel k+1)
  bool targets_valid;     ///< fresh joint targets from the RM48 exist
};

struct SafetyOutputs {
  bool torque_on;
  uint8_t power_on;  ///< switch channels to turn on (bit k: channel k+1)
};

class Safety {
 public:
  static constexpr int kLogSize = 32;

  explicit Safety(uint32_t power_off_delay_us) : power_off_delay_us_(power_off_delay_us) {}

  SafetyOutputs update(const SafetyInputs& in, uint64_t now_us);
  /// Adds a report-only event (servo_lost, watchdog).
  void report(uint8_t cause, uint64_t now_us) { log(now_us, cause, SafetyAction::kReport); }

  SafetyState state() const { return state_; }
  /// Causes that tripped the last stop (cleared by the next enable).
  uint8_t tripped_causes() const { return tripped_; }
  /// Events, oldest first: event(0) .. event(event_count() - 1); the oldest are overwritten
  /// after kLogSize (events_total() counts all).
  int event_count() const { return total_ < kLogSize ? static_cast<int>(total_) : kLogSize; }
  const SafetyEvent& event(int i) const;
  uint32_t events_total() const { return total_; }
  /// Enable commands refused because a cause was still active.
  uint32_t refused_enables() const { return refused_enables_; }

 private:
  void log(uint64_t t, uint8_t cause, SafetyAction a);

  uint32_t power_off_delay_us_;
  SafetyState state_ = SafetyState::kSafe;
  uint8_t tripped_ = 0;
  uint8_t power_held_ = 0;  ///< channels left on while stopping
  uint64_t stop_start_us_ = 0;
  SafetyEvent log_[kLogSize] = {};
  uint32_t total_ = 0;
  uint32_t refused_enables_ = 0;
};

}  // namespace bluefoot::apps
