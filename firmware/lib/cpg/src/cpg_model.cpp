// The CPG model from the parameter table (firmware/lib/params/schema/cpg.toml, docs/gait.md) and
// the robot model. No tuning constant is written here.
#include "bluefoot/cpg/cpg_model.h"

#include <cmath>

namespace bluefoot {
namespace cpg {

CpgModel cpg_model_from(const params::CpgParams& p, const RobotModel& robot) {
  CpgModel m{};
  m.convergence_rate_per_s = p.convergence_rate_per_s;
  m.amplitude_sq = p.amplitude_sq;
  m.max_radius = p.max_radius;
  m.min_radius = p.min_radius;
  m.coupling_per_s = p.coupling_per_s;
  m.shape_sharpness = p.shape_sharpness;
  m.duty_factor[static_cast<int>(Gait::kTrot)] = p.duty_factor_trot;
  m.duty_factor[static_cast<int>(Gait::kWalk)] = p.duty_factor_walk;
  for (int g = 0; g < kGaitCount; ++g) {
    for (int i = 0; i < kLegs; ++i) {
      m.phase_offset[g][i] = kGaitPhaseOffsets[g][i];
    }
  }
  m.gait_blend_time_s = p.gait_blend_time_s;
  m.frequency_min_hz = p.frequency_min_hz;
  m.frequency_per_speed_hz_per_mps = p.frequency_per_speed_hz_per_mps;
  m.frequency_max_hz = p.frequency_max_hz;
  m.turn_speed_radius_m = p.turn_speed_radius_m;
  m.reflex_slope_s_per_rad = p.reflex_slope_s_per_rad;
  m.reflex_threshold_radps = p.reflex_threshold_radps;
  m.reflex_frequency_gain = p.reflex_frequency_gain;
  m.reflex_amplitude_gain = p.reflex_amplitude_gain;
  for (int i = 0; i < kLegs; ++i) {
    m.hip_direction_xy[i][0] = std::cos(robot.leg_angle_rad[i]);
    m.hip_direction_xy[i][1] = std::sin(robot.leg_angle_rad[i]);
  }
  m.substeps = p.substeps;
  return m;
}

CpgModel cpg_default_model(const RobotModel& robot) {
  return cpg_model_from(params::kCpgDefaults, robot);
}

}  // namespace cpg
}  // namespace bluefoot
