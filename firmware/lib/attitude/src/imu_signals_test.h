// Test signals for the attitude filter's host tests: a truth trajectory (body rate profile,
// linear acceleration of the trunk origin) integrated finely in double, and the IMU readings a
// consumer 9-axis part plus a second accelerometer would give (noise, constant bias, bias walk,
// scale error, mounting points, magnetometer with a hard-iron offset in any unit). Seeded.
#pragma once

#include <cmath>
#include <functional>
#include <random>

#include "bluefoot/attitude/attitude_types.h"

namespace bluefoot::attitude::testing {

using Vec3d = Eigen::Vector3d;
using Quatd = Eigen::Quaterniond;

struct ImuErrors {
  double gyro_noise_std = 0.003;         ///< per sample [rad/s]
  Vec3d gyro_bias{0.01, -0.015, 0.008};  ///< [rad/s]
  double gyro_bias_walk = 0.0;           ///< [rad/s/sqrt(s)]
  double gyro_scale = 1.0;
  double accel_noise_std = 0.03;  ///< per sample [m/s^2]
  double mag_noise_std = 0.005;   ///< per sample, relative to the field norm
  double mag_scale = 1.0;         ///< unit of the magnetometer (e.g. 50 for uT of a 1-norm field)
  Vec3d mag_offset = Vec3d::Zero();  ///< hard iron, in the magnetometer's unit
};

struct TruthSample {
  double t_s;
  Quatd q_WB;
};

/// One run: rate profile w_B(t) [rad/s], origin acceleration a_W(t) [m/s^2] and a field
/// disturbance d_W(t) (added to the unit-norm earth field), sampled at rate_hz.
class ImuSimulator {
 public:
  ImuSimulator(const AttitudeModelT<double>& model, const ImuErrors& e, unsigned seed)
      : model_(model), e_(e), rng_(seed) {}

  std::function<Vec3d(double)> rate_B = [](double) { return Vec3d::Zero(); };
  std::function<Vec3d(double)> accel_W = [](double) { return Vec3d::Zero(); };
  std::function<Vec3d(double)> field_disturbance_W = [](double) { return Vec3d::Zero(); };
  Vec3d field_W = Vec3d(std::cos(1.1), 0.0, -std::sin(1.1));  ///< unit field, 63 deg dip
  Quatd q0 = Quatd::Identity();

  /// Advances truth to t and returns the sample there (truth in *truth).
  AttitudeInputT<double> sample(double t, TruthSample* truth) {
    constexpr double kSub = 1e-4;
    while (t_ < t - 1e-12) {
      const double h = std::min(kSub, t - t_);
      const Vec3d w = rate_B(t_ + 0.5 * h);
      const double a = w.norm() * h;
      if (a > 0) {
        q_ = (q_ * Quatd(Eigen::AngleAxisd(a, w / w.norm()))).normalized();
      }
      t_ += h;
      bias_ += e_.gyro_bias_walk * std::sqrt(h) * noise3();
    }
    const Matrix3 R = q_.toRotationMatrix();
    const Vec3d w = rate_B(t);
    const double dh = 1e-5;
    const Vec3d alpha = (rate_B(t + dh) - rate_B(t - dh)) / (2 * dh);
    const Vec3d f_O = R.transpose() * (accel_W(t) + Vec3d(0, 0, model_.gravity));
    AttitudeInputT<double> in;
    in.stamp_us = static_cast<uint64_t>(std::llround(t * 1e6));
    in.gyro_radps = e_.gyro_scale * w + e_.gyro_bias + bias_ + e_.gyro_noise_std * noise3();
    auto at = [&](const Vec3d& r) -> Vec3d {
      return f_O + alpha.cross(r) + w.cross(w.cross(r)) + e_.accel_noise_std * noise3();
    };
    in.accel1_mps2 = at(model_.accel1_B_m);
    in.accel2_mps2 = at(model_.accel2_B_m);
    in.has_accel2 = true;
    const Vec3d m_W = field_W + field_disturbance_W(t);
    in.mag = e_.mag_scale * (R.transpose() * m_W + e_.mag_noise_std * noise3()) + e_.mag_offset;
    in.has_mag = true;
    if (truth != nullptr) {
      *truth = TruthSample{t, q_};
    }
    return in;
  }

  void reset_truth(const Quatd& q) {
    q_ = q;
    t_ = 0.0;
  }

 private:
  using Matrix3 = Eigen::Matrix3d;
  double n() { return normal_(rng_); }
  Vec3d noise3() {
    Vec3d v;
    for (int i = 0; i < 3; ++i) {
      v[i] = n();
    }
    return v;
  }
  AttitudeModelT<double> model_;
  ImuErrors e_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Quatd q_ = Quatd::Identity();
  double t_ = 0.0;
  Vec3d bias_ = Vec3d::Zero();
};

/// Casts a double input to another scalar.
template <typename T>
AttitudeInputT<T> cast_input(const AttitudeInputT<double>& in) {
  AttitudeInputT<T> out;
  out.stamp_us = in.stamp_us;
  out.gyro_radps = in.gyro_radps.cast<T>();
  out.accel1_mps2 = in.accel1_mps2.cast<T>();
  out.accel2_mps2 = in.accel2_mps2.cast<T>();
  out.mag = in.mag.cast<T>();
  out.has_accel1 = in.has_accel1;
  out.has_accel2 = in.has_accel2;
  out.has_mag = in.has_mag;
  return out;
}

/// Heading error [rad] of a vs b: the twist about earth z of the relative rotation a b^-1
/// (swing-twist decomposition; defined at any tilt).
inline double heading_error(const Quatd& a_WB, const Quatd& b_WB) {
  const Quatd d = a_WB * b_WB.conjugate();
  return std::remainder(2.0 * std::atan2(d.z(), d.w()), 2 * M_PI);
}

}  // namespace bluefoot::attitude::testing
