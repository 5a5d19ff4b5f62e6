// The foothold controller's model from the robot model and the parameter defaults.
#pragma once

#include "bluefoot/foothold/foothold_types.h"
#include "bluefoot/params/foothold_params.h"
#include "bluefoot/robot_model/robot_model.h"

namespace bluefoot {
namespace foothold {

/// The model from the parameters `p` (group "foothold" of the parameter table): the nominal feet
/// at p.stance_reach_m from each hip-yaw axis of `robot` along sigma_i.
FootholdModel foothold_model_from(const params::FootholdParams& p, const RobotModel& robot);

/// foothold_model_from(params::kFootholdDefaults, robot).
FootholdModel foothold_default_model(const RobotModel& robot);

/// Nominal feet for a given reach from the hip-yaw axes [m] (in the virtual-body frame, z = 0).
void foothold_set_nominal_feet(const RobotModel& robot, float stance_reach_m, FootholdModel& m);

/// The same model in another scalar (host tests run the algorithm in double against float).
template <typename T>
FootholdModelT<T> foothold_model_cast(const FootholdModel& m) {
  FootholdModelT<T> r;
  for (int i = 0; i < kLegs; ++i) {
    r.nominal_foot_m[i] = m.nominal_foot_m[i].cast<T>();
  }
  r.attraction_per_s2 = static_cast<T>(m.attraction_per_s2);
  r.damping_per_s = static_cast<T>(m.damping_per_s);
  r.guide_fraction = static_cast<T>(m.guide_fraction);
  r.disturbance_gain = static_cast<T>(m.disturbance_gain);
  r.stride_lead = static_cast<T>(m.stride_lead);
  r.step_height_min_m = static_cast<T>(m.step_height_min_m);
  r.step_height_per_speed_s = static_cast<T>(m.step_height_per_speed_s);
  r.step_height_max_m = static_cast<T>(m.step_height_max_m);
  r.turn_speed_radius_m = static_cast<T>(m.turn_speed_radius_m);
  r.early_touchdown_progress = static_cast<T>(m.early_touchdown_progress);
  r.max_speed_mps = static_cast<T>(m.max_speed_mps);
  r.max_turn_rate_radps = static_cast<T>(m.max_turn_rate_radps);
  r.recenter_distance_m = static_cast<T>(m.recenter_distance_m);
  return r;
}

}  // namespace foothold
}  // namespace bluefoot
