#include "scenario/random_boxes.h"

#include <algorithm>
#include <cmath>

#include "scenario/free_path.h"
#include "support/rng.h"

namespace bluefoot::sim {

std::vector<BoxObstacle> random_boxes(const RandomBoxesConfig& c, uint64_t seed,
                                      const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                                      const std::vector<BoxObstacle>& fixed) {
  std::vector<BoxObstacle> out;
  if (c.count <= 0) {
    return out;
  }
  Rng rng(derive_seed(seed, "random_boxes"));
  FreePathConfig fp;
  fp.footprint_radius_m = c.footprint_radius_m + c.gap_margin_m;
  const Eigen::Vector2d lo = start.cwiseMin(goal).cwiseMin(c.area_min_m);
  const Eigen::Vector2d hi = start.cwiseMax(goal).cwiseMax(c.area_max_m);
  // The searched area: the box area and the ends with room to walk around everything.
  fp.min_m = lo - Eigen::Vector2d::Constant(0.6);
  fp.max_m = hi + Eigen::Vector2d::Constant(0.6);
  std::vector<BoxObstacle> all = fixed;
  for (int tries = 0; tries < c.max_tries && static_cast<int>(out.size()) < c.count; ++tries) {
    BoxObstacle b;
    b.size_m[0] = c.side_min_m + (c.side_max_m - c.side_min_m) * rng.uniform();
    b.size_m[1] = c.side_min_m + (c.side_max_m - c.side_min_m) * rng.uniform();
    b.size_m[2] = c.height_m;
    b.position_m[0] = c.area_min_m.x() + (c.area_max_m.x() - c.area_min_m.x()) * rng.uniform();
    b.position_m[1] = c.area_min_m.y() + (c.area_max_m.y() - c.area_min_m.y()) * rng.uniform();
    b.position_m[2] = 0.5 * c.height_m;
    b.yaw_rad = 0.0;  // axis-aligned, as the upper brain's camera renderer draws boxes
    if (box_distance_m(b, start) < c.clearance_m || box_distance_m(b, goal) < c.clearance_m) {
      continue;
    }
    all.push_back(b);
    if (!shortest_free_path(all, start, goal, fp).found) {
      all.pop_back();  // it would close the way: draw another
      continue;
    }
    out.push_back(b);
  }
  return out;
}

}  // namespace bluefoot::sim
