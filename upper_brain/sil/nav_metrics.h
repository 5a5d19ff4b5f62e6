// The navigation figures of a nav_* run (sim --json): goal_reached (the true trunk centre within
// success_radius_m of the goal, before any fall), time_to_goal_s (simulated time from the start of
// the run, stand-up included), path_length_m (the true trunk path, sampled every 0.1 s so that the
// gait's sway does not count as travel), shortest_path_m (scenario/free_path.h on the obstacles
// inflated by the robot's footprint, less the success radius: a path only has to reach the
// circle) and spl (success weighted by path length, P. Anderson et al., "On evaluation of embodied
// navigation agents", arXiv:1807.06757, 2018: S * l / max(p, l)).
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace bluefoot::sim {
class Simulation;
}

namespace bluefoot::upper {

struct NavMetricsConfig {
  double success_radius_m = 0.15;
  double sample_period_s = 0.1;
  /// Half the width of the stance (feet 0.13 m out from hips 0.092 m off the centre on the
  /// diagonals: about 0.16 m to each side), the grid search's inflation.
  double footprint_radius_m = 0.16;
};

struct NavFigures {
  bool goal_reached = false;
  double time_to_goal_s = 0.0;  ///< valid when goal_reached
  double path_length_m = 0.0;   ///< up to the goal (or the end of the run)
  bool have_shortest = false;   ///< the grid search found a path
  double shortest_path_m = 0.0;
  double spl = 0.0;
  double final_distance_m = 0.0;  ///< true trunk to goal at the end
  double min_distance_m = 0.0;    ///< closest approach
};

class NavMetrics {
 public:
  /// Reads the goal and the obstacles of `sim` (after its random boxes were made) and samples the
  /// true trunk after every physics step.
  NavMetrics(sim::Simulation& sim, const NavMetricsConfig& config = {});
  const NavFigures& figures() const { return f_; }
  bool reached() const { return f_.goal_reached; }

 private:
  void sample();

  sim::Simulation& sim_;
  NavMetricsConfig config_;
  NavFigures f_;
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d last_ = Eigen::Vector2d::Zero();
  double next_sample_s_ = 0.0;
};

}  // namespace bluefoot::upper
