// The trunk height held to the map through the feet. The RM48's leg odometry (Table 7) drifts
// in z while trotting (about 2.5 mm per second in SIL: the feet roll and give a little in every
// stance); a map built from it piles the newest scans a little higher than the older ones. A foot
// in stance stands on cells the URG measured before, when they were still ahead of the robot: the
// difference between the foot's contact point (Table 7's foot centre, less the foot sphere's
// radius, through the trunk pose) and those cells' fused height is the drift since then. It is
// fed back into the trunk height with a first-order gain, so that the map's newer rows agree with
// its older ones. Cells that are not well observed, and residuals too large to be drift (a foot on
// an edge, a riser), are left out. Plain data in, no I/O.
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Geometry>

#include "terrain/elevation_map.h"

namespace bluefoot::upper {

struct FootHeightConfig {
  /// The foot sphere's radius: firmware/lib/robot_model's kFootRadius_m (not linked here: the
  /// firmware libraries carry EIGEN_NO_MALLOC, kept away from the PCL code).
  double foot_radius_m = 0.015;
  double time_constant_s = 1.0;   ///< of the correction: several strides, so one step is noise
  double max_residual_m = 0.012;  ///< larger: not drift (an edge, a riser under the foot)
  double max_cell_var_m2 = 1e-4;  ///< cells known better than 1 cm only
  int window_cells = 1;  ///< the cells within this many of the foot's (3 x 3: the foot's patch)
  int min_cells = 4;     ///< of the patch's, observed (the scan pattern leaves gaps)
};

struct FootHeightStats {
  uint64_t updates = 0;       ///< states with at least one foot on a usable cell
  uint64_t feet_used = 0;     ///< foot residuals taken
  uint64_t feet_refused = 0;  ///< residual above max_residual_m, or the patch not level
};

class FootHeightCorrection {
 public:
  explicit FootHeightCorrection(const FootHeightConfig& config = FootHeightConfig{});
  /// The correction to subtract from the odometry's trunk z [m].
  double offset_m() const { return offset_m_; }
  /// One state: `T_WB` the trunk pose with the current offset already applied, `feet_B` the
  /// four foot centres in the trunk frame, `contacts` bit leg, `t_s` its time.
  void update(const ElevationMap& map, const Eigen::Isometry3d& T_WB,
              const std::array<float, 12>& feet_B, uint8_t contacts, double t_s);
  const FootHeightStats& stats() const { return stats_; }

 private:
  FootHeightConfig config_;
  double offset_m_ = 0.0;
  double last_t_s_ = -1.0;
  FootHeightStats stats_;
};

}  // namespace bluefoot::upper
