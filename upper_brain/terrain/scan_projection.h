// A 2D LIDAR scan to 3D points in the world frame, each beam with the trunk pose interpolated at
// the instant it was measured (thesis 3.1.3 and 6.2.1: "2D-LIDAR scans and trunk-pose estimates
// form 3D point clouds"), and with the variance of its height from the range noise and the pose
// uncertainty (first-order propagation).
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

#include "terrain/pose_history.h"

namespace bluefoot::upper {

/// Where the LIDAR sits and how good the measurements are (values and sources:
/// docs/upper_brain.md).
struct ProjectionModel {
  Eigen::Vector3d p_BS_m{0.06, 0.0, 0.14};  ///< sensor origin in the trunk frame
  double mount_pitch_rad = 0.6;             ///< tilted down (positive = nose down)
  double mount_yaw_rad = 0.0;
  double range_sigma_floor_m = 0.01;   ///< URG-04LX: +-10 mm up to 1 m,
  double range_sigma_fraction = 0.01;  ///< then 1 % of the range
  double attitude_sigma_rad = 0.0175;  ///< EKF roll/pitch, 1 deg
  double height_sigma_m = 0.003;       ///< trunk height between consecutive scans
  double min_range_m = 0.02;
  double max_range_m = 4.0;
  /// Points inside this box around the trunk (trunk frame, half sizes) are the robot itself.
  Eigen::Vector3d self_half_extent_m{0.20, 0.16, 0.25};
  /// The sensor frame in the trunk frame.
  Eigen::Isometry3d T_BS() const;
};

struct TerrainPoint {
  Eigen::Vector3f p_W_m;  ///< world frame
  float var_z_m2;         ///< variance of the height
};

/// One scan as the drivers give it (URG or XV-11): beam i at angle_min + i * increment, measured
/// at t_first + i * time_increment; range 0 = no return.
struct ScanView {
  const float* ranges_m = nullptr;
  size_t count = 0;
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
  double t_first_beam_s = 0.0;
  double time_increment_s = 0.0;
};

struct ProjectionStats {
  size_t projected = 0;
  size_t no_return = 0;
  size_t no_pose = 0;  ///< beam time outside the pose history
  size_t self_hits = 0;
};

/// Appends the scan's points to `out` (cleared first). Allocates nothing once `out` has capacity.
ProjectionStats project_scan(const ProjectionModel& model, const PoseHistory& poses,
                             const ScanView& scan, std::vector<TerrainPoint>* out);

}  // namespace bluefoot::upper
