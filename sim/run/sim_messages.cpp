#include "run/sim_messages.h"

#include "run/metrics.h"
#include "world/servo_model.h"

namespace bluefoot::sim {

JointFeedbackSample sample_joint_feedback(const World& world) {
  const ServoModel& servo = world.model().servo;
  JointFeedbackSample s;
  for (int k = 0; k < kJointCount; ++k) {
    s.position_steps[static_cast<size_t>(k)] = servo_steps_from_rad(servo, world.q(k));
    s.load_raw[static_cast<size_t>(k)] = servo_load_raw(servo, world.tau(k));
  }
  return s;
}

bluefoot::lcmt_imu imu_message(int64_t utime, const hal::ImuSample& s) {
  bluefoot::lcmt_imu m;
  m.utime = utime;
  for (int i = 0; i < 3; ++i) {
    m.gyro_radps[i] = s.gyro_radps[i];
    m.accel1_mps2[i] = s.accel1_mps2[i];
    m.accel2_mps2[i] = s.accel2_mps2[i];
    m.mag_T[i] = s.mag_T[i];
  }
  return m;
}

bluefoot::lcmt_lidar_scan lidar_message(int64_t utime, const LidarConfig& c,
                                        const std::vector<float>& ranges_m) {
  bluefoot::lcmt_lidar_scan m;
  m.utime = utime;
  m.sensor = c.model;
  m.angle_min_rad = static_cast<float>(c.angle_min_rad);
  m.angle_increment_rad = static_cast<float>(c.angle_increment_rad);
  m.range_min_m = static_cast<float>(c.range_min_m);
  m.range_max_m = static_cast<float>(c.range_max_m);
  m.num_ranges = static_cast<int32_t>(ranges_m.size());
  m.ranges_m = ranges_m;
  return m;
}

bluefoot::lcmt_joint_feedback joint_feedback_message(int64_t utime, const ServoModel& servo,
                                                     const JointFeedbackSample& s) {
  bluefoot::lcmt_joint_feedback m;
  m.utime = utime;
  for (int k = 0; k < kJointCount; ++k) {
    const int32_t steps = s.position_steps[static_cast<size_t>(k)];
    const int16_t load = s.load_raw[static_cast<size_t>(k)];
    m.position_steps[k] = static_cast<int16_t>(steps);
    m.load_raw[k] = load;
    m.position_rad[k] = static_cast<float>(servo_rad_from_steps(servo, steps));
    m.load_Nm[k] = static_cast<float>(servo_load_Nm_from_raw(servo, load));
  }
  return m;
}

bluefoot::lcmt_battery battery_message(int64_t utime, const BatteryState& b) {
  bluefoot::lcmt_battery m;
  m.utime = utime;
  m.net1_volts = static_cast<float>(b.net1_volts);
  m.net2_volts = static_cast<float>(b.net2_volts);
  m.net1_current_A = static_cast<float>(b.net1_current_A);
  m.net2_current_A = static_cast<float>(b.net2_current_A);
  m.net1_charge_Ah = static_cast<float>(b.net1_charge_Ah);
  m.net2_charge_Ah = static_cast<float>(b.net2_charge_Ah);
  return m;
}

bluefoot::lcmt_sim_truth truth_message(int64_t utime, const World& world) {
  const Pose T = world.trunk_pose();
  bluefoot::lcmt_sim_truth m;
  m.utime = utime;
  const Eigen::Quaterniond qt(T.linear());
  const Eigen::Vector3d rpy = rpy_from_rotation(T.linear());
  const Eigen::Vector3d v = world.trunk_velocity_W();
  const Eigen::Vector3d w_B = T.linear().transpose() * world.trunk_angular_velocity_W();
  for (int i = 0; i < 3; ++i) {
    m.p_WB_m[i] = T.translation()[i];
    m.rpy_rad[i] = rpy[i];
    m.v_WB_mps[i] = v[i];
    m.w_WB_B_radps[i] = w_B[i];
    m.total_contact_force_W_N[i] = static_cast<float>(world.total_contact_force_W()[i]);
  }
  m.q_WB[0] = qt.w();
  m.q_WB[1] = qt.x();
  m.q_WB[2] = qt.y();
  m.q_WB[3] = qt.z();
  for (int k = 0; k < kJointCount; ++k) {
    m.q_rad[k] = static_cast<float>(world.q(k));
    m.qd_radps[k] = static_cast<float>(world.qd(k));
    m.tau_Nm[k] = static_cast<float>(world.tau(k));
    m.q_ref_rad[k] = static_cast<float>(world.q_ref(k));
  }
  for (int leg = 0; leg < kLegCount; ++leg) {
    m.foot_contact[leg] = world.foot_contact(leg);
    const Eigen::Vector3d f = world.foot_force_W(leg);
    for (int i = 0; i < 3; ++i) {
      m.foot_force_W_N[leg][i] = static_cast<float>(f[i]);
    }
  }
  return m;
}

}  // namespace bluefoot::sim
