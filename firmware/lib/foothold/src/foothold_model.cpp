// Default foothold model. The values and their sources are in docs/gait.md (parameter table);
// they move to firmware/lib/params/schema/foothold.toml when the parameter table lands.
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

FootholdModel foothold_default_model(const RobotModel& robot) {
  FootholdModel m{};
  // Standing pose reach: a1 + a2 (thigh level, shank down), the robot model's standing feet.
  foothold_set_nominal_feet(robot, robot.link_length_m[0] + robot.link_length_m[1], m);
  m.attraction_per_s2 = 900.0f;  // omega_n = 30 rad/s
  m.damping_per_s = 60.0f;       // 2 omega_n: critically damped
  m.disturbance_gain = 30.0f;
  m.stride_lead = 1.0f;
  m.step_height_min_m = 0.018f;
  m.step_height_per_speed_s = 0.15f;
  m.step_height_max_m = 0.045f;
  m.turn_speed_radius_m = 0.22f;
  m.early_touchdown_progress = 0.5f;
  m.max_speed_mps = 0.3f;
  m.max_turn_rate_radps = 1.0f;
  m.recenter_distance_m = 1.0f;
  return m;
}

}  // namespace foothold
}  // namespace bluefoot
