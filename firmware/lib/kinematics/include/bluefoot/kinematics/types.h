// Plain data of the kinematics library: poses, per-leg points, IK results. Templated on the
// scalar so the host can check the float32 code against double; the firmware uses the float
// aliases at the bottom.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()
#include <cstdint>

#include "bluefoot/robot_model/robot_model.h"

namespace bluefoot {

template <typename T>
using Vec3T = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Mat3T = Eigen::Matrix<T, 3, 3>;
template <typename T>
using Vec4T = Eigen::Matrix<T, 4, 1>;
template <typename T>
using Vec6T = Eigen::Matrix<T, 6, 1>;
/// The foot Jacobian of one leg (eq. 4.12-4.14): rows = (foot velocity, foot angular velocity) in
/// the hip frame O_{i,0}, columns = q_i1..q_i4.
template <typename T>
using LegJacobianT = Eigen::Matrix<T, 6, 4>;

/// Trunk configuration {p_b, theta_b} of eq. 4.1, in the world frame O_0.
template <typename T>
struct TrunkPoseT {
  Vec3T<T> position_m = Vec3T<T>::Zero();  ///< p_b: origin of O_b in O_0 [m]
  Vec3T<T> rpy_rad = Vec3T<T>::Zero();     ///< theta_b = (roll, pitch, yaw) [rad], R = Rz Ry Rx
};

/// Trunk velocity: p_b dot in O_0 and the trunk's angular velocity omega_b in O_0.
template <typename T>
struct TrunkTwistT {
  Vec3T<T> velocity_mps = Vec3T<T>::Zero();        ///< [m/s], O_0
  Vec3T<T> angular_rate_radps = Vec3T<T>::Zero();  ///< omega_b [rad/s], O_0
};

/// A rigid transform: x_parent = rotation * x_child + position.
template <typename T>
struct PoseT {
  Mat3T<T> rotation = Mat3T<T>::Identity();
  Vec3T<T> position_m = Vec3T<T>::Zero();
  Vec3T<T> apply(const Vec3T<T>& x) const { return rotation * x + position_m; }
  /// The inverse transform applied to x: rotation^T (x - position).
  Vec3T<T> apply_inverse(const Vec3T<T>& x) const {
    return rotation.transpose() * (x - position_m);
  }
};

/// The joint points of one leg (eq. 4.7-4.9), in one frame (hip frame or world).
template <typename T>
struct LegPointsT {
  Vec3T<T> joint_m[kJointsPerLeg];  ///< p_{i,1}..p_{i,4}: hip yaw, lateral hip, knee, ankle [m]
  Vec3T<T> foot_m;                  ///< p_{i,e}: foot point (centre of the foot sphere) [m]
};

/// Every joint and foot of the robot.
template <typename T>
struct RobotPointsT {
  LegPointsT<T> leg[kLegCount];
};

/// Bits of IkResultT::status. kIkOk (0) means the target was reached exactly.
enum IkStatus : std::uint8_t {
  kIkOk = 0,
  kIkOutOfReach = 1u << 0,    ///< ankle point outside the leg's annulus: moved onto its edge
  kIkJointLimit = 1u << 1,    ///< a joint was clamped to its limit
  kIkInvalidInput = 1u << 2,  ///< NaN or inf in the target, gamma or trunk pose: standing pose
};

/// Result of the inverse kinematics of one leg. Always finite.
template <typename T>
struct IkResultT {
  T q_rad[kJointsPerLeg];  ///< joint angles, within the joint limits [rad]
  std::uint8_t status;     ///< IkStatus bits
  Vec3T<T> foot_m;         ///< where these angles put the foot, same frame as the target [m]
};

/// The eq. 5.11 point masses of one leg, in the world frame.
inline constexpr int kLegMassPoints = 2 * kJointsPerLeg + 1;
template <typename T>
struct LegMassPointsT {
  /// Order: joint servos 1..4 (at p_{i,j}), link brackets 1..4 (at link midpoints), foot (p_{i,e}).
  Vec3T<T> position_m[kLegMassPoints];
  T mass_kg[kLegMassPoints];
};

using Vec3f = Vec3T<float>;
using Mat3f = Mat3T<float>;
using TrunkPose = TrunkPoseT<float>;
using TrunkTwist = TrunkTwistT<float>;
using Pose = PoseT<float>;
using LegPoints = LegPointsT<float>;
using RobotPoints = RobotPointsT<float>;
using IkResult = IkResultT<float>;
using LegJacobian = LegJacobianT<float>;
using LegMassPoints = LegMassPointsT<float>;

}  // namespace bluefoot
