// The AutoPilot's 12-axis IMU (thesis 2.3.1): a 3-axis rate gyro, two 3-axis accelerometers at
// their mounting points on the trunk, a 3-axis magnetometer; each with a constant bias, white
// noise and quantisation. Readings in the trunk frame B (REP-103).
#pragma once

#include <Eigen/Core>

#include "bluefoot/hal/imu.h"
#include "bluefoot/robot_model/robot_model.h"
#include "support/rng.h"
#include "world/world.h"

namespace bluefoot::sim {

struct ImuChannelNoise {
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();  ///< constant offset, channel units
  double noise_std = 0.0;                          ///< white noise per sample, channel units
  double lsb = 0.0;                                ///< quantisation step, channel units (0: none)
};

struct ImuConfig {
  double rate_hz = 0.0;  ///< 0: the RM48's polling rate from the robot model
  /// Accelerometer 1 and 2 on the AutoPilot, m (default: the robot model's mounting points).
  Eigen::Vector3d accel1_B_m =
      Eigen::Vector3f(bluefoot_default_model().imu.accel1_B_m).cast<double>();
  Eigen::Vector3d accel2_B_m =
      Eigen::Vector3f(bluefoot_default_model().imu.accel2_B_m).cast<double>();
  Eigen::Vector3d field_W_T{2.0e-5, 0.0, -4.5e-5};  ///< Earth's field in W (x = north), T
  ImuChannelNoise gyro{Eigen::Vector3d::Zero(), 0.002, 0.0011};  ///< rad/s (about 0.06 deg/s LSB)
  ImuChannelNoise accel{Eigen::Vector3d::Zero(), 0.02, 0.0024};  ///< m/s^2 (0.244 mg LSB)
  ImuChannelNoise mag{Eigen::Vector3d::Zero(), 1.0e-7, 1.0e-7};  ///< T (1 mG LSB)
  /// Gyro and accelerometers average the physics steps since the previous sample (the
  /// MPU-9250's internal 1 kHz sampling, low-pass and decimation); false: the last step only
  /// (servo transients in step with the 100 Hz control then alias to a DC error).
  bool average = true;
};

class ImuSensor {
 public:
  ImuSensor(const ImuConfig& config, uint64_t seed);
  /// Call after every physics step: keeps the mounting points' velocities for the acceleration.
  void after_step(const World& world);
  /// A sample at `stamp_us` of the current world state.
  hal::ImuSample sample(const World& world, uint64_t stamp_us);
  const ImuConfig& config() const { return config_; }

 private:
  Eigen::Vector3d corrupt(const Eigen::Vector3d& v, const ImuChannelNoise& n);

  ImuConfig config_;
  Rng rng_;
  Eigen::Vector3d v1_prev_ = Eigen::Vector3d::Zero(), v2_prev_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d a1_W_ = Eigen::Vector3d::Zero(), a2_W_ = Eigen::Vector3d::Zero();
  // Sums of the steps since the last sample: the part's anti-aliasing (box) filter.
  Eigen::Vector3d a1_sum_W_ = Eigen::Vector3d::Zero(), a2_sum_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_sum_W_ = Eigen::Vector3d::Zero();
  int sum_n_ = 0;
  bool have_prev_ = false;
};

}  // namespace bluefoot::sim
