// A simulation scenario (sim/scenarios/*.yaml): terrain, friction, disturbances, sensor noise,
// the command sequence, duration and seed. Loaded with yaml-cpp; every key is checked,
// and a bad file gets a ScenarioError naming the file, the key and what was expected.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/stand_controller.h"
#include "link/uart_line.h"
#include "scenario/faults.h"
#include "sensors/battery_model.h"
#include "sensors/imu_sensor.h"
#include "sensors/lidar_sensor.h"
#include "world/world.h"

namespace bluefoot::sim {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One commanded segment: from `time_s` on, walk with this gait, speed and turn rate.
struct CommandSegment {
  double time_s = 0.0;
  std::string gait = "walk";  ///< "walk" or "trot" (the gait controller's issue)
  double speed_mps = 0.0;     ///< forward speed in the trunk's heading
  double turn_radps = 0.0;    ///< yaw rate
};

struct Scenario {
  std::string name;
  std::string source;  ///< the file it came from
  double duration_s = 60.0;
  uint64_t seed = 1;
  Eigen::Vector3d start_xyz_m = Eigen::Vector3d::Zero();  ///< trunk start over the ground, m
  double start_yaw_rad = 0.0;
  WorldConfig world;
  std::string controller_type = "stand";  ///< "stand": sit, stand up through the IK, hold
  StandControllerConfig controller = stand_config_from();  ///< the `controller:` map
  std::vector<CommandSegment> commands;
  ImuConfig imu;
  bool imu_enabled = true;
  std::vector<LidarConfig> lidars;
  BatteryConfig battery;
  double truth_rate_hz = 100.0;   ///< lcmt_sim_truth in the log
  double feedback_rate_hz = 0.0;  ///< lcmt_joint_feedback; 0: the servo bus rate of the model
  FaultsConfig faults;            ///< `faults:` (scenario/faults.h)
};

/// Loads `path`; throws ScenarioError("<path>: key '<a.b>': expected <what>, got <value>").
Scenario load_scenario(const std::string& path);
/// The same from text (`source` names it in errors).
Scenario parse_scenario(const std::string& yaml_text, const std::string& source);

}  // namespace bluefoot::sim
