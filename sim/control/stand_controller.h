// The test controller of the default scenario until the gait exists: holds the sitting pose,
// rises to standing through the kinematics library's IK (feet fixed under the hips in the hip
// frames, trunk height interpolated), then holds. Sends goal positions at the servo bus rate,
// like the lower brain; it knows nothing of the simulator.
#pragma once

#include <array>

#include "bluefoot/params/stand_params.h"
#include "bluefoot/robot_model/robot_model.h"

namespace bluefoot::sim {

/// The scenario's `controller:` map. Defaults and ranges: the parameter table's `stand` group
/// (firmware/lib/params/schema/stand.toml, docs/parameters.md).
struct StandControllerConfig {
  double sit_s;           ///< hold the sitting pose this long, s
  double rise_s;          ///< then rise over this long, s
  double sit_height_m;    ///< trunk origin above the foot contact plane, sitting, m
  double stand_height_m;  ///< standing; 0 = the robot model's standing height, m
  double foot_radius_m;   ///< foot centre from the hip-yaw axis, horizontal, m
};

/// The configuration of a parameter set (the defaults: params::kStandDefaults).
StandControllerConfig stand_config_from(const params::StandParams& p = params::kStandDefaults);

class StandController {
 public:
  StandController(const RobotModel& model, const StandControllerConfig& config);
  /// Joint goals for time t_s since the start (rad, index 4*leg + j). Status bits of the IK
  /// (bluefoot::IkStatus, OR over the legs) in `ik_status`.
  std::array<double, kJointCount> goals(double t_s, uint8_t* ik_status = nullptr) const;
  /// Trunk height the controller wants at t_s, m.
  double height_at(double t_s) const;
  /// True once the rise is over.
  bool standing(double t_s) const { return t_s >= config_.sit_s + config_.rise_s; }
  const StandControllerConfig& config() const { return config_; }

 private:
  const RobotModel& model_;
  StandControllerConfig config_;
};

}  // namespace bluefoot::sim
