// The robot-centred elevation map: 1.5 m x 1.5 m at 1 cm (150 x 150 cells) that moves with the
// robot. Cells live in a ring buffer indexed by their global grid index modulo the size, so moving
// the map clears only the rows and columns that scroll in (no copy of the grid). Each cell fuses
// heights with a 1D Kalman update (variance from scan_projection), rejects outliers by their
// Mahalanobis distance, and ages: its variance grows with the distance the robot walked since the
// cell was last measured (odometry drift), after P. Fankhauser et al., "Robot-centric elevation
// mapping with uncertainty estimates", CLAWAR 2014. Three states, never filled in:
// never seen (no measurement since it entered the map), observed, unknown (measured, but too old
// or too contradictory to trust).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "terrain/scan_projection.h"

namespace bluefoot::upper {

struct ElevationMapConfig {
  int cells = 150;  ///< per side
  double resolution_m = 0.01;
  double outlier_sigmas = 3.0;    ///< Mahalanobis gate
  int reset_after_rejects = 4;    ///< consecutive rejections: the ground changed, start anew
  double drift_var_per_m = 1e-5;  ///< m^2 of height variance per m walked (3 mm per metre)
  double max_var_m2 = 2.5e-4;     ///< above (1.6 cm sigma) a cell is "unknown"
  double min_var_m2 = 1e-6;       ///< floor, so a cell can always learn (1 mm)
};

enum class CellState : uint8_t { kNeverSeen = 0, kObserved = 1, kUnknown = 2 };

struct Cell {
  float height_m = 0.0f;
  float var_m2 = 0.0f;
  float travel_at_update_m = 0.0f;  ///< robot travel when last fused (lazy ageing)
  uint16_t updates = 0;             ///< 0 = never seen
  uint8_t rejects = 0;              ///< consecutive outliers
  uint8_t contradictions = 0;       ///< resets so far (saturating)
};

struct FusionStats {
  size_t fused = 0;
  size_t outside = 0;
  size_t rejected = 0;
  size_t resets = 0;
  size_t non_finite = 0;
};

class ElevationMap {
 public:
  explicit ElevationMap(const ElevationMapConfig& config = ElevationMapConfig{});

  /// Centres the map on (x, y) (world, m); clears the cells that scroll in. `travel_m` is the
  /// robot's walked distance (PoseHistory::travel_m), which ages the cells.
  void recentre(double x_m, double y_m, double travel_m);
  FusionStats fuse(const std::vector<TerrainPoint>& points);

  int cells() const { return config_.cells; }
  double resolution_m() const { return config_.resolution_m; }
  /// World position of the lower-left corner of map cell (0, 0).
  double origin_x_m() const { return static_cast<double>(ox_) * config_.resolution_m; }
  double origin_y_m() const { return static_cast<double>(oy_) * config_.resolution_m; }
  /// Cell (i, j) of the current window, i along x, j along y, 0 <= i, j < cells().
  const Cell& cell(int i, int j) const;
  CellState state(int i, int j) const;
  /// Variance including ageing.
  double variance(int i, int j) const;
  /// Map indices of a world point; false outside the window.
  bool index_of(double x_m, double y_m, int* i, int* j) const;
  /// Cells cleared by recentre() so far (the cost of moving).
  uint64_t cleared_cells() const { return cleared_; }
  const ElevationMapConfig& config() const { return config_; }

 private:
  size_t slot(long gx, long gy) const;
  void clear_column(long gx);
  void clear_row(long gy);

  ElevationMapConfig config_;
  std::vector<Cell> cells_;
  long ox_ = 0, oy_ = 0;  ///< global index of the window's lower-left cell
  bool placed_ = false;
  double travel_m_ = 0.0;
  uint64_t cleared_ = 0;
};

}  // namespace bluefoot::upper
