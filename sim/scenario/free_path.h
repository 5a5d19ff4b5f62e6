// The shortest path a robot of a given footprint can walk between two points among box obstacles:
// the boxes rasterised on a grid and inflated by the footprint radius (configuration space), then
// Dijkstra over 16 neighbours (knight moves as well, so a straight line off the grid axes costs at
// most 2.6 % more than its length) and string pulling along the found cells (a segment replaces
// a run of cells wherever the straight line between them is free). Used to build random worlds
// with a guaranteed path (random_boxes.h) and for the navigation runs' shortest_path_m (SPL).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "world/terrain.h"

namespace bluefoot::sim {

struct FreePathConfig {
  double cell_m = 0.02;               ///< grid resolution
  double footprint_radius_m = 0.16;   ///< obstacles grow by this much (docs/simulator.md)
  Eigen::Vector2d min_m{-1.0, -1.5};  ///< the searched area (outside it: blocked)
  Eigen::Vector2d max_m{3.0, 1.5};
};

struct FreePath {
  bool found = false;
  double length_m = 0.0;                ///< of the pulled path
  std::vector<Eigen::Vector2d> points;  ///< from start to goal
};

/// The shortest free path from `from` to `to` (both must be free, else not found).
FreePath shortest_free_path(const std::vector<BoxObstacle>& boxes, const Eigen::Vector2d& from,
                            const Eigen::Vector2d& to, const FreePathConfig& config);

/// Clearance from point p to the box's footprint (0 inside), m.
double box_distance_m(const BoxObstacle& b, const Eigen::Vector2d& p);

}  // namespace bluefoot::sim
