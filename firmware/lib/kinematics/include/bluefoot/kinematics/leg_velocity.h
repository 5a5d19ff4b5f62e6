// Velocity kinematics, eq. 4.12-4.14 (errata 4): the 6x4 foot Jacobian of a leg in its hip frame,
// foot velocities in the hip frame from world-frame trunk and foot velocities, and joint
// velocities by damped least squares.
#pragma once

#include <Eigen/Cholesky>
#include <cmath>

#include "bluefoot/kinematics/leg_fk.h"

namespace bluefoot {

/// Geometric Jacobian J_{i,e}^{i,0} of the foot in the hip frame O_{i,0}: [p_dot; omega] = J q_dot.
/// Column j: [z_{j-1} x (p_e - p_j); z_{j-1}], z_0 = (0, 0, 1), z_1 = z_2 = z_3 = (s1, -c1, 0).
/// Rank <= 4; the angular rows span only z_0 and z_1.
template <typename T>
LegJacobianT<T> leg_jacobian_hip(const RobotModel& model, const T q[kJointsPerLeg]) {
  using std::cos;
  using std::sin;
  const T a2 = static_cast<T>(model.link_length_m[1]);
  const T a3 = static_cast<T>(model.link_length_m[2]);
  const T a4 = static_cast<T>(model.link_length_m[3]);
  const T a1 = static_cast<T>(model.link_length_m[0]);
  const T c1 = cos(q[0]), s1 = sin(q[0]);
  const T q23 = q[1] + q[2];
  const T q234 = q23 + q[3];
  const T c2 = cos(q[1]), s2 = sin(q[1]);
  const T c23 = cos(q23), s23 = sin(q23);
  const T c234 = cos(q234), s234 = sin(q234);
  // Foot in the leg plane (eq. 4.6): r from the yaw axis, z height; dr/dq_j and dz/dq_j.
  const T r = a1 + a2 * c2 + a3 * c23 + a4 * c234;
  const T dr[3] = {-(a2 * s2 + a3 * s23 + a4 * s234), -(a3 * s23 + a4 * s234), -a4 * s234};
  const T dz[3] = {a2 * c2 + a3 * c23 + a4 * c234, a3 * c23 + a4 * c234, a4 * c234};
  LegJacobianT<T> jac;
  jac.col(0) << -s1 * r, c1 * r, T(0), T(0), T(0), T(1);
  for (int k = 0; k < 3; ++k) {
    jac.col(k + 1) << c1 * dr[k], s1 * dr[k], dz[k], s1, -c1, T(0);
  }
  return jac;
}

/// Eq. 4.12: velocity of the foot relative to the hip frame O_{i,0}, expressed in O_{i,0}, from the
/// trunk twist (O_0), the foot position p_foot_world and its velocity v_foot_world (O_0).
/// Uses omega_b x (p_e - p_b): the hip itself moves with the rotating trunk (the printed
/// "- R o_nu" would drop that term; docs/errata_resolutions.md).
template <typename T>
Vec3T<T> foot_velocity_hip(const RobotModel& model, int leg, const TrunkPoseT<T>& trunk,
                           const TrunkTwistT<T>& twist, const Vec3T<T>& p_foot_world,
                           const Vec3T<T>& v_foot_world) {
  const PoseT<T> h = hip_transform<T>(model, leg, trunk);
  const Vec3T<T> rel = p_foot_world - trunk.position_m;
  return h.rotation.transpose() *
         (v_foot_world - twist.velocity_mps - twist.angular_rate_radps.cross(rel));
}

/// Eq. 4.13-4.14: angular velocity of the foot relative to the trunk, in O_{i,0}:
/// R^T (omega_e - omega_b) (= vee of R^T S(omega_e - omega_b) R, vee(S) = (S_32, S_13, S_21)).
template <typename T>
Vec3T<T> foot_angular_velocity_hip(const RobotModel& model, int leg, const TrunkPoseT<T>& trunk,
                                   const TrunkTwistT<T>& twist, const Vec3T<T>& omega_foot_world) {
  const PoseT<T> h = hip_transform<T>(model, leg, trunk);
  return h.rotation.transpose() * (omega_foot_world - twist.angular_rate_radps);
}

/// Damped least squares (errata 4): q_dot = (J^T W J + lambda^2 I)^-1 J^T W x_dot, W =
/// diag(weights) (weights >= 0; zero drops a row, e.g. the angular rows for a translation-only
/// task). damping lambda > 0 keeps q_dot bounded at singular configurations (stretched leg).
/// Returns kIkOk, or kIkInvalidInput (q_dot = 0) if any input is not finite or lambda <= 0.
template <typename T>
std::uint8_t joint_velocities_dls(const LegJacobianT<T>& jac, const Vec6T<T>& x_dot,
                                  const Vec6T<T>& weights, T damping, Vec4T<T>& q_dot) {
  q_dot.setZero();
  if (!jac.allFinite() || !x_dot.allFinite() || !weights.allFinite() || !(damping > T(0)) ||
      !std::isfinite(damping) || (weights.array() < T(0)).any()) {
    return kIkInvalidInput;
  }
  const Eigen::Matrix<T, 4, 6> jtw = jac.transpose() * weights.asDiagonal();
  Eigen::Matrix<T, 4, 4> a = jtw * jac;
  a.diagonal().array() += damping * damping;
  const Vec4T<T> b = jtw * x_dot;
  const Vec4T<T> sol = a.llt().solve(b);
  if (!sol.allFinite()) {
    return kIkInvalidInput;
  }
  q_dot = sol;
  return kIkOk;
}

/// Joint velocities for the IK's own task (eq. 4.10): foot velocity p_dot_hip [m/s] in O_{i,0} and
/// the rate of the link-4 angle gamma (gamma = q2 + q3 + q4) [rad/s]. The 4x4 task Jacobian
/// [J_p; 0 1 1 1] is square, so with damping -> 0 this is the derivative of leg_ik_hip; damping
/// keeps it bounded at the stretched-leg singularity. Returns kIkOk or kIkInvalidInput (q_dot = 0).
template <typename T>
std::uint8_t joint_velocities_foot_gamma(const RobotModel& model, const T q[kJointsPerLeg],
                                         const Vec3T<T>& p_dot_hip, T gamma_dot, T damping,
                                         Vec4T<T>& q_dot) {
  q_dot.setZero();
  if (!p_dot_hip.allFinite() || !std::isfinite(gamma_dot) || !(damping > T(0)) ||
      !std::isfinite(damping)) {
    return kIkInvalidInput;
  }
  Eigen::Matrix<T, 4, 4> task;
  task.template topRows<3>() = leg_jacobian_hip<T>(model, q).template topRows<3>();
  task.row(3) << T(0), T(1), T(1), T(1);
  Eigen::Matrix<T, 4, 4> a = task.transpose() * task;
  a.diagonal().array() += damping * damping;
  const Vec4T<T> x(p_dot_hip(0), p_dot_hip(1), p_dot_hip(2), gamma_dot);
  const Vec4T<T> sol = a.llt().solve(task.transpose() * x);
  if (!sol.allFinite()) {
    return kIkInvalidInput;
  }
  q_dot = sol;
  return kIkOk;
}

}  // namespace bluefoot
