#include "sensors/imu_sensor.h"

#include <cmath>

namespace bluefoot::sim {

namespace {
Eigen::Vector3d point_velocity(const World& w, const Eigen::Vector3d& p_B) {
  const Pose T = w.trunk_pose();
  const Eigen::Vector3d p = T * p_B;
  dVector3 v;
  dBodyGetPointVel(w.trunk_body(), p.x(), p.y(), p.z(), v);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}
}  // namespace

ImuSensor::ImuSensor(const ImuConfig& config, uint64_t seed) : config_(config), rng_(seed) {}

void ImuSensor::after_step(const World& world) {
  const Eigen::Vector3d v1 = point_velocity(world, config_.accel1_B_m);
  const Eigen::Vector3d v2 = point_velocity(world, config_.accel2_B_m);
  const double dt = world.config().physics.step_s;
  if (have_prev_) {
    a1_W_ = (v1 - v1_prev_) / dt;
    a2_W_ = (v2 - v2_prev_) / dt;
  }
  v1_prev_ = v1;
  v2_prev_ = v2;
  if (have_prev_) {
    a1_sum_W_ += a1_W_;
    a2_sum_W_ += a2_W_;
    w_sum_W_ += world.trunk_angular_velocity_W();
    ++sum_n_;
  }
  have_prev_ = true;
}

Eigen::Vector3d ImuSensor::corrupt(const Eigen::Vector3d& v, const ImuChannelNoise& n) {
  Eigen::Vector3d out = v + n.bias;
  for (int i = 0; i < 3; ++i) {
    if (n.noise_std > 0.0) {
      out[i] += n.noise_std * rng_.normal();
    }
    if (n.lsb > 0.0) {
      out[i] = n.lsb * std::round(out[i] / n.lsb);
    }
  }
  return out;
}

hal::ImuSample ImuSensor::sample(const World& world, uint64_t stamp_us) {
  const Eigen::Matrix3d R_WB = world.trunk_pose().linear();
  const Eigen::Vector3d g_W(0, 0, -world.config().gravity_mps2);
  // Specific force: what an accelerometer feels, a - g, in B.
  Eigen::Vector3d a1 = a1_W_, a2 = a2_W_, w_W = world.trunk_angular_velocity_W();
  if (config_.average && sum_n_ > 0) {
    a1 = a1_sum_W_ / sum_n_;
    a2 = a2_sum_W_ / sum_n_;
    w_W = w_sum_W_ / sum_n_;
  }
  a1_sum_W_.setZero();
  a2_sum_W_.setZero();
  w_sum_W_.setZero();
  sum_n_ = 0;
  const Eigen::Vector3d f1 = R_WB.transpose() * (a1 - g_W);
  const Eigen::Vector3d f2 = R_WB.transpose() * (a2 - g_W);
  const Eigen::Vector3d w = R_WB.transpose() * w_W;
  const Eigen::Vector3d m = R_WB.transpose() * config_.field_W_T;
  const Eigen::Vector3d gyro = corrupt(w, config_.gyro);
  const Eigen::Vector3d acc1 = corrupt(f1, config_.accel);
  const Eigen::Vector3d acc2 = corrupt(f2, config_.accel);
  const Eigen::Vector3d mag = corrupt(m, config_.mag);
  hal::ImuSample s{};
  s.stamp_us = stamp_us;
  for (int i = 0; i < 3; ++i) {
    s.gyro_radps[i] = static_cast<float>(gyro[i]);
    s.accel1_mps2[i] = static_cast<float>(acc1[i]);
    s.accel2_mps2[i] = static_cast<float>(acc2[i]);
    s.mag_T[i] = static_cast<float>(mag[i]);
  }
  s.valid = true;
  return s;
}

}  // namespace bluefoot::sim
