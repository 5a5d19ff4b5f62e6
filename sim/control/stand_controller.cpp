#include "control/stand_controller.h"

#include <algorithm>

#include "bluefoot/kinematics/kinematics.h"

namespace bluefoot::sim {

StandControllerConfig stand_config_from(const params::StandParams& p) {
  StandControllerConfig c{};
  c.sit_s = static_cast<double>(p.sit_s);
  c.rise_s = static_cast<double>(p.rise_s);
  c.sit_height_m = static_cast<double>(p.sit_height_m);
  c.stand_height_m = static_cast<double>(p.stand_height_m);
  c.foot_radius_m = static_cast<double>(p.foot_radius_m);
  return c;
}

StandController::StandController(const RobotModel& model, const StandControllerConfig& config)
    : model_(model), config_(config) {
  if (config_.stand_height_m <= 0.0) {
    config_.stand_height_m = static_cast<double>(model_.standing_height_m);
  }
}

double StandController::height_at(double t_s) const {
  const double u = std::clamp((t_s - config_.sit_s) / config_.rise_s, 0.0, 1.0);
  const double s = u * u * (3.0 - 2.0 * u);  // smoothstep: zero velocity at both ends
  return config_.sit_height_m + s * (config_.stand_height_m - config_.sit_height_m);
}

std::array<double, kJointCount> StandController::goals(double t_s, uint8_t* ik_status) const {
  const double h = height_at(t_s);
  // The foot centre sits one foot radius above the contact plane.
  const double z = -(h - static_cast<double>(model_.foot.radius_m));
  const Vec3T<double> p_hip(config_.foot_radius_m, 0.0, z);
  const double gamma = -0.5 * M_PI;  // foot link vertical
  std::array<double, kJointCount> q{};
  uint8_t status = 0;
  for (int leg = 0; leg < kLegCount; ++leg) {
    const IkResultT<double> r = leg_ik_hip<double>(model_, p_hip, gamma);
    status = static_cast<uint8_t>(status | r.status);
    for (int j = 0; j < kJointsPerLeg; ++j) {
      q[static_cast<size_t>(leg * kJointsPerLeg + j)] = r.q_rad[j];
    }
  }
  if (ik_status != nullptr) {
    *ik_status = status;
  }
  return q;
}

}  // namespace bluefoot::sim
