// A simulation scenario (sim/scenarios/*.yaml): terrain, friction, disturbances, sensor noise,
// the command sequence, duration and seed. Loaded with yaml-cpp; every key is checked,
// and a bad file gets a ScenarioError naming the file, the key and what was expected.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "control/stand_controller.h"
#include "link/uart_line.h"
#include "scenario/faults.h"
#include "scenario/random_boxes.h"
#include "sensors/battery_model.h"
#include "sensors/imu_sensor.h"
#include "sensors/lidar_sensor.h"
#include "world/world.h"

namespace bluefoot::sim {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The physical bounds of the scenario keys that have no narrower range (docs/simulator.md,
// "Scenario ranges"). Each is far beyond anything the 2 kg robot meets and near enough that ODE
// and the float32 firmware still compute with it.
inline constexpr double kMinDuration_s = 0.001;    ///< one physics step
inline constexpr double kMaxDuration_s = 86400.0;  ///< one day of simulated time
inline constexpr double kMaxPosition_m = 100.0;    ///< start and obstacle positions, |x|, |y|, |z|
inline constexpr double kMinObstacle_m = 0.001;    ///< obstacle sides: positive, at least 1 mm
inline constexpr double kMaxObstacle_m = 20.0;     ///< and at most the terrain's extent
inline constexpr double kMaxForce_N = 100.0;       ///< push, per axis: 5 x the robot's weight
inline constexpr double kMaxImpulse_Ns = 10.0;     ///< per axis: 5 m/s to the 2 kg robot
inline constexpr double kMaxMount_m = 0.5;         ///< points on the trunk (sensors, pushes)
inline constexpr size_t kMaxScenarioBytes = 1U << 20;  ///< a scenario file is at most 1 MiB

/// One commanded segment: from `time_s` on, walk with this gait, speed and turn rate.
struct CommandSegment {
  double time_s = 0.0;
  std::string gait = "walk";  ///< "walk" or "trot" (the gait controller's issue)
  double speed_mps = 0.0;     ///< forward speed in the trunk's heading
  double turn_radps = 0.0;    ///< yaw rate
  double lateral_mps = 0.0;   ///< sideways speed (body y)
  /// Script text sent instead of the one made from the fields (firmware controller; "" = none).
  std::string script;
};

struct Scenario {
  std::string name;
  std::string source;  ///< the file it came from
  double duration_s = 60.0;
  uint64_t seed = 1;
  Eigen::Vector3d start_xyz_m = Eigen::Vector3d::Zero();  ///< trunk start over the ground, m
  double start_yaw_rad = 0.0;
  WorldConfig world;
  /// "firmware" (default): the motion brain application in SIL, the commands reaching it as EXI
  /// scripts; "stand": the test controller (sit, stand up through the IK, hold) for physics tests.
  std::string controller_type = "firmware";
  StandControllerConfig controller = stand_config_from();  ///< the `controller:` map
  /// `controller.params`: firmware parameters to set before the run (full table names, values
  /// range-checked when read).
  std::vector<std::pair<std::string, double>> firmware_params;
  std::vector<CommandSegment> commands;
  ImuConfig imu;
  bool imu_enabled = true;
  std::vector<LidarConfig> lidars;
  BatteryConfig battery;
  double truth_rate_hz = 100.0;   ///< lcmt_sim_truth in the log
  double feedback_rate_hz = 0.0;  ///< lcmt_joint_feedback; 0: the servo bus rate of the model
  FaultsConfig faults;            ///< `faults:` (scenario/faults.h)
  /// `goal: {position_m: [X, Y]}`: the coloured goal object on the ground (a marker the camera
  /// sees; no collision, the LIDARs do not see it), the target of the nav_* runs.
  std::optional<Eigen::Vector2d> goal_xy_m;
  /// `random_boxes:` (scenario/random_boxes.h): seeded boxes added to `obstacles` when the run
  /// is built (so that --seed picks the world); needs `goal`.
  RandomBoxesConfig random_boxes;
};

/// Loads `path` (a regular file of at most kMaxScenarioBytes); throws
/// ScenarioError("<path>: key '<a.b>': expected <what>, got <value> (line N)"). Invalid UTF-8,
/// a key given twice, a second YAML document, an empty list entry, an integer not in decimal
/// and any value outside its range are errors.
Scenario load_scenario(const std::string& path);
/// The same from text (`source` names it in errors).
Scenario parse_scenario(const std::string& yaml_text, const std::string& source);

/// Command-line values (as typed) for scenario keys. Each is checked by the reader of the key it
/// overrides, against the same range, with the same message ("--duration: key
/// 'duration_s': expected ..."). speed, turn and gait replace the command sequence by one segment.
struct ScenarioOverrides {
  std::optional<std::string> duration_s;  ///< --duration -> duration_s
  std::optional<std::string> seed;        ///< --seed -> seed
  std::optional<std::string> friction;    ///< --friction -> physics.friction
  std::optional<std::string> stepper;     ///< --stepper -> physics.stepper
  std::optional<std::string> iterations;  ///< --iterations -> physics.iterations
  std::optional<std::string> gait;        ///< --gait -> commands[0].gait
  std::optional<std::string> speed_mps;   ///< --speed -> commands[0].speed_mps
  std::optional<std::string> turn_radps;  ///< --turn -> commands[0].turn_radps
};
/// Applies `o` to `s`; throws ScenarioError for a value the scenario key would refuse.
void apply_overrides(Scenario& s, const ScenarioOverrides& o);

}  // namespace bluefoot::sim
