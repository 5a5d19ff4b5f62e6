// The foothold model from the parameter table (firmware/lib/params/schema/foothold.toml,
// docs/gait.md) and the robot model. No tuning constant is written here.
#include "bluefoot/foothold/foothold_model.h"

#include <cmath>

namespace bluefoot {
namespace foothold {

void foothold_set_nominal_feet(const RobotModel& robot, float stance_reach_m, FootholdModel& m) {
  for (int i = 0; i < kLegs; ++i) {
    const float r = robot.hip_offset_m + stance_reach_m;
    m.nominal_foot_m[i] =
        Vec3f(r * std::cos(robot.leg_angle_rad[i]), r * std::sin(robot.leg_angle_rad[i]), 0.0f);
  }
}

FootholdModel foothold_model_from(const params::FootholdParams& p, const RobotModel& robot) {
  FootholdModel m{};
  foothold_set_nominal_feet(robot, p.stance_reach_m, m);
  m.attraction_per_s2 = p.attraction_per_s2;
  m.damping_per_s = p.damping_per_s;
  m.guide_fraction = p.guide_fraction;
  m.disturbance_gain = p.disturbance_gain;
  m.stride_lead = p.stride_lead;
  m.step_height_min_m = p.step_height_min_m;
  m.step_height_per_speed_s = p.step_height_per_speed_s;
  m.step_height_max_m = p.step_height_max_m;
  m.turn_speed_radius_m = p.turn_speed_radius_m;
  m.early_touchdown_progress = p.early_touchdown_progress;
  m.max_speed_mps = p.max_speed_mps;
  m.max_turn_rate_radps = p.max_turn_rate_radps;
  m.recenter_distance_m = p.recenter_distance_m;
  return m;
}

FootholdModel foothold_default_model(const RobotModel& robot) {
  return foothold_model_from(params::kFootholdDefaults, robot);
}

}  // namespace foothold
}  // namespace bluefoot
