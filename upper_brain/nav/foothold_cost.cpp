#include "nav/foothold_cost.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace bluefoot::upper {

namespace {

// The heights and observed flags of a square of cells, read from the map once per query (the
// map's state() ages variances and wraps ring indices: too slow to call per candidate).
struct Patch {
  static constexpr int kMax = 64;
  int i0 = 0, j0 = 0, n = 0;
  std::array<float, kMax * kMax> h{};
  std::array<uint8_t, kMax * kMax> ok{};
  bool observed(int i, int j) const {
    const int a = i - i0, b = j - j0;
    return a >= 0 && b >= 0 && a < n && b < n && ok[static_cast<size_t>(a * n + b)];
  }
  double height(int i, int j) const { return h[static_cast<size_t>((i - i0) * n + (j - j0))]; }
};

void read_patch(const ElevationMap& map, int ci, int cj, int half, Patch* p) {
  p->n = std::min(2 * half + 1, Patch::kMax);
  p->i0 = ci - p->n / 2;
  p->j0 = cj - p->n / 2;
  for (int a = 0; a < p->n; ++a) {
    for (int b = 0; b < p->n; ++b) {
      const int i = p->i0 + a, j = p->j0 + b;
      const bool in = i >= 0 && j >= 0 && i < map.cells() && j < map.cells();
      const size_t k = static_cast<size_t>(a * p->n + b);
      p->ok[k] = in && map.state(i, j) == CellState::kObserved;
      p->h[k] = p->ok[k] ? map.cell(i, j).height_m : 0.0f;
    }
  }
}

FootholdCost cost_at(const Patch& patch, double res, const FootholdModel& m, int ci, int cj,
                     double ref, const FootPlane* given) {
  FootholdCost c;
  const int w = std::max(1, static_cast<int>(std::lround(m.foot_radius_m / res)));
  // Least-squares plane z = a dx + b dy + h over the observed cells of the foot window. A window
  // with more than a third of its cells unseen is refused: the foot would stand on the unknown.
  // (A lone unseen cell between observed ones is a gap in the scan pattern, not a hole in the
  // ground; the map itself never fills it in.)
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  int n = 0, total = 0;
  for (int i = ci - w; i <= ci + w; ++i) {
    for (int j = cj - w; j <= cj + w; ++j) {
      ++total;
      if (!patch.observed(i, j)) {
        continue;
      }
      const Eigen::Vector3d r((i - ci) * res, (j - cj) * res, 1.0);
      A += r * r.transpose();
      rhs += r * patch.height(i, j);
      ++n;
    }
  }
  if (3 * n < 2 * total || n < 3 || (given && !given->valid)) {
    return c;
  }
  const Eigen::Vector3d p = given ? Eigen::Vector3d(given->a, given->b, given->h_m)
                                  : Eigen::Vector3d(A.ldlt().solve(rhs));
  double ss = 0.0;
  for (int i = ci - w; i <= ci + w; ++i) {
    for (int j = cj - w; j <= cj + w; ++j) {
      if (!patch.observed(i, j))
        continue;
      const double e =
          patch.height(i, j) - (p.x() * (i - ci) * res + p.y() * (j - cj) * res + p.z());
      ss += e * e;
    }
  }
  c.height_m = p.z();
  c.slope_rad = std::atan(std::hypot(p.x(), p.y()));
  c.roughness_m = std::sqrt(ss / n);
  c.step_m = std::abs(p.z() - ref);
  // Nearest edge: an observed cell within edge_safe whose height leaves the plane by
  // edge_threshold, or an unseen cell most of whose neighbours are unseen too (a region we know
  // nothing about is treated as an edge; a lone sampling gap is not).
  const int e = static_cast<int>(std::ceil(m.edge_safe_m / res));
  double best2 = m.edge_safe_m * m.edge_safe_m;
  for (int i = ci - e; i <= ci + e; ++i) {
    for (int j = cj - e; j <= cj + e; ++j) {
      const double dx = (i - ci) * res, dy = (j - cj) * res;
      const double d2 = dx * dx + dy * dy;
      if (d2 >= best2) {
        continue;
      }
      bool edge;
      if (patch.observed(i, j)) {
        edge =
            std::abs(patch.height(i, j) - (p.x() * dx + p.y() * dy + p.z())) > m.edge_threshold_m;
      } else {
        int seen = 0;
        for (int a = -1; a <= 1; ++a)
          for (int b = -1; b <= 1; ++b)
            seen += (a || b) && patch.observed(i + a, j + b);
        edge = seen < 4;
      }
      if (edge) {
        best2 = d2;
      }
    }
  }
  c.edge_distance_m = std::sqrt(best2);
  c.valid = c.slope_rad <= m.max_slope_rad && c.roughness_m <= m.max_roughness_m &&
            c.step_m <= m.max_step_m && c.edge_distance_m > m.foot_radius_m;
  c.cost = m.w_slope * c.slope_rad / m.max_slope_rad +
           m.w_roughness * c.roughness_m / m.max_roughness_m + m.w_step * c.step_m / m.max_step_m +
           m.w_edge * std::max(0.0, 1.0 - c.edge_distance_m / m.edge_safe_m);
  return c;
}

int reach_cells(const FootholdModel& m, double res) {
  return std::max(1, static_cast<int>(std::lround(m.foot_radius_m / res))) +
         static_cast<int>(std::ceil(m.edge_safe_m / res)) + 2;
}

}  // namespace

FootholdCost foothold_cost(const ElevationMap& map, const FootholdModel& m, double x, double y,
                           double ref) {
  int ci, cj;
  if (!map.index_of(x, y, &ci, &cj)) {
    return FootholdCost{};
  }
  Patch patch;
  read_patch(map, ci, cj, reach_cells(m, map.resolution_m()), &patch);
  return cost_at(patch, map.resolution_m(), m, ci, cj, ref, nullptr);
}

Foothold best_foothold(const ElevationMap& map, const FootholdModel& m, double x, double y,
                       double ref, const FootPlaneSource* planes) {
  Foothold best;
  int ci, cj;
  if (!map.index_of(x, y, &ci, &cj)) {
    return best;
  }
  const double res = map.resolution_m();
  const int r = static_cast<int>(std::floor(m.search_radius_m / res));
  Patch patch;
  read_patch(map, ci, cj, r + reach_cells(m, res), &patch);
  // Cell centre of the nominal point, so candidates sit on cell centres.
  const double x0 = map.origin_x_m() + (ci + 0.5) * res;
  const double y0 = map.origin_y_m() + (cj + 0.5) * res;
  double best_cost = INFINITY;
  for (int di = -r; di <= r; ++di) {
    for (int dj = -r; dj <= r; ++dj) {
      const double cx = x0 + di * res, cy = y0 + dj * res;
      const double shift = std::hypot(cx - x, cy - y);
      if (shift > m.search_radius_m) {
        continue;
      }
      FootPlane given;
      if (planes) {
        given = (*planes)(ci + di, cj + dj);
      }
      const FootholdCost c =
          cost_at(patch, res, m, ci + di, cj + dj, ref, planes ? &given : nullptr);
      if (!c.valid) {
        continue;
      }
      const double total = c.cost + m.w_shift * shift / m.search_radius_m;
      if (total < best_cost) {
        best_cost = total;
        best.found = true;
        best.x_m = cx;
        best.y_m = cy;
        best.z_m = c.height_m;
        best.cost = c;
      }
    }
  }
  return best;
}

}  // namespace bluefoot::upper
