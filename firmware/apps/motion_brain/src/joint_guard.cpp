#include "bluefoot/apps/motion_brain/joint_guard.h"

#include <cmath>

namespace bluefoot::apps {

JointGuard::JointGuard(const RobotModel& model, float margin_rad, float max_step_rad)
    : max_step_rad_(max_step_rad) {
  for (int k = 0; k < kJointCount; ++k) {
    const JointLimit& l = model.joint_limit[k % kJointsPerLeg];
    lo_[k] = l.min_rad + margin_rad;
    hi_[k] = l.max_rad - margin_rad;
    last_[k] = model.standing_q_rad[k % kJointsPerLeg];
  }
}

void JointGuard::seed(const float q_rad[kJointCount]) {
  for (int k = 0; k < kJointCount; ++k) {
    const float q = q_rad[k];
    if (std::isfinite(q)) {
      last_[k] = q < lo_[k] ? lo_[k] : (q > hi_[k] ? hi_[k] : q);
    }
  }
}

bool JointGuard::apply(const float in[kJointCount], float out[kJointCount]) {
  for (int k = 0; k < kJointCount; ++k) {
    if (!std::isfinite(in[k])) {
      ++counters_.non_finite;
      for (int j = 0; j < kJointCount; ++j) {
        out[j] = last_[j];
      }
      return false;
    }
  }
  for (int k = 0; k < kJointCount; ++k) {
    float q = in[k];
    if (q < lo_[k] || q > hi_[k]) {
      q = q < lo_[k] ? lo_[k] : hi_[k];
      ++counters_.range_clamps;
    }
    const float d = q - last_[k];
    if (d > max_step_rad_ || d < -max_step_rad_) {
      q = last_[k] + (d > 0.0f ? max_step_rad_ : -max_step_rad_);
      ++counters_.rate_clamps;
    }
    out[k] = q;
    last_[k] = q;
  }
  return true;
}

bool JointGuard::within_limits(const float q[kJointCount]) const {
  for (int k = 0; k < kJointCount; ++k) {
    if (!std::isfinite(q[k]) || q[k] < lo_[k] || q[k] > hi_[k]) {
      return false;
    }
  }
  return true;
}

}  // namespace bluefoot::apps
