// A global layer under the potential field (nav/potential_field.h): the tilted URG sees the ground
// only ~0.45 m ahead and the elevation map forgets what scrolls out of its 1.5 m window, so a
// purely reactive field walks into box mazes it cannot see out of. The planner keeps an
// obstacle memory in the odometry frame (8 m x 8 m at 5 cm: cells the map saw higher than a step
// are occupied, cells it saw at ground height are free again), inflates it by the robot's
// footprint and runs Dijkstra (8 neighbours) from the robot to the goal, treating never-seen
// cells as free (optimistic replanning, as D* Lite on unknown terrain: S. Koenig, M. Likhachev,
// "Fast replanning for navigation in unknown terrain", IEEE T-RO 2005). The field then follows a
// carrot on the path (lookahead_m ahead, in line of sight), its repulsion still keeping the
// robot off what it sees; the field's own local-minimum escape is left for when no path exists.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "terrain/elevation_map.h"

namespace bluefoot::upper {

struct GridPlannerModel {
  int cells = 160;  ///< per side
  double resolution_m = 0.05;
  double footprint_radius_m = 0.16;  ///< half the stance width (docs/upper_brain.md)
  double margin_m = 0.04;            ///< inflation beyond the footprint
  double clearance_cost_m = 0.25;    ///< cells nearer than this to an obstacle cost extra
  double clearance_weight = 2.0;     ///< extra cost per cell at the inflation border
  double lookahead_m = 0.40;
  double obstacle_height_m = 0.06;  ///< above the ground under the robot: an obstacle
  int occupied_hits = 2;            ///< map updates before a cell counts as occupied
};

struct PlanResult {
  bool found = false;
  double length_m = 0.0;
  Eigen::Vector2d carrot = Eigen::Vector2d::Zero();  ///< odometry frame
  bool carrot_is_goal = false;
};

class GridPlanner {
 public:
  /// Memory centred on `origin` (odometry frame).
  explicit GridPlanner(const GridPlannerModel& model = GridPlannerModel{},
                       const Eigen::Vector2d& origin = Eigen::Vector2d::Zero());
  /// Takes the map's observed cells in; `ground_z_m` the ground height under the robot.
  void update(const ElevationMap& map, double ground_z_m);
  /// Plans from `robot` to `goal` (odometry frame). Not found: the robot or the goal is outside
  /// the memory, or every way is blocked.
  PlanResult plan(const Eigen::Vector2d& robot, const Eigen::Vector2d& goal);
  bool occupied(const Eigen::Vector2d& p) const;
  int occupied_cells() const;

 private:
  bool cell_of(const Eigen::Vector2d& p, int* i, int* j) const;
  Eigen::Vector2d centre(int i, int j) const;
  void inflate();
  bool line_free(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  GridPlannerModel m_;
  Eigen::Vector2d origin_;  ///< lower-left corner
  std::vector<int8_t> hits_;
  std::vector<float> cost_;  ///< < 0: blocked (inflated), else the extra cost of the cell
  bool dirty_ = true;
  std::vector<double> dist_;
  std::vector<int> prev_;
};

}  // namespace bluefoot::upper
