// A seeded random box world (scenario key `random_boxes`, the nav_* scenarios): `count`
// axis-aligned boxes of random footprint inside an area, none within `clearance_m` of the start or
// the goal, and each accepted only if the robot's footprint still has a free path from the start to
// the goal (free_path.h, with `gap_margin_m` more than the footprint so that the path is walkable,
// not just a grazing line). The same seed gives the same world (derive_seed(seed, "random_boxes")).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "world/terrain.h"

namespace bluefoot::sim {

struct RandomBoxesConfig {
  int count = 0;  ///< 0: no random boxes
  double side_min_m = 0.15;
  double side_max_m = 0.40;
  double height_m = 0.20;
  Eigen::Vector2d area_min_m{0.3, -0.9};
  Eigen::Vector2d area_max_m{1.9, 0.9};
  double clearance_m = 0.30;         ///< box footprint to start and goal
  double footprint_radius_m = 0.16;  ///< the robot (free_path.h)
  double gap_margin_m = 0.04;        ///< walkable: a gap this much wider than the footprint
  int max_tries = 400;               ///< candidate boxes drawn before giving up on the count
};

/// The boxes for the world; fewer than `count` only if max_tries candidates did not give them.
std::vector<BoxObstacle> random_boxes(const RandomBoxesConfig& config, uint64_t seed,
                                      const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                                      const std::vector<BoxObstacle>& fixed);

}  // namespace bluefoot::sim
