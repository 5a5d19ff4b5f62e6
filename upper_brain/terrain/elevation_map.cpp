#include "terrain/elevation_map.h"

#include <algorithm>
#include <cmath>

namespace bluefoot::upper {

ElevationMap::ElevationMap(const ElevationMapConfig& config)
    : config_(config),
      cells_(static_cast<size_t>(config.cells) * static_cast<size_t>(config.cells)) {}

size_t ElevationMap::slot(long gx, long gy) const {
  const long n = config_.cells;
  const long sx = ((gx % n) + n) % n;
  const long sy = ((gy % n) + n) % n;
  return static_cast<size_t>(sx * n + sy);
}

void ElevationMap::clear_column(long gx) {
  for (long gy = oy_; gy < oy_ + config_.cells; ++gy) {
    cells_[slot(gx, gy)] = Cell{};
  }
  cleared_ += static_cast<uint64_t>(config_.cells);
}

void ElevationMap::clear_row(long gy) {
  for (long gx = ox_; gx < ox_ + config_.cells; ++gx) {
    cells_[slot(gx, gy)] = Cell{};
  }
  cleared_ += static_cast<uint64_t>(config_.cells);
}

void ElevationMap::recentre(double x_m, double y_m, double travel_m) {
  travel_m_ = travel_m;
  if (!std::isfinite(x_m) || !std::isfinite(y_m)) {
    return;
  }
  const long n = config_.cells;
  const long nx = static_cast<long>(std::floor(x_m / config_.resolution_m)) - n / 2;
  const long ny = static_cast<long>(std::floor(y_m / config_.resolution_m)) - n / 2;
  if (!placed_ || std::labs(nx - ox_) >= n || std::labs(ny - oy_) >= n) {
    std::fill(cells_.begin(), cells_.end(), Cell{});
    cleared_ += cells_.size();
    ox_ = nx;
    oy_ = ny;
    placed_ = true;
    return;
  }
  // Columns: the global columns entering the window reuse the slots of those leaving it.
  while (ox_ < nx) {
    ++ox_;
    clear_column(ox_ + n - 1);
  }
  while (ox_ > nx) {
    --ox_;
    clear_column(ox_);
  }
  while (oy_ < ny) {
    ++oy_;
    clear_row(oy_ + n - 1);
  }
  while (oy_ > ny) {
    --oy_;
    clear_row(oy_);
  }
}

bool ElevationMap::index_of(double x_m, double y_m, int* i, int* j) const {
  if (!std::isfinite(x_m) || !std::isfinite(y_m)) {
    return false;
  }
  const double fx = std::floor(x_m / config_.resolution_m) - static_cast<double>(ox_);
  const double fy = std::floor(y_m / config_.resolution_m) - static_cast<double>(oy_);
  if (fx < 0.0 || fy < 0.0 || fx >= config_.cells || fy >= config_.cells) {
    return false;
  }
  *i = static_cast<int>(fx);
  *j = static_cast<int>(fy);
  return true;
}

const Cell& ElevationMap::cell(int i, int j) const {
  return cells_[slot(ox_ + i, oy_ + j)];
}

double ElevationMap::variance(int i, int j) const {
  const Cell& c = cell(i, j);
  const double aged = travel_m_ - static_cast<double>(c.travel_at_update_m);
  return static_cast<double>(c.var_m2) + config_.drift_var_per_m * std::max(0.0, aged);
}

CellState ElevationMap::state(int i, int j) const {
  const Cell& c = cell(i, j);
  if (c.updates == 0) {
    return CellState::kNeverSeen;
  }
  if (variance(i, j) > config_.max_var_m2 || c.rejects > 0) {
    return CellState::kUnknown;
  }
  return CellState::kObserved;
}

FusionStats ElevationMap::fuse(const std::vector<TerrainPoint>& points) {
  FusionStats st;
  for (const TerrainPoint& p : points) {
    const double z = p.p_W_m.z();
    const double r = static_cast<double>(p.var_z_m2);
    if (!std::isfinite(z) || !(r > 0.0) || !std::isfinite(r)) {
      ++st.non_finite;
      continue;
    }
    int i, j;
    if (!index_of(p.p_W_m.x(), p.p_W_m.y(), &i, &j)) {
      ++st.outside;
      continue;
    }
    Cell& c = cells_[slot(ox_ + i, oy_ + j)];
    const float travel = static_cast<float>(travel_m_);
    if (c.updates == 0) {
      c.height_m = static_cast<float>(z);
      c.var_m2 = static_cast<float>(std::max(r, config_.min_var_m2));
      c.travel_at_update_m = travel;
      c.updates = 1;
      ++st.fused;
      continue;
    }
    const double v = variance(i, j);
    const double d = z - static_cast<double>(c.height_m);
    if (d * d > config_.outlier_sigmas * config_.outlier_sigmas * (v + r)) {
      ++st.rejected;
      if (++c.rejects >= config_.reset_after_rejects) {
        // Persistently different: the terrain (or our pose) changed here; trust the new data.
        c.height_m = static_cast<float>(z);
        c.var_m2 = static_cast<float>(std::max(r, config_.min_var_m2));
        c.travel_at_update_m = travel;
        c.updates = 1;
        c.rejects = 0;
        c.contradictions = static_cast<uint8_t>(std::min(255, c.contradictions + 1));
        ++st.resets;
      }
      continue;
    }
    // 1D Kalman update of the cell height.
    const double k = v / (v + r);
    c.height_m = static_cast<float>(static_cast<double>(c.height_m) + k * d);
    c.var_m2 = static_cast<float>(std::max((1.0 - k) * v, config_.min_var_m2));
    c.travel_at_update_m = travel;
    c.updates = static_cast<uint16_t>(std::min(65535, c.updates + 1));
    c.rejects = 0;
    ++st.fused;
  }
  return st;
}

}  // namespace bluefoot::upper
