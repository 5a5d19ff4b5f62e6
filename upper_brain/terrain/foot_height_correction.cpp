#include "terrain/foot_height_correction.h"

#include <algorithm>
#include <cmath>

namespace bluefoot::upper {

FootHeightCorrection::FootHeightCorrection(const FootHeightConfig& config) : config_(config) {}

void FootHeightCorrection::update(const ElevationMap& map, const Eigen::Isometry3d& T_WB,
                                  const std::array<float, 12>& feet_B, uint8_t contacts,
                                  double t_s) {
  const double dt = last_t_s_ < 0.0 ? 0.0 : std::clamp(t_s - last_t_s_, 0.0, 0.1);
  last_t_s_ = t_s;
  double sum = 0.0;
  int n = 0;
  for (int leg = 0; leg < 4; ++leg) {
    if (((contacts >> leg) & 1u) == 0)
      continue;
    const Eigen::Vector3d f_B(feet_B[static_cast<size_t>(3 * leg)],
                              feet_B[static_cast<size_t>(3 * leg + 1)],
                              feet_B[static_cast<size_t>(3 * leg + 2)]);
    const Eigen::Vector3d f_W = T_WB * f_B;
    int ci, cj;
    if (!f_W.allFinite() || !map.index_of(f_W.x(), f_W.y(), &ci, &cj))
      continue;
    // The foot's patch: its well-observed cells, level (a foot on an edge says nothing).
    double lo = INFINITY, hi = -INFINITY, h_sum = 0.0;
    int cells = 0;
    const int w = config_.window_cells;
    for (int di = -w; di <= w; ++di) {
      for (int dj = -w; dj <= w; ++dj) {
        const int i = ci + di, j = cj + dj;
        if (i < 0 || j < 0 || i >= map.cells() || j >= map.cells() ||
            map.state(i, j) != CellState::kObserved || map.variance(i, j) > config_.max_cell_var_m2)
          continue;
        const double h = static_cast<double>(map.cell(i, j).height_m);
        lo = std::min(lo, h);
        hi = std::max(hi, h);
        h_sum += h;
        ++cells;
      }
    }
    if (cells < config_.min_cells)
      continue;
    const double residual = (f_W.z() - config_.foot_radius_m) - h_sum / cells;
    if (hi - lo > config_.max_residual_m || std::abs(residual) > config_.max_residual_m) {
      ++stats_.feet_refused;
      continue;
    }
    sum += residual;
    ++n;
    ++stats_.feet_used;
  }
  if (n == 0)
    return;
  ++stats_.updates;
  // First order toward the mean residual: the pose was already corrected by offset_m_, so the
  // residual is what is left.
  offset_m_ += (dt / (config_.time_constant_s + dt)) * (sum / n);
}

}  // namespace bluefoot::upper
