#include "terrain/pcl_terrain.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace bluefoot::upper {

namespace {

// Voxel indices pcl::VoxelGrid (1.13, filters/impl/voxel_grid.hpp) would use on one axis:
// floor(p / leaf), held in an int (min_b_, max_b_) and computed in float.
struct AxisVoxels {
  double lo, hi;  ///< floor(min / leaf), floor(max / leaf)
};

AxisVoxels axis_voxels(float min, float max, float leaf) {
  return {std::floor(static_cast<double>(min) / static_cast<double>(leaf)),
          std::floor(static_cast<double>(max) / static_cast<double>(leaf))};
}

// Voxels PCL lays out for this extent: per axis floor(max/leaf) - floor(min/leaf) + 1, plus one
// for float rounding at the edges. PCL's own check, trunc((max - min) / leaf) + 1, is up to one
// smaller per axis, so it can pass while the index it then computes in int overflows.
double voxel_count(const Eigen::Vector3f& min, const Eigen::Vector3f& max, float leaf) {
  double n = 1.0;
  for (int k = 0; k < 3; ++k) {
    const AxisVoxels a = axis_voxels(min[k], max[k], leaf);
    n *= a.hi - a.lo + 2.0;
  }
  return n;
}

// Beyond 2^24 a float no longer holds every integer: PCL's floor(p * (1 / leaf)) in float puts
// points into wrong voxels before its int overflows at 2^31.
constexpr double kExactFloatIndex = 16777216.0;

bool far_from_origin(const Eigen::Vector3f& min, const Eigen::Vector3f& max, float leaf) {
  for (int k = 0; k < 3; ++k) {
    const AxisVoxels a = axis_voxels(min[k], max[k], leaf);
    if (std::abs(a.lo) >= kExactFloatIndex || std::abs(a.hi) >= kExactFloatIndex) {
      return true;
    }
  }
  return false;
}

}  // namespace

bool voxel_index_overflows(const Eigen::Vector3f& min, const Eigen::Vector3f& max, float leaf_m) {
  return voxel_count(min, max, leaf_m) > static_cast<double>(std::numeric_limits<int32_t>::max()) ||
         far_from_origin(min, max, leaf_m);
}

namespace {

// One part that fits: filtered by PCL, moved to the origin first (by a whole number of voxels,
// so no point changes voxel) when its coordinates are too large for PCL's float/int indices.
void voxel_fitting_part(const Cloud& in, float leaf, const Eigen::Vector3f& lo,
                        const Eigen::Vector3f& hi, Cloud* out) {
  Eigen::Vector3f shift = Eigen::Vector3f::Zero();
  Cloud::Ptr cloud(new Cloud(in));
  if (far_from_origin(lo, hi, leaf)) {
    for (int k = 0; k < 3; ++k) {
      shift[k] = static_cast<float>(axis_voxels(lo[k], lo[k], leaf).lo * static_cast<double>(leaf));
    }
    for (auto& p : cloud->points) {
      p.getVector3fMap() -= shift;
    }
  }
  pcl::VoxelGrid<pcl::PointXYZ> vg;
  vg.setInputCloud(cloud);
  vg.setLeafSize(leaf, leaf, leaf);
  Cloud part;
  vg.filter(part);
  for (auto& p : part.points) {
    p.getVector3fMap() += shift;
  }
  *out += part;
}

void voxel_part(const Cloud& in, float leaf, Cloud* out, size_t* parts, int depth) {
  if (in.empty()) {
    return;
  }
  Eigen::Vector3f lo = in.points[0].getVector3fMap(), hi = lo;
  for (const auto& p : in.points) {
    lo = lo.cwiseMin(p.getVector3fMap());
    hi = hi.cwiseMax(p.getVector3fMap());
  }
  // The extent, not the position, decides the split (a far part is shifted instead): all its
  // voxels in PCL's int index, and each axis's within float's exact integers once shifted.
  bool fits = voxel_count(lo, hi, leaf) <= static_cast<double>(std::numeric_limits<int32_t>::max());
  for (int k = 0; k < 3; ++k) {
    const AxisVoxels a = axis_voxels(lo[k], hi[k], leaf);
    fits = fits && a.hi - a.lo + 2.0 < kExactFloatIndex;
  }
  if (fits || depth > 60) {
    voxel_fitting_part(in, leaf, lo, hi, out);
    ++*parts;
    return;
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  // Cut on a voxel boundary of PCL's grid (multiples of the leaf from the world origin), so no
  // voxel is split between the halves.
  const double mid_voxel =
      std::floor(0.5 * (static_cast<double>(lo[axis]) + static_cast<double>(hi[axis])) /
                 static_cast<double>(leaf));
  const auto mid = static_cast<float>(mid_voxel * static_cast<double>(leaf));
  Cloud a, b;
  for (const auto& p : in.points) {
    (p.getVector3fMap()[axis] < mid ? a : b).push_back(p);
  }
  if (a.empty() || b.empty()) {
    // Float cannot cut between them (a far cloud of tiny leaves): halves by count instead.
    a.clear();
    b.clear();
    const size_t half = in.size() / 2;
    for (size_t i = 0; i < in.size(); ++i)
      (i < half ? a : b).push_back(in.points[i]);
  }
  voxel_part(a, leaf, out, parts, depth + 1);
  voxel_part(b, leaf, out, parts, depth + 1);
}

}  // namespace

size_t safe_voxel_filter(const Cloud& in, float leaf_m, Cloud* out) {
  out->clear();
  if (!(leaf_m > 0.0f) || !std::isfinite(leaf_m)) {
    return 0;
  }
  Cloud finite;
  finite.reserve(in.size());
  for (const auto& p : in.points) {
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
      finite.push_back(p);
    }
  }
  size_t parts = 0;
  voxel_part(finite, leaf_m, out, &parts, 0);
  return parts;
}

void remove_scan_outliers(const std::vector<TerrainPoint>& points, std::vector<TerrainPoint>* kept,
                          Cloud* scratch) {
  kept->clear();
  if (points.size() < 16) {
    *kept = points;
    return;
  }
  scratch->resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    scratch->points[i].getVector3fMap() = points[i].p_W_m;
  }
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
  Cloud::Ptr cloud(scratch, [](Cloud*) {});  // not owned
  sor.setInputCloud(cloud);
  sor.setMeanK(8);
  sor.setStddevMulThresh(2.5);
  pcl::Indices idx;
  sor.filter(idx);
  kept->reserve(idx.size());
  for (const auto i : idx) {
    kept->push_back(points[static_cast<size_t>(i)]);
  }
}

std::vector<StepPlane> segment_planes(const ElevationMap& map, size_t max_planes,
                                      size_t min_inliers) {
  Cloud::Ptr cloud(new Cloud);
  const double res = map.resolution_m();
  for (int i = 0; i < map.cells(); ++i) {
    for (int j = 0; j < map.cells(); ++j) {
      if (map.state(i, j) == CellState::kObserved) {
        cloud->push_back(pcl::PointXYZ(static_cast<float>(map.origin_x_m() + (i + 0.5) * res),
                                       static_cast<float>(map.origin_y_m() + (j + 0.5) * res),
                                       map.cell(i, j).height_m));
      }
    }
  }
  std::vector<StepPlane> planes;
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  seg.setAxis(Eigen::Vector3f::UnitZ());
  // 1 deg: a plane tilted by more would run across several treads (tan 1 deg x 15 cm = 2.6 mm).
  seg.setEpsAngle(1.0 * M_PI / 180.0);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(0.004);
  seg.setMaxIterations(200);
  while (planes.size() < max_planes && cloud->size() >= min_inliers) {
    pcl::PointIndices::Ptr inl(new pcl::PointIndices);
    pcl::ModelCoefficients coef;
    seg.setInputCloud(cloud);
    seg.segment(*inl, coef);
    if (inl->indices.size() < min_inliers) {
      break;
    }
    StepPlane p;
    p.inliers = inl->indices.size();
    double sum = 0.0;
    p.x_min_m = std::numeric_limits<double>::infinity();
    p.x_max_m = -p.x_min_m;
    for (const auto k : inl->indices) {
      const auto& q = cloud->points[static_cast<size_t>(k)];
      sum += static_cast<double>(q.z);
      p.x_min_m = std::min(p.x_min_m, static_cast<double>(q.x));
      p.x_max_m = std::max(p.x_max_m, static_cast<double>(q.x));
    }
    p.height_m = sum / static_cast<double>(p.inliers);
    planes.push_back(p);
    pcl::ExtractIndices<pcl::PointXYZ> ex;
    ex.setInputCloud(cloud);
    ex.setIndices(inl);
    ex.setNegative(true);
    Cloud::Ptr rest(new Cloud);
    ex.filter(*rest);
    cloud = rest;
  }
  std::sort(planes.begin(), planes.end(),
            [](const StepPlane& a, const StepPlane& b) { return a.height_m < b.height_m; });
  return planes;
}

}  // namespace bluefoot::upper
