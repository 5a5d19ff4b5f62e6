// The CPG's model from the robot model and the parameter defaults (docs/gait.md, parameter table).
#pragma once

#include "bluefoot/cpg/cpg_types.h"
#include "bluefoot/params/cpg_params.h"
#include "bluefoot/robot_model/robot_model.h"

namespace bluefoot {
namespace cpg {

/// The CPG model from the parameters `p` (group "cpg" of the parameter table), the gait phase
/// patterns of kGaitPhaseOffsets and the hip directions of `robot`'s sigma_i.
CpgModel cpg_model_from(const params::CpgParams& p, const RobotModel& robot);

/// cpg_model_from(params::kCpgDefaults, robot).
CpgModel cpg_default_model(const RobotModel& robot);

/// The same model in another scalar (host tests run the algorithm in double against float).
template <typename T>
CpgModelT<T> cpg_model_cast(const CpgModel& m) {
  CpgModelT<T> r;
  r.convergence_rate_per_s = static_cast<T>(m.convergence_rate_per_s);
  r.amplitude_sq = static_cast<T>(m.amplitude_sq);
  r.max_radius = static_cast<T>(m.max_radius);
  r.min_radius = static_cast<T>(m.min_radius);
  r.coupling_per_s = static_cast<T>(m.coupling_per_s);
  r.shape_sharpness = static_cast<T>(m.shape_sharpness);
  for (int g = 0; g < kGaitCount; ++g) {
    r.duty_factor[g] = static_cast<T>(m.duty_factor[g]);
    for (int i = 0; i < kLegs; ++i) {
      r.phase_offset[g][i] = static_cast<T>(m.phase_offset[g][i]);
    }
  }
  r.gait_blend_time_s = static_cast<T>(m.gait_blend_time_s);
  r.frequency_min_hz = static_cast<T>(m.frequency_min_hz);
  r.frequency_per_speed_hz_per_mps = static_cast<T>(m.frequency_per_speed_hz_per_mps);
  r.frequency_max_hz = static_cast<T>(m.frequency_max_hz);
  r.turn_speed_radius_m = static_cast<T>(m.turn_speed_radius_m);
  r.reflex_slope_s_per_rad = static_cast<T>(m.reflex_slope_s_per_rad);
  r.reflex_threshold_radps = static_cast<T>(m.reflex_threshold_radps);
  r.reflex_frequency_gain = static_cast<T>(m.reflex_frequency_gain);
  r.reflex_amplitude_gain = static_cast<T>(m.reflex_amplitude_gain);
  for (int i = 0; i < kLegs; ++i) {
    r.hip_direction_xy[i][0] = static_cast<T>(m.hip_direction_xy[i][0]);
    r.hip_direction_xy[i][1] = static_cast<T>(m.hip_direction_xy[i][1]);
  }
  r.substeps = m.substeps;
  return r;
}

}  // namespace cpg
}  // namespace bluefoot
