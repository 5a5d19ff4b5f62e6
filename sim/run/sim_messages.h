// The LCM messages of a run, built from plain samples: what Simulation::tick() publishes. Kept
// apart from the sampling (sensors/) so that a sample is taken once whether or not it is
// published, and so the tick reads as its phases.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "bluefoot/hal/imu.h"
#include "bluefoot/lcmt_battery.hpp"
#include "bluefoot/lcmt_imu.hpp"
#include "bluefoot/lcmt_joint_feedback.hpp"
#include "bluefoot/lcmt_lidar_scan.hpp"
#include "bluefoot/lcmt_sim_truth.hpp"
#include "sensors/battery_model.h"
#include "sensors/lidar_sensor.h"
#include "world/world.h"

namespace bluefoot::sim {

/// The servos' present position and load registers, as the bus would report them.
struct JointFeedbackSample {
  std::array<int32_t, kJointCount> position_steps{};
  std::array<int16_t, kJointCount> load_raw{};
};

/// Present position and load of every joint of `world`, quantised like an AX-12A.
JointFeedbackSample sample_joint_feedback(const World& world);

bluefoot::lcmt_imu imu_message(int64_t utime, const hal::ImuSample& s);
bluefoot::lcmt_lidar_scan lidar_message(int64_t utime, const LidarConfig& c,
                                        const std::vector<float>& ranges_m);
bluefoot::lcmt_joint_feedback joint_feedback_message(int64_t utime, const ServoModel& servo,
                                                     const JointFeedbackSample& s);
bluefoot::lcmt_battery battery_message(int64_t utime, const BatteryState& b);
/// The ground truth of `world` (trunk pose, velocities, joints, contacts).
bluefoot::lcmt_sim_truth truth_message(int64_t utime, const World& world);

}  // namespace bluefoot::sim
