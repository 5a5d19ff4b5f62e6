#include "scenario/free_path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace bluefoot::sim {

double box_distance_m(const BoxObstacle& b, const Eigen::Vector2d& p) {
  // Into the box's frame (yaw about z), then the distance to an axis-aligned rectangle.
  const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
  const double dx = p.x() - b.position_m[0], dy = p.y() - b.position_m[1];
  const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
  const double ex = std::max(0.0, std::abs(lx) - 0.5 * b.size_m[0]);
  const double ey = std::max(0.0, std::abs(ly) - 0.5 * b.size_m[1]);
  return std::hypot(ex, ey);
}

namespace {

struct Grid {
  int nx = 0, ny = 0;
  double cell = 0.02;
  Eigen::Vector2d origin;
  std::vector<uint8_t> blocked;
  int index(int i, int j) const { return j * nx + i; }
  bool inside(int i, int j) const { return i >= 0 && j >= 0 && i < nx && j < ny; }
  bool free(int i, int j) const { return inside(i, j) && !blocked[index(i, j)]; }
  Eigen::Vector2d centre(int i, int j) const {
    return origin + cell * Eigen::Vector2d(i + 0.5, j + 0.5);
  }
  bool cell_of(const Eigen::Vector2d& p, int* i, int* j) const {
    *i = static_cast<int>(std::floor((p.x() - origin.x()) / cell));
    *j = static_cast<int>(std::floor((p.y() - origin.y()) / cell));
    return inside(*i, *j);
  }
};

Grid make_grid(const std::vector<BoxObstacle>& boxes, const FreePathConfig& c) {
  Grid g;
  g.cell = c.cell_m;
  g.origin = c.min_m;
  g.nx = std::max(1, static_cast<int>(std::ceil((c.max_m.x() - c.min_m.x()) / c.cell_m)));
  g.ny = std::max(1, static_cast<int>(std::ceil((c.max_m.y() - c.min_m.y()) / c.cell_m)));
  g.blocked.assign(static_cast<size_t>(g.nx) * static_cast<size_t>(g.ny), 0);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const Eigen::Vector2d p = g.centre(i, j);
      for (const BoxObstacle& b : boxes) {
        if (box_distance_m(b, p) < c.footprint_radius_m) {
          g.blocked[static_cast<size_t>(g.index(i, j))] = 1;
          break;
        }
      }
    }
  }
  return g;
}

// Free straight line between two points: sampled at a quarter cell.
bool line_free(const Grid& g, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / (0.25 * g.cell))));
  for (int k = 0; k <= n; ++k) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / n);
    int i = 0, j = 0;
    if (!g.cell_of(p, &i, &j) || !g.free(i, j)) {
      return false;
    }
  }
  return true;
}

}  // namespace

FreePath shortest_free_path(const std::vector<BoxObstacle>& boxes, const Eigen::Vector2d& from,
                            const Eigen::Vector2d& to, const FreePathConfig& config) {
  FreePath out;
  const Grid g = make_grid(boxes, config);
  int si = 0, sj = 0, gi = 0, gj = 0;
  if (!g.cell_of(from, &si, &sj) || !g.cell_of(to, &gi, &gj) || !g.free(si, sj) ||
      !g.free(gi, gj)) {
    return out;
  }
  static constexpr int kMoves[16][2] = {{1, 0},  {-1, 0},  {0, 1},  {0, -1}, {1, 1},  {1, -1},
                                        {-1, 1}, {-1, -1}, {2, 1},  {2, -1}, {-2, 1}, {-2, -1},
                                        {1, 2},  {1, -2},  {-1, 2}, {-1, -2}};
  const size_t n = g.blocked.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> prev(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const int start = g.index(si, sj), goal = g.index(gi, gj);
  dist[static_cast<size_t>(start)] = 0.0;
  open.push({0.0, start});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist[static_cast<size_t>(u)]) {
      continue;
    }
    if (u == goal) {
      break;
    }
    const int ui = u % g.nx, uj = u / g.nx;
    for (const auto& m : kMoves) {
      const int vi = ui + m[0], vj = uj + m[1];
      if (!g.free(vi, vj)) {
        continue;
      }
      // A knight or diagonal move must not cut a blocked corner.
      if ((std::abs(m[0]) + std::abs(m[1]) > 1) &&
          !line_free(g, g.centre(ui, uj), g.centre(vi, vj))) {
        continue;
      }
      const int v = g.index(vi, vj);
      const double nd = d + g.cell * std::hypot(m[0], m[1]);
      if (nd < dist[static_cast<size_t>(v)]) {
        dist[static_cast<size_t>(v)] = nd;
        prev[static_cast<size_t>(v)] = u;
        open.push({nd, v});
      }
    }
  }
  if (!std::isfinite(dist[static_cast<size_t>(goal)])) {
    return out;
  }
  std::vector<Eigen::Vector2d> cells;
  for (int v = goal; v != -1; v = prev[static_cast<size_t>(v)]) {
    cells.push_back(g.centre(v % g.nx, v / g.nx));
  }
  std::reverse(cells.begin(), cells.end());
  cells.front() = from;
  cells.back() = to;
  // String pulling: from each kept point, on along the cells while the straight line stays free.
  out.points.push_back(from);
  size_t at = 0;
  while (at + 1 < cells.size()) {
    size_t next = at + 1;
    for (size_t k = at + 2; k < cells.size() && line_free(g, cells[at], cells[k]); ++k) {
      next = k;
    }
    out.length_m += (cells[next] - cells[at]).norm();
    out.points.push_back(cells[next]);
    at = next;
  }
  out.found = true;
  return out;
}

}  // namespace bluefoot::sim
