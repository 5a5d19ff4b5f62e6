// The last check before the servos: every joint target that leaves the RM48 goes through here.
// A non-finite target is refused (the caller goes to fault and holds the last safe pose); a
// finite one is clamped into the joint limits less a margin and rate-limited to what the servo
// can follow, and each clamp is counted.
#pragma once

#include <cstdint>

#include "bluefoot/robot_model/robot_model.h"

namespace bluefoot::apps {

struct JointGuardCounters {
  uint32_t range_clamps;  ///< targets moved inside the limits
  uint32_t rate_clamps;   ///< targets slowed to the largest step
  uint32_t non_finite;    ///< refused targets (NaN, inf)
};

class JointGuard {
 public:
  JointGuard(const RobotModel& model, float margin_rad, float max_step_rad);
  /// Seeds the last safe pose (e.g. from the joint feedback at start-up); non-finite or
  /// out-of-limit values are replaced by the clamped value or the model's standing pose.
  void seed(const float q_rad[kJointCount]);
  /// Checks `in` and writes the safe targets to `out`. False if any target was non-finite:
  /// `out` is then the last safe pose, unchanged.
  bool apply(const float in[kJointCount], float out[kJointCount]);
  const float* last_safe() const { return last_; }
  const JointGuardCounters& counters() const { return counters_; }
  /// True if `q` is finite and inside every joint limit (the property of every output).
  bool within_limits(const float q[kJointCount]) const;

 private:
  float lo_[kJointCount], hi_[kJointCount];
  float max_step_rad_;
  float last_[kJointCount];
  JointGuardCounters counters_{};
};

}  // namespace bluefoot::apps
