// Joint angle <-> AX-12A goal/present position units (e-Manual: 0..1023 over 300 deg), from the
// ServoModel. q = 0 is `center_step`; positive q is increasing position (the servo's CCW). Every
// servo of the model is mounted this way; a per-servo calibration would add a sign and an offset
// here.
#pragma once

#include <cmath>
#include <cstdint>

#include "bluefoot/robot_model/robot_model.h"

namespace bluefoot {

/// Goal position for joint angle q_rad, rounded and clamped to 0..position_steps-1. A NaN angle
/// gives center_step, so no NaN ever reaches a servo; +-inf clamp to the ends.
inline std::uint16_t servo_position_from_rad(const ServoModel& s, float q_rad) {
  if (std::isnan(q_rad)) {
    return static_cast<std::uint16_t>(s.center_step);
  }
  const float max_step = static_cast<float>(s.position_steps - 1);
  float steps = std::round(q_rad / s.rad_per_step) + static_cast<float>(s.center_step);
  steps = std::fmin(max_step, std::fmax(0.0f, steps));
  return static_cast<std::uint16_t>(steps);
}

/// Joint angle [rad] of a present/goal position value (values above the range are clamped).
inline float servo_rad_from_position(const ServoModel& s, std::uint16_t position) {
  const std::int32_t p = position < s.position_steps ? position : s.position_steps - 1;
  return static_cast<float>(p - s.center_step) * s.rad_per_step;
}

}  // namespace bluefoot
