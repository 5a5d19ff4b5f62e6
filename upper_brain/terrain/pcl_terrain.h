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

/// pcl::VoxelGrid, guarded against its index overflow. PCL refuses (warns, returns the input
/// unfiltered: "Leaf size is too small") when trunc(extent / leaf) + 1 per axis multiplies past
/// INT32_MAX, but its index is floor(p / leaf) - floor(min / leaf) in int, up to one more per
/// axis than it checked (an int overflow it does not catch), and floor(p / leaf) itself is an int
/// computed in float (wrong voxels beyond 2^24, overflow beyond 2^31, for clouds far from the
/// origin or tiny leaves). Here a cloud whose voxel count would not fit is cut in halves along its
/// longest axis on a voxel boundary until each part fits, and a part far from the origin is moved
/// to it by a whole number of voxels before PCL sees it. Non-finite points are dropped. Returns
/// the number of parts filtered.
size_t safe_voxel_filter(const Cloud& in, float leaf_m, Cloud* out);
/// True when plain pcl::VoxelGrid would overflow or lose its index for this box and leaf.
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
