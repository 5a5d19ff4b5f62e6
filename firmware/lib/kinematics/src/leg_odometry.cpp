#include "bluefoot/kinematics/leg_odometry.h"

#include <cmath>

#include "bluefoot/kinematics/leg_fk.h"

namespace bluefoot {

namespace {

bool finite_input(const float q_rad[kJointCount], const float rpy_rad[3]) {
  for (int k = 0; k < kJointCount; ++k) {
    if (!std::isfinite(q_rad[k]))
      return false;
  }
  return std::isfinite(rpy_rad[0]) && std::isfinite(rpy_rad[1]) && std::isfinite(rpy_rad[2]);
}

/// R f of every leg: the foot centre relative to the trunk origin, in O_0's axes.
void feet_world_axes(const RobotModel& model, const float q_rad[kJointCount],
                     const float rpy_rad[3], Vec3f out[kLegCount]) {
  TrunkPose trunk;  // at the origin: the feet relative to the trunk
  trunk.rpy_rad = Vec3f(rpy_rad[0], rpy_rad[1], rpy_rad[2]);
  for (int i = 0; i < kLegCount; ++i) {
    LegPoints pts;
    leg_fk_world<float>(model, i, trunk, &q_rad[kJointsPerLeg * i], pts);
    out[i] = pts.foot_m;
  }
}

}  // namespace

bool leg_odometry_start(const RobotModel& model, LegOdometryState& s,
                        const float q_rad[kJointCount], const float rpy_rad[3], uint8_t stance,
                        float ground_z_m, float fallback_height_m) {
  if (!finite_input(q_rad, rpy_rad)) {
    ++s.rejected;
    return false;
  }
  feet_world_axes(model, q_rad, rpy_rad, s.foot_m);
  float z_sum = 0.0f;
  int n = 0;
  for (int i = 0; i < kLegCount; ++i) {
    if ((stance >> i) & 1u) {
      z_sum += s.foot_m[i].z();
      ++n;
    }
  }
  const float height =
      n > 0 ? model.foot.radius_m - z_sum / static_cast<float>(n) : fallback_height_m;
  s.position_m = Vec3f(0.0f, 0.0f, ground_z_m + height);
  s.stance = stance;
  s.started = true;
  return true;
}

bool leg_odometry_update(const RobotModel& model, LegOdometryState& s,
                         const float q_rad[kJointCount], const float rpy_rad[3], uint8_t stance,
                         const Vec3f& fallback_velocity_mps, float dt_s) {
  if (!s.started || !finite_input(q_rad, rpy_rad) || !fallback_velocity_mps.allFinite() ||
      !std::isfinite(dt_s)) {
    ++s.rejected;
    return false;
  }
  Vec3f feet[kLegCount];
  feet_world_axes(model, q_rad, rpy_rad, feet);
  Vec3f d = Vec3f::Zero();
  int n = 0;
  const uint8_t both = static_cast<uint8_t>(stance & s.stance);
  for (int i = 0; i < kLegCount; ++i) {
    if ((both >> i) & 1u) {
      d += s.foot_m[i] - feet[i];
      ++n;
    }
  }
  if (n > 0) {
    s.position_m += d / static_cast<float>(n);
    ++s.leg_updates;
  } else {
    s.position_m += fallback_velocity_mps * dt_s;
    ++s.fallback_updates;
  }
  for (int i = 0; i < kLegCount; ++i)
    s.foot_m[i] = feet[i];
  s.stance = stance;
  return true;
}

}  // namespace bluefoot
