// Default CPG model. The values and their sources are in docs/gait.md (parameter table); they
// move to firmware/lib/params/schema/cpg.toml when the parameter table lands.
#include "bluefoot/cpg/cpg_model.h"

#include <cmath>

namespace bluefoot {
namespace cpg {

CpgModel cpg_default_model(const RobotModel& robot) {
  CpgModel m{};
  m.convergence_rate_per_s = 4.0f;
  m.amplitude_sq = 1.0f;
  m.max_radius = 5.0f;
  m.coupling_per_s = 2.0f;
  m.shape_sharpness = 10.0f;
  m.duty_factor[static_cast<int>(Gait::kTrot)] = 0.5f;
  m.duty_factor[static_cast<int>(Gait::kWalk)] = 0.75f;
  for (int g = 0; g < kGaitCount; ++g) {
    for (int i = 0; i < kLegs; ++i) {
      m.phase_offset[g][i] = kGaitPhaseOffsets[g][i];
    }
  }
  m.gait_blend_time_s = 2.0f;
  m.frequency_min_hz = 0.6f;
  m.frequency_per_speed_hz_per_mps = 5.0f;
  m.frequency_max_hz = 2.0f;
  m.turn_speed_radius_m = 0.22f;
  m.reflex_slope_s_per_rad = 15.0f;
  m.reflex_threshold_radps = 0.4f;
  m.reflex_frequency_gain = 0.5f;
  m.reflex_amplitude_gain = 0.5f;
  for (int i = 0; i < kLegs; ++i) {
    m.hip_direction_xy[i][0] = std::cos(robot.leg_angle_rad[i]);
    m.hip_direction_xy[i][1] = std::sin(robot.leg_angle_rad[i]);
  }
  m.substeps = 4;
  return m;
}

}  // namespace cpg
}  // namespace bluefoot
