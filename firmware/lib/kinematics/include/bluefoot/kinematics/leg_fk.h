// Forward position kinematics, eq. 4.1-4.9: trunk pose and joint angles -> joint and foot points,
// in the hip frame O_{i,0} of a leg or in the world frame O_0. Header templates, instantiated for
// float in the library (src/kinematics_float.cpp) and for double by the host tests.
#pragma once

#include <cmath>

#include "bluefoot/kinematics/types.h"

namespace bluefoot {

/// R_zyx(theta_b) = Rz(yaw) Ry(pitch) Rx(roll) (errata 1: roll about x, pitch about y).
template <typename T>
Mat3T<T> rotation_rpy(const Vec3T<T>& rpy_rad) {
  using std::cos;
  using std::sin;
  const T cr = cos(rpy_rad(0)), sr = sin(rpy_rad(0));
  const T cp = cos(rpy_rad(1)), sp = sin(rpy_rad(1));
  const T cy = cos(rpy_rad(2)), sy = sin(rpy_rad(2));
  Mat3T<T> r;
  r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return r;
}

/// The trunk pose as a transform O_b -> O_0.
template <typename T>
PoseT<T> trunk_transform(const TrunkPoseT<T>& trunk) {
  PoseT<T> h;
  h.rotation = rotation_rpy<T>(trunk.rpy_rad);
  h.position_m = trunk.position_m;
  return h;
}

/// H_0^{i,0} of eq. 4.1: hip frame of leg `leg` (0..3) -> world. Rotation R_zyx(theta_b)
/// Rz(sigma_i), origin p_b + R_zyx(theta_b) Rz(sigma_i) [nu, 0, 0].
template <typename T>
PoseT<T> hip_transform(const RobotModel& model, int leg, const TrunkPoseT<T>& trunk) {
  using std::cos;
  using std::sin;
  const T sigma = static_cast<T>(model.leg_angle_rad[leg]);
  const T cs = cos(sigma), ss = sin(sigma);
  Mat3T<T> rz;
  rz << cs, -ss, T(0), ss, cs, T(0), T(0), T(0), T(1);
  const Mat3T<T> rb = rotation_rpy<T>(trunk.rpy_rad);
  PoseT<T> h;
  h.rotation = rb * rz;
  const T nu = static_cast<T>(model.hip_offset_m);
  h.position_m = trunk.position_m + rb * Vec3T<T>(nu * cs, nu * ss, T(0));
  return h;
}

/// Joint and foot points of one leg in its hip frame O_{i,0} (eq. 4.3-4.6, positions of H_{i,j}).
/// q: q_i1..q_i4 [rad].
template <typename T>
void leg_fk_hip(const RobotModel& model, const T q[kJointsPerLeg], LegPointsT<T>& out) {
  using std::cos;
  using std::sin;
  const T a1 = static_cast<T>(model.link_length_m[0]);
  const T a2 = static_cast<T>(model.link_length_m[1]);
  const T a3 = static_cast<T>(model.link_length_m[2]);
  const T a4 = static_cast<T>(model.link_length_m[3]);
  const T c1 = cos(q[0]), s1 = sin(q[0]);
  const T q23 = q[1] + q[2];
  const T q234 = q23 + q[3];
  // In the leg's vertical plane: r = distance from the yaw axis, z = height (eq. 4.4-4.6).
  const T r2 = a1;
  const T r3 = r2 + a2 * cos(q[1]);
  const T z3 = a2 * sin(q[1]);
  const T r4 = r3 + a3 * cos(q23);
  const T z4 = z3 + a3 * sin(q23);
  const T re = r4 + a4 * cos(q234);
  const T ze = z4 + a4 * sin(q234);
  out.joint_m[0] = Vec3T<T>::Zero();
  out.joint_m[1] = Vec3T<T>(c1 * r2, s1 * r2, T(0));
  out.joint_m[2] = Vec3T<T>(c1 * r3, s1 * r3, z3);
  out.joint_m[3] = Vec3T<T>(c1 * r4, s1 * r4, z4);
  out.foot_m = Vec3T<T>(c1 * re, s1 * re, ze);
}

/// Foot point p_{i,e} of one leg in its hip frame (eq. 4.6).
template <typename T>
Vec3T<T> leg_foot_hip(const RobotModel& model, const T q[kJointsPerLeg]) {
  LegPointsT<T> pts;
  leg_fk_hip<T>(model, q, pts);
  return pts.foot_m;
}

/// Joint and foot points of one leg in the world frame (eq. 4.7-4.9).
template <typename T>
void leg_fk_world(const RobotModel& model, int leg, const TrunkPoseT<T>& trunk,
                  const T q[kJointsPerLeg], LegPointsT<T>& out) {
  LegPointsT<T> hip;
  leg_fk_hip<T>(model, q, hip);
  const PoseT<T> h = hip_transform<T>(model, leg, trunk);
  for (int j = 0; j < kJointsPerLeg; ++j) {
    out.joint_m[j] = h.apply(hip.joint_m[j]);
  }
  out.foot_m = h.apply(hip.foot_m);
}

/// All joints and feet in the world frame. q: 16 angles, leg-major (q[4 i + j]).
template <typename T>
void robot_fk_world(const RobotModel& model, const TrunkPoseT<T>& trunk, const T q[kJointCount],
                    RobotPointsT<T>& out) {
  for (int i = 0; i < kLegCount; ++i) {
    leg_fk_world<T>(model, i, trunk, q + kJointsPerLeg * i, out.leg[i]);
  }
}

/// Poses of the link frames L_1..L_4 of one leg in the world frame (the rigid bodies the simulator
/// builds; see robot_model.h): L_j = H_0^{i,0} H_{i,j-1} Rz(q_j).
template <typename T>
void leg_link_frames_world(const RobotModel& model, int leg, const TrunkPoseT<T>& trunk,
                           const T q[kJointsPerLeg], PoseT<T> out[kJointsPerLeg]) {
  using std::cos;
  using std::sin;
  LegPointsT<T> pts;
  leg_fk_world<T>(model, leg, trunk, q, pts);
  const PoseT<T> h = hip_transform<T>(model, leg, trunk);
  const T c1 = cos(q[0]), s1 = sin(q[0]);
  // L_1 = Rz(q1) in the hip frame.
  Mat3T<T> r1;
  r1 << c1, -s1, T(0), s1, c1, T(0), T(0), T(0), T(1);
  // L_j for j >= 2: x along the link at angle (q2 + .. + qj) in the leg plane, z = z_1 =
  // (s1, -c1, 0), y = z x x.
  T angle = T(0);
  for (int j = 0; j < kJointsPerLeg; ++j) {
    Mat3T<T> r = r1;
    if (j > 0) {
      angle += q[j];
      const T c = cos(angle), s = sin(angle);
      const Vec3T<T> x(c1 * c, s1 * c, s);
      const Vec3T<T> z(s1, -c1, T(0));
      r.col(0) = x;
      r.col(1) = z.cross(x);
      r.col(2) = z;
    }
    out[j].rotation = h.rotation * r;
    out[j].position_m = pts.joint_m[j];
  }
}

}  // namespace bluefoot
