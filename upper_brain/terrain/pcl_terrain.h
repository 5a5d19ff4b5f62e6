// The PCL parts of the terrain pipeline: a voxel filter guarded against PCL's index overflow,
// statistical outlier removal of a scan's points, and plane (step) segmentation of a map window.
#pragma once

#include <cstddef>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "terrain/elevation_map.h"

namespace bluefoot::upper {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

/// pcl::VoxelGrid, but never with more voxels than a 32-bit index holds: PCL then warns and
/// returns the input unfiltered ("Leaf size is too small"). A cloud whose extent / leaf would
/// overflow is cut in halves along its longest axis until each part fits. Non-finite points are
/// dropped. Returns the number of parts filtered.
size_t safe_voxel_filter(const Cloud& in, float leaf_m, Cloud* out);
/// True when pcl::VoxelGrid would overflow its index for this extent and leaf.
bool voxel_index_overflows(const Eigen::Vector3f& min, const Eigen::Vector3f& max, float leaf_m);

/// Statistical outlier removal (pcl::StatisticalOutlierRemoval, k = 8, 2.5 sigma): keeps the
/// indices of `points` (p_W_m) that pass. Scans with fewer than 16 points are kept whole.
void remove_scan_outliers(const std::vector<TerrainPoint>& points, std::vector<TerrainPoint>* kept,
                          Cloud* scratch);

/// A horizontal plane found in the map (a floor or a tread).
struct StepPlane {
  double height_m = 0.0;
  size_t inliers = 0;
  double x_min_m = 0.0, x_max_m = 0.0;  ///< extent of its inliers along world x
};

/// RANSAC (pcl::SACSegmentation, plane perpendicular to z within 1 deg, 4 mm threshold) on the
/// observed cells, plane after plane, up to `max_planes` with at least `min_inliers` cells each;
/// sorted by height.
std::vector<StepPlane> segment_planes(const ElevationMap& map, size_t max_planes = 6,
                                      size_t min_inliers = 150);

}  // namespace bluefoot::upper
