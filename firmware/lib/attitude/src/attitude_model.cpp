#include "bluefoot/attitude/attitude_model.h"

namespace bluefoot::attitude {

template <typename T>
AttitudeModelT<T> attitude_default_model_t(const RobotModel& robot) {
  AttitudeModelT<T> m{};
  m.gyro_noise_density = T(1.0e-3);
  m.gyro_bias_walk = T(5.0e-5);
  m.gyro_scale_error = T(0.02);
  m.gyro_bias_init_std = T(0.05);
  m.gyro_bias_max = T(0.2);
  m.gravity = T(robot.gravity_mps2);
  m.accel_noise_std = T(0.05);
  m.accel_dynamic_density = T(0.1);
  m.accel_norm_gate = T(2.0);
  m.accel_nis_gate = T(13.8);
  m.accel_recover_s = T(1.0);
  m.accel1_B_m =
      Vec3T<T>(T(robot.imu.accel1_B_m[0]), T(robot.imu.accel1_B_m[1]), T(robot.imu.accel1_B_m[2]));
  m.accel2_B_m =
      Vec3T<T>(T(robot.imu.accel2_B_m[0]), T(robot.imu.accel2_B_m[1]), T(robot.imu.accel2_B_m[2]));
  m.mag_heading_std = T(0.05);
  m.mag_norm_gate = T(0.1);
  m.mag_dip_gate = T(0.1745);
  m.mag_nis_gate = T(10.8);
  m.mag_reference_tau_s = T(60.0);
  m.mag_relearn_s = T(10.0);
  m.mag_min_horizontal = T(0.1);
  m.init_tilt_std = T(0.05);
  m.init_yaw_std = T(0.2);
  m.max_step_s = T(0.05);
  m.reinit_gap_s = T(1.0);
  m.rest_gyro_max = T(0.035);
  m.rest_gyro_dev_max = T(0.1);
  m.rest_accel_dev_max = T(0.5);
  m.rest_time_s = T(1.5);
  m.rest_lp_tau_s = T(0.5);
  m.rest_motion_std = T(0.005);
  return m;
}

template AttitudeModelT<float> attitude_default_model_t<float>(const RobotModel&);
template AttitudeModelT<double> attitude_default_model_t<double>(const RobotModel&);

}  // namespace bluefoot::attitude
