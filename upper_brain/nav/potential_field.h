// Potential-field navigation from the LIDAR (thesis 6.1.1): an attractive field toward the goal
// and repulsive fields from obstacle points (O. Khatib, "Real-time obstacle avoidance for
// manipulators and mobile robots", IJRR 1986), turned into the gait's forward speed and turn rate.
// The classic failures (Koren & Borenstein, ICRA 1991) are handled:
//  - goal near an obstacle (GNRON): the repulsion is scaled by the distance to the goal (Ge & Cui,
//    "New potential functions for mobile robot path planning", IEEE TRA 2000), so it vanishes
//    there;
//  - many points on one wall: only the nearest point per 10 deg sector repels, so a wall is not
//    stronger than a post and a gap wider than the robot stays open (narrow passages);
//  - oscillation: the commanded heading is low-pass filtered and the turn rate limited;
//  - local minima: when progress to the goal stalls far from it, the robot follows the obstacle
//    boundary (tangent to the repulsion, on a fixed side) until it is closer to the goal than where
//    it got stuck (a Bug-2-like escape), then the field takes over again.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

namespace bluefoot::upper {

struct PotentialFieldModel {
  double k_attract = 1.0;  ///< per m, saturated at attract_saturation_m
  double attract_saturation_m = 1.0;
  double attract_floor_m = 0.3;  ///< below, the pull stays k_attract * floor
  double k_repulse = 0.02;
  double influence_m = 0.35;     ///< obstacles farther than this do not repel
  double max_repulse = 1.0;      ///< cap of one obstacle's push (same units as k_attract * m)
  double robot_radius_m = 0.12;  ///< BlueFoot's footprint half-diagonal (~0.24 m square)
  double max_speed_mps = 0.10;   ///< thesis 5: gaits tested to 100 mm/s
  double max_turn_radps = 0.6;
  double heading_filter_s = 0.4;  ///< time constant of the heading low-pass
  double goal_tolerance_m = 0.10;
  double slow_radius_m = 0.3;
  double stall_window_s = 4.0;  ///< no progress over this long: a local minimum
  double stall_progress_m = 0.03;
  double escape_timeout_s =
      120.0;  ///< an escape that has not got closer by then tries the other side
};

struct NavCommand {
  double forward_mps = 0.0;
  double turn_radps = 0.0;
  bool at_goal = false;
  bool escaping = false;  ///< following a boundary out of a local minimum
};

class PotentialField {
 public:
  explicit PotentialField(const PotentialFieldModel& model = PotentialFieldModel{});
  /// One update: goal and obstacle points in the robot frame (x forward, y left), the robot's
  /// distance travelled toward the goal measured by its own pose, period dt.
  NavCommand update(const Eigen::Vector2d& goal_B, const std::vector<Eigen::Vector2d>& obstacles_B,
                    double dt_s);
  /// The force the field exerts (robot frame) for the last update, for tests and logs.
  const Eigen::Vector2d& force() const { return force_; }
  void reset();
  /// Off while a global planner (grid_planner.h) routes around the obstacles: the stall test
  /// measures progress to the goal, which a carrot on a detour does not show.
  void set_escape_enabled(bool on);

 private:
  PotentialFieldModel m_;
  Eigen::Vector2d force_ = Eigen::Vector2d::Zero();
  double heading_ = 0.0;  ///< filtered heading of the command, robot frame
  double time_s_ = 0.0;
  double best_dist_ = 1e9;  ///< best distance to the goal seen
  double best_time_ = 0.0;
  bool escaping_ = false;
  double escape_dist_ = 0.0;  ///< distance to the goal when the escape began
  double escape_start_s_ = 0.0;
  int escape_side_ = 1;  ///< +1 keep the obstacle on the right
  bool escape_enabled_ = true;
};

}  // namespace bluefoot::upper
