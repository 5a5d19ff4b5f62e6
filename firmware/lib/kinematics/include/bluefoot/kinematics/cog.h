// Centre of gravity, eq. 5.11, and the point masses behind it (eq. 5.10 uses them per leg).
#pragma once

#include "bluefoot/kinematics/leg_fk.h"

namespace bluefoot {

/// Where the trunk point mass m_b sits in O_0: p_b + R(theta_b) point_masses.trunk_com_m. (Eq. 5.11
/// puts m_b at p_b; the model's trunk COM is 30 mm above the hip plane.)
template <typename T>
Vec3T<T> trunk_mass_point_world(const RobotModel& model, const TrunkPoseT<T>& trunk) {
  const Vec3T<T> c(static_cast<T>(model.point_masses.trunk_com_m[0]),
                   static_cast<T>(model.point_masses.trunk_com_m[1]),
                   static_cast<T>(model.point_masses.trunk_com_m[2]));
  return trunk_transform<T>(trunk).apply(c);
}

/// The point masses of one leg in O_0 (eq. 5.11): servo j at p_{i,j}, bracket j at the midpoint of
/// link j (p_{i,5} = p_{i,e}), foot at p_{i,e}.
template <typename T>
void leg_mass_points_world(const RobotModel& model, int leg, const TrunkPoseT<T>& trunk,
                           const T q[kJointsPerLeg], LegMassPointsT<T>& out) {
  LegPointsT<T> pts;
  leg_fk_world<T>(model, leg, trunk, q, pts);
  const PointMasses& pm = model.point_masses;
  for (int j = 0; j < kJointsPerLeg; ++j) {
    const Vec3T<T>& next = (j + 1 < kJointsPerLeg) ? pts.joint_m[j + 1] : pts.foot_m;
    out.position_m[j] = pts.joint_m[j];
    out.mass_kg[j] = static_cast<T>(pm.joint_kg[j]);
    out.position_m[kJointsPerLeg + j] = T(0.5) * (pts.joint_m[j] + next);
    out.mass_kg[kJointsPerLeg + j] = static_cast<T>(pm.link_kg[j]);
  }
  out.position_m[2 * kJointsPerLeg] = pts.foot_m;
  out.mass_kg[2 * kJointsPerLeg] = static_cast<T>(pm.foot_kg);
}

/// Eq. 5.11: the robot's centre of gravity in O_0 [m]. q: 16 angles, leg-major.
/// total_mass_kg (optional) receives m_T.
template <typename T>
Vec3T<T> robot_cog_world(const RobotModel& model, const TrunkPoseT<T>& trunk,
                         const T q[kJointCount], T* total_mass_kg = nullptr) {
  const T m_b = static_cast<T>(model.point_masses.trunk_kg);
  Vec3T<T> moment = m_b * trunk_mass_point_world<T>(model, trunk);
  T m_t = m_b;
  for (int i = 0; i < kLegCount; ++i) {
    LegMassPointsT<T> leg;
    leg_mass_points_world<T>(model, i, trunk, q + kJointsPerLeg * i, leg);
    for (int k = 0; k < kLegMassPoints; ++k) {
      moment += leg.mass_kg[k] * leg.position_m[k];
      m_t += leg.mass_kg[k];
    }
  }
  if (total_mass_kg != nullptr) {
    *total_mass_kg = m_t;
  }
  return moment / m_t;
}

}  // namespace bluefoot
