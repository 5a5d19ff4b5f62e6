#include "sil/stairs_accuracy.h"

#include <algorithm>
#include <cmath>

#include "sil/odroid_sil.h"
#include "terrain/elevation_map.h"
#include "terrain/pcl_terrain.h"

namespace bluefoot::upper {

namespace {

/// The left border of the first observed cell at or above `mid` after an observed cell below
/// it, searching x in [x0, x1) along y; NaN if there is none.
double crossing_x(const ElevationMap& map, double x0, double x1, double y, double mid) {
  const double res = map.resolution_m();
  for (double x = x0; x < x1; x += res) {
    int i, j, i2, j2;
    if (!map.index_of(x, y, &i, &j) || !map.index_of(x + res, y, &i2, &j2))
      continue;
    if (map.state(i, j) != CellState::kObserved || map.state(i2, j2) != CellState::kObserved)
      continue;
    if (static_cast<double>(map.cell(i, j).height_m) < mid &&
        static_cast<double>(map.cell(i2, j2).height_m) >= mid) {
      return map.origin_x_m() + i2 * res;
    }
  }
  return NAN;
}

}  // namespace

StairsAccuracy stairs_accuracy(const ElevationMap& map, const StairsGeometry& g) {
  StairsAccuracy a;
  for (const StepPlane& p : segment_planes(map, 6, 150))
    a.plane_heights_m.push_back(p.height_m);
  for (int s = 0; s <= g.steps; ++s) {
    double best = INFINITY;
    for (double h : a.plane_heights_m)
      best = std::min(best, std::abs(h - s * g.rise_m));
    a.level_error_m.push_back(best);
    a.worst_level_error_m = std::max(a.worst_level_error_m, best);
  }
  for (int e = 0; e < g.steps; ++e) {
    const double edge_x = g.first_edge_x_m + e * g.run_m;
    std::vector<double> row;
    for (double y : g.lines_y_m) {
      // Within half a tread of the edge: the crossing of this riser, not a neighbour's.
      const double x = crossing_x(map, edge_x - 0.05, edge_x + 0.05, y, (e + 0.5) * g.rise_m);
      row.push_back(x - edge_x);
      if (std::isfinite(x)) {
        ++a.edges_found;
        a.worst_edge_error_m = std::max(a.worst_edge_error_m, std::abs(x - edge_x));
      } else {
        ++a.edges_missing;
      }
    }
    a.edge_error_m.push_back(row);
  }
  return a;
}

StairsAccuracy stairs_accuracy(const OdroidSil& sil, const StairsGeometry& g) {
  return stairs_accuracy(sil.map(), g);
}

}  // namespace bluefoot::upper
