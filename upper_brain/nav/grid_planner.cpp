#include "nav/grid_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace bluefoot::upper {

GridPlanner::GridPlanner(const GridPlannerModel& model, const Eigen::Vector2d& origin)
    : m_(model),
      origin_(origin - Eigen::Vector2d::Constant(0.5 * model.cells * model.resolution_m)),
      hits_(static_cast<size_t>(model.cells * model.cells), 0),
      cost_(hits_.size(), 0.0f) {}

bool GridPlanner::cell_of(const Eigen::Vector2d& p, int* i, int* j) const {
  if (!p.allFinite()) {
    return false;
  }
  const double fi = std::floor((p.x() - origin_.x()) / m_.resolution_m);
  const double fj = std::floor((p.y() - origin_.y()) / m_.resolution_m);
  if (fi < 0.0 || fj < 0.0 || fi >= m_.cells || fj >= m_.cells) {
    return false;
  }
  *i = static_cast<int>(fi);
  *j = static_cast<int>(fj);
  return true;
}

Eigen::Vector2d GridPlanner::centre(int i, int j) const {
  return origin_ + m_.resolution_m * Eigen::Vector2d(i + 0.5, j + 0.5);
}

void GridPlanner::update(const ElevationMap& map, double ground_z) {
  // Each planner cell takes the verdict of the map cells in it: one high cell makes it an
  // obstacle sighting, observed ground alone a free sighting.
  const int n = map.cells();
  std::vector<int8_t> verdict(hits_.size(), 0);  // 0 unseen, 1 ground, 2 obstacle
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (map.state(i, j) != CellState::kObserved) {
        continue;
      }
      const Eigen::Vector2d w(map.origin_x_m() + (i + 0.5) * map.resolution_m(),
                              map.origin_y_m() + (j + 0.5) * map.resolution_m());
      int a = 0, b = 0;
      if (!cell_of(w, &a, &b)) {
        continue;
      }
      const bool high =
          static_cast<double>(map.cell(i, j).height_m) > ground_z + m_.obstacle_height_m;
      int8_t& v = verdict[static_cast<size_t>(b * m_.cells + a)];
      v = std::max<int8_t>(v, high ? 2 : 1);
    }
  }
  for (size_t k = 0; k < hits_.size(); ++k) {
    const int8_t before = hits_[k] >= m_.occupied_hits;
    if (verdict[k] == 2) {
      hits_[k] = static_cast<int8_t>(std::min(hits_[k] + 1, 100));
    } else if (verdict[k] == 1) {
      hits_[k] = static_cast<int8_t>(std::max(hits_[k] - 1, 0));
    }
    dirty_ |= (hits_[k] >= m_.occupied_hits) != static_cast<bool>(before);
  }
}

bool GridPlanner::occupied(const Eigen::Vector2d& p) const {
  int i = 0, j = 0;
  return cell_of(p, &i, &j) && hits_[static_cast<size_t>(j * m_.cells + i)] >= m_.occupied_hits;
}

int GridPlanner::occupied_cells() const {
  return static_cast<int>(std::count_if(hits_.begin(), hits_.end(),
                                        [this](int8_t h) { return h >= m_.occupied_hits; }));
}

void GridPlanner::inflate() {
  // Distance of every cell to the nearest occupied one (brute force over a bounded window).
  const double block = m_.footprint_radius_m + m_.margin_m;
  const double reach = block + m_.clearance_cost_m;
  const int r = static_cast<int>(std::ceil(reach / m_.resolution_m));
  std::fill(cost_.begin(), cost_.end(), 0.0f);
  for (int j = 0; j < m_.cells; ++j) {
    for (int i = 0; i < m_.cells; ++i) {
      if (hits_[static_cast<size_t>(j * m_.cells + i)] < m_.occupied_hits) {
        continue;
      }
      for (int dj = -r; dj <= r; ++dj) {
        for (int di = -r; di <= r; ++di) {
          const int a = i + di, b = j + dj;
          if (a < 0 || b < 0 || a >= m_.cells || b >= m_.cells) {
            continue;
          }
          const double d = m_.resolution_m * std::hypot(di, dj);
          float& c = cost_[static_cast<size_t>(b * m_.cells + a)];
          if (d < block) {
            c = -1.0f;
          } else if (d < reach && c >= 0.0f) {
            const double extra = m_.clearance_weight * (reach - d) / m_.clearance_cost_m;
            c = std::max(c, static_cast<float>(extra));
          }
        }
      }
    }
  }
  dirty_ = false;
}

bool GridPlanner::line_free(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5 * m_.resolution_m))));
  int ai = -1, aj = -1;
  cell_of(a, &ai, &aj);
  for (int k = 0; k <= n; ++k) {
    int i = 0, j = 0;
    if (!cell_of(a + (b - a) * (static_cast<double>(k) / n), &i, &j)) {
      return false;
    }
    // Blocked cells stop the line, but not the robot's own (it may stand in a border).
    if (cost_[static_cast<size_t>(j * m_.cells + i)] < 0.0f && !(i == ai && j == aj)) {
      return false;
    }
  }
  return true;
}

PlanResult GridPlanner::plan(const Eigen::Vector2d& robot, const Eigen::Vector2d& goal) {
  PlanResult out;
  if (dirty_) {
    inflate();
  }
  int si = 0, sj = 0, gi = 0, gj = 0;
  if (!cell_of(robot, &si, &sj) || !cell_of(goal, &gi, &gj)) {
    return out;
  }
  const size_t n = cost_.size();
  dist_.assign(n, std::numeric_limits<double>::infinity());
  prev_.assign(n, -1);
  // From the goal outward, so that the path is read from the robot forward. The robot's own
  // cell may be inside an inflated border (it walked near a box): it is allowed to leave it.
  const int start = gj * m_.cells + gi, target = sj * m_.cells + si;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist_[static_cast<size_t>(start)] = 0.0;
  open.push({0.0, start});
  static constexpr int kMoves[8][2] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1},
                                       {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist_[static_cast<size_t>(u)]) {
      continue;
    }
    if (u == target) {
      break;
    }
    const int ui = u % m_.cells, uj = u / m_.cells;
    for (const auto& mv : kMoves) {
      const int vi = ui + mv[0], vj = uj + mv[1];
      if (vi < 0 || vj < 0 || vi >= m_.cells || vj >= m_.cells) {
        continue;
      }
      const int v = vj * m_.cells + vi;
      const float c = cost_[static_cast<size_t>(v)];
      if (c < 0.0f && v != target) {
        continue;
      }
      const double step = m_.resolution_m * std::hypot(mv[0], mv[1]);
      const double nd = d + step * (1.0 + static_cast<double>(std::max(0.0f, c)));
      if (nd < dist_[static_cast<size_t>(v)]) {
        dist_[static_cast<size_t>(v)] = nd;
        prev_[static_cast<size_t>(v)] = u;
        open.push({nd, v});
      }
    }
  }
  if (!std::isfinite(dist_[static_cast<size_t>(target)])) {
    return out;
  }
  out.found = true;
  // Walk from the robot toward the goal: length, and the farthest cell within the lookahead
  // still in straight sight.
  out.carrot = goal;
  out.carrot_is_goal = true;
  double along = 0.0;
  Eigen::Vector2d last = robot;
  bool carrot_set = false;
  for (int v = prev_[static_cast<size_t>(target)]; v != -1; v = prev_[static_cast<size_t>(v)]) {
    const Eigen::Vector2d p = v == start ? goal : centre(v % m_.cells, v / m_.cells);
    along += (p - last).norm();
    last = p;
    if (!carrot_set && (along > m_.lookahead_m || !line_free(robot, p))) {
      carrot_set = true;
      out.carrot_is_goal = false;
    }
    if (!carrot_set || v == prev_[static_cast<size_t>(target)]) {
      out.carrot = p;  // at least the first cell of the path
    }
  }
  out.length_m = along;
  if (!carrot_set) {
    out.carrot = goal;
  }
  return out;
}

}  // namespace bluefoot::upper
