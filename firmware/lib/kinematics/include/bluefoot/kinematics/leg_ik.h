// Inverse position kinematics of one leg, eq. 4.10-4.11, derived from the FK of leg_fk.h
// (errata 3; derivation in docs/robot_model.md): one fixed branch (q3 <= 0, knee up, on every leg),
// total over all inputs. Unreachable targets are moved to the nearest point of the annulus on the
// same ray from the lateral-hip joint, joints are clamped to their limits, NaN/inf inputs give the
// standing pose; the result is always finite and its status says what happened.
#pragma once

#include <cmath>

#include "bluefoot/kinematics/leg_fk.h"

namespace bluefoot {
namespace ik_detail {

template <typename T>
bool finite3(const Vec3T<T>& v) {
  return std::isfinite(v(0)) && std::isfinite(v(1)) && std::isfinite(v(2));
}

template <typename T>
T wrap_pi(T a) {
  return std::remainder(a, static_cast<T>(2.0 * 3.14159265358979323846));
}

// Clamps a to the joint range of joint j, setting kIkJointLimit in status if it had to.
template <typename T>
T clamp_joint(const RobotModel& model, int j, T a, std::uint8_t& status) {
  const T lo = static_cast<T>(model.joint_limit[j].min_rad);
  const T hi = static_cast<T>(model.joint_limit[j].max_rad);
  if (a < lo) {
    status |= kIkJointLimit;
    return lo;
  }
  if (a > hi) {
    status |= kIkJointLimit;
    return hi;
  }
  return a;
}

template <typename T>
IkResultT<T> standing_result(const RobotModel& model) {
  IkResultT<T> res;
  for (int j = 0; j < kJointsPerLeg; ++j) {
    res.q_rad[j] = static_cast<T>(model.standing_q_rad[j]);
  }
  res.status = kIkInvalidInput;
  res.foot_m = leg_foot_hip<T>(model, res.q_rad);
  return res;
}

}  // namespace ik_detail

/// Reach of the ankle point (joint 4) from the lateral-hip joint (joint 2) on the IK branch:
/// [min, max] distance [m], set by the knee's range within q3 in [-pi, 0].
template <typename T>
void leg_ankle_reach(const RobotModel& model, T& min_m, T& max_m) {
  using std::cos;
  using std::sqrt;
  const T a2 = static_cast<T>(model.link_length_m[1]);
  const T a3 = static_cast<T>(model.link_length_m[2]);
  const T pi = static_cast<T>(3.14159265358979323846);
  const T q3_lo = std::fmax(static_cast<T>(model.joint_limit[2].min_rad), -pi);
  const T q3_hi = std::fmin(static_cast<T>(model.joint_limit[2].max_rad), T(0));
  min_m = sqrt(a2 * a2 + a3 * a3 + T(2) * a2 * a3 * cos(q3_lo));
  max_m = sqrt(a2 * a2 + a3 * a3 + T(2) * a2 * a3 * cos(q3_hi));
}

/// IK of one leg in its hip frame O_{i,0}: joint angles that put the foot at p_hip [m] with link 4
/// at angle gamma [rad] in the leg plane (gamma = q2 + q3 + q4; -pi/2 = foot link pointing down).
template <typename T>
IkResultT<T> leg_ik_hip(const RobotModel& model, const Vec3T<T>& p_hip, T gamma_rad) {
  using std::atan2;
  using std::cos;
  using std::sin;
  if (!ik_detail::finite3<T>(p_hip) || !std::isfinite(gamma_rad)) {
    return ik_detail::standing_result<T>(model);
  }
  const T a1 = static_cast<T>(model.link_length_m[0]);
  const T a2 = static_cast<T>(model.link_length_m[1]);
  const T a3 = static_cast<T>(model.link_length_m[2]);
  const T a4 = static_cast<T>(model.link_length_m[3]);
  std::uint8_t status = kIkOk;

  // Absurdly far targets are pulled in along their ray from the hip, so that nothing below can
  // overflow; they are out of reach either way.
  Vec3T<T> p = p_hip;
  const T far_m = T(1000);
  const T big = p.cwiseAbs().maxCoeff();
  if (big > far_m) {
    p *= far_m / big;
  }

  // Hip yaw: the leg plane contains the foot (eq. 4.11, psi_i). x = y = 0 gives q1 = 0.
  IkResultT<T> res;
  res.q_rad[0] = ik_detail::clamp_joint<T>(model, 0, atan2(p(1), p(0)), status);
  const T c1 = cos(res.q_rad[0]), s1 = sin(res.q_rad[0]);
  // Foot in the leg plane (projection if q1 was clamped), then the ankle point (zeta of 4.11)
  // relative to the lateral-hip joint.
  const T r = c1 * p(0) + s1 * p(1);
  const T cg = cos(gamma_rad), sg = sin(gamma_rad);
  T u = r - a1 - a4 * cg;
  T w = p(2) - a4 * sg;

  // Keep the ankle point inside the annulus the knee can reach, on the same ray.
  T d_min, d_max;
  leg_ankle_reach<T>(model, d_min, d_max);
  T d = std::hypot(u, w);
  if (d > d_max) {
    u *= d_max / d;
    w *= d_max / d;
    d = d_max;
    status |= kIkOutOfReach;
  } else if (d < d_min) {
    if (d > T(0)) {
      u *= d_min / d;
      w *= d_min / d;
    } else {
      u = T(0);  // no ray: reach straight down
      w = -d_min;
    }
    d = d_min;
    status |= kIkOutOfReach;
  }

  // Two-link solution in the leg plane, knee-up branch q3 <= 0 (law of cosines).
  T c3 = (d * d - a2 * a2 - a3 * a3) / (T(2) * a2 * a3);
  c3 = std::fmin(T(1), std::fmax(T(-1), c3));
  const T q3 = -std::acos(c3);
  const T q2 = atan2(w, u) - atan2(a3 * sin(q3), a2 + a3 * cos(q3));
  res.q_rad[1] = ik_detail::clamp_joint<T>(model, 1, ik_detail::wrap_pi<T>(q2), status);
  res.q_rad[2] = ik_detail::clamp_joint<T>(model, 2, q3, status);
  // Ankle: link 4 at gamma (eq. 4.10, q4 = gamma - q2 - q3), from the angles actually commanded.
  const T q4 = ik_detail::wrap_pi<T>(gamma_rad - res.q_rad[1] - res.q_rad[2]);
  res.q_rad[3] = ik_detail::clamp_joint<T>(model, 3, q4, status);
  res.status = status;
  res.foot_m = leg_foot_hip<T>(model, res.q_rad);
  return res;
}

/// IK of leg `leg` (0..3) for a foot target p_world [m] in O_0 with the trunk at `trunk` (eq. 4.11:
/// the target is first expressed in the hip frame). foot_m of the result is in O_0.
template <typename T>
IkResultT<T> leg_ik_world(const RobotModel& model, int leg, const TrunkPoseT<T>& trunk,
                          const Vec3T<T>& p_world, T gamma_rad) {
  if (!ik_detail::finite3<T>(trunk.position_m) || !ik_detail::finite3<T>(trunk.rpy_rad) ||
      !ik_detail::finite3<T>(p_world)) {
    IkResultT<T> res = ik_detail::standing_result<T>(model);
    if (ik_detail::finite3<T>(trunk.position_m) && ik_detail::finite3<T>(trunk.rpy_rad)) {
      res.foot_m = hip_transform<T>(model, leg, trunk).apply(res.foot_m);
    } else {
      res.foot_m = Vec3T<T>::Zero();  // no trunk pose: the world position is unknown
    }
    return res;
  }
  const PoseT<T> h = hip_transform<T>(model, leg, trunk);
  Vec3T<T> rel = p_world - h.position_m;
  if (!ik_detail::finite3<T>(rel)) {
    rel = p_world * T(0.5) - h.position_m * T(0.5);  // overflowed: the direction is what counts
  }
  // Far targets are pulled in along their ray from the hip before the rotation can overflow.
  const T big = rel.cwiseAbs().maxCoeff();
  if (big > T(1000)) {
    rel *= T(1000) / big;
  }
  IkResultT<T> res = leg_ik_hip<T>(model, h.rotation.transpose() * rel, gamma_rad);
  res.foot_m = h.apply(res.foot_m);
  return res;
}

/// IK of all four legs: p_world[i] and gamma_rad[i] per leg; q out leg-major (q[4 i + j]).
/// Returns the OR of the four statuses.
template <typename T>
std::uint8_t robot_ik_world(const RobotModel& model, const TrunkPoseT<T>& trunk,
                            const Vec3T<T> p_world[kLegCount], const T gamma_rad[kLegCount],
                            T q_rad[kJointCount], IkResultT<T> results[kLegCount]) {
  std::uint8_t status = kIkOk;
  for (int i = 0; i < kLegCount; ++i) {
    results[i] = leg_ik_world<T>(model, i, trunk, p_world[i], gamma_rad[i]);
    for (int j = 0; j < kJointsPerLeg; ++j) {
      q_rad[kJointsPerLeg * i + j] = results[i].q_rad[j];
    }
    status |= results[i].status;
  }
  return status;
}

}  // namespace bluefoot
