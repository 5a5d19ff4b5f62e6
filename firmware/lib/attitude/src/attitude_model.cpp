#include "bluefoot/attitude/attitude_model.h"

namespace bluefoot::attitude {

template <typename T>
AttitudeModelT<T> attitude_model_from(const params::AttitudeParams& p, const RobotModel& robot) {
  AttitudeModelT<T> m{};
  m.gyro_noise_density = T(p.gyro_noise_density);
  m.gyro_bias_walk = T(p.gyro_bias_walk);
  m.gyro_scale_error = T(p.gyro_scale_error);
  m.gyro_bias_init_std = T(p.gyro_bias_init_std);
  m.gyro_bias_max = T(p.gyro_bias_max);
  m.gravity = T(robot.gravity_mps2);
  m.accel_dynamic_density = T(p.accel_dynamic_density);
  m.accel_dynamic_floor = T(p.accel_dynamic_floor);
  m.accel_adapt_tau_s = T(p.accel_adapt_tau_s);
  m.accel_adapt_recent_s = T(p.accel_adapt_recent_s);
  m.accel_adapt_fall_ratio = T(p.accel_adapt_fall_ratio);
  m.accel_window_s = T(p.accel_window_s);
  m.accel_norm_gate = T(p.accel_norm_gate);
  m.accel_nis_gate = T(p.accel_nis_gate);
  m.accel_recover_s = T(p.accel_recover_s);
  for (int i = 0; i < 3; ++i) {
    m.accel1_B_m[i] = T(robot.imu.accel1_B_m[i]);
    m.accel2_B_m[i] = T(robot.imu.accel2_B_m[i]);
  }
  m.mag_heading_std = T(p.mag_heading_std);
  m.mag_norm_gate = T(p.mag_norm_gate);
  m.mag_dip_gate = T(p.mag_dip_gate);
  m.mag_nis_gate = T(p.mag_nis_gate);
  m.mag_reference_tau_s = T(p.mag_reference_tau_s);
  m.mag_relearn_s = T(p.mag_relearn_s);
  m.mag_min_horizontal = T(p.mag_min_horizontal);
  m.mag_warmup_s = T(p.mag_warmup_s);
  m.init_tilt_std = T(p.init_tilt_std);
  m.init_yaw_std = T(p.init_yaw_std);
  m.max_step_s = T(p.max_step_s);
  m.reinit_gap_s = T(p.reinit_gap_s);
  m.rest_gyro_max = T(p.rest_gyro_max);
  m.rest_gyro_dev_max = T(p.rest_gyro_dev_max);
  m.rest_accel_dev_max = T(p.rest_accel_dev_max);
  m.rest_time_s = T(p.rest_time_s);
  m.rest_lp_tau_s = T(p.rest_lp_tau_s);
  m.rest_motion_std = T(p.rest_motion_std);
  return m;
}

template AttitudeModelT<float> attitude_model_from<float>(const params::AttitudeParams&,
                                                          const RobotModel&);
template AttitudeModelT<double> attitude_model_from<double>(const params::AttitudeParams&,
                                                            const RobotModel&);

}  // namespace bluefoot::attitude
