// Small rotation helpers of the attitude filter: skew matrices, the quaternion exponential and
// the ZYX Euler angles (R = Rz(yaw) Ry(pitch) Rx(roll), the robot model's convention).
// Templated on the scalar so the host tests can run the float32 code against double.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace bluefoot::attitude {

template <typename T>
using Vec3T = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Mat3T = Eigen::Matrix<T, 3, 3>;
template <typename T>
using QuatT = Eigen::Quaternion<T>;

/// [v]x: skew(v) * w == v.cross(w).
template <typename T>
Mat3T<T> skew(const Vec3T<T>& v) {
  Mat3T<T> s;
  s << T(0), -v.z(), v.y(), v.z(), T(0), -v.x(), -v.y(), v.x(), T(0);
  return s;
}

/// exp of a rotation vector theta [rad] as a unit quaternion (series near zero, no division by
/// a vanishing angle).
template <typename T>
QuatT<T> quat_exp(const Vec3T<T>& theta) {
  const T a2 = theta.squaredNorm();
  T w;
  T k;  // sin(|theta|/2) / |theta|
  if (a2 < T(1e-8)) {
    w = T(1) - a2 / T(8);
    k = T(0.5) - a2 / T(48);
  } else {
    const T a = std::sqrt(a2);
    w = std::cos(a / T(2));
    k = std::sin(a / T(2)) / a;
  }
  return QuatT<T>(w, k * theta.x(), k * theta.y(), k * theta.z());
}

/// Roll, pitch, yaw [rad] of R = Rz(yaw) Ry(pitch) Rx(roll); pitch in [-pi/2, pi/2].
template <typename T>
Vec3T<T> euler_zyx(const Mat3T<T>& R) {
  const T s = -R(2, 0);
  const T pitch = std::asin(s > T(1) ? T(1) : (s < T(-1) ? T(-1) : s));
  return Vec3T<T>(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

/// R = Rz(yaw) Ry(pitch) Rx(roll) as a quaternion.
template <typename T>
QuatT<T> quat_from_euler_zyx(T roll, T pitch, T yaw) {
  return QuatT<T>(Eigen::AngleAxis<T>(yaw, Vec3T<T>::UnitZ())) *
         QuatT<T>(Eigen::AngleAxis<T>(pitch, Vec3T<T>::UnitY())) *
         QuatT<T>(Eigen::AngleAxis<T>(roll, Vec3T<T>::UnitX()));
}

/// Angle wrapped to (-pi, pi].
template <typename T>
T wrap_pi(T a) {
  const T pi = T(3.14159265358979323846);
  if (!(a > -pi && a <= pi)) {
    a = std::remainder(a, T(2) * pi);
  }
  return a;
}

/// True when every component is finite.
template <typename T>
bool all_finite(const Vec3T<T>& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

}  // namespace bluefoot::attitude
