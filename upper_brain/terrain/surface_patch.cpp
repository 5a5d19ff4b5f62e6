#include "terrain/surface_patch.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/gp3.h>
#include <pcl/surface/mls.h>

#include <algorithm>
#include <cmath>

namespace bluefoot::upper {

const char* to_string(SurfaceStatus s) {
  switch (s) {
    case SurfaceStatus::kOk:
      return "ok";
    case SurfaceStatus::kNotSeen:
      return "not seen";
    case SurfaceStatus::kTooFew:
      return "too few points";
    case SurfaceStatus::kOutside:
      return "outside the map";
    case SurfaceStatus::kFitFailed:
      return "fit failed";
  }
  return "?";
}

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using NormalCloud = pcl::PointCloud<pcl::PointNormal>;

// The window's observed cells as points (cell centres at their fused heights); `query` is the
// index of the one nearest the query, or -1.
Cloud::Ptr window_cloud(const ElevationMap& map, int ci, int cj, int h, double x, double y,
                        double max_gap, int* query) {
  Cloud::Ptr c(new Cloud);
  c->reserve(static_cast<size_t>((2 * h + 1) * (2 * h + 1)));
  const double res = map.resolution_m();
  double best = max_gap * max_gap;
  *query = -1;
  for (int i = std::max(0, ci - h); i <= std::min(map.cells() - 1, ci + h); ++i) {
    for (int j = std::max(0, cj - h); j <= std::min(map.cells() - 1, cj + h); ++j) {
      if (map.state(i, j) != CellState::kObserved) {
        continue;  // never seen or not trusted: no point, so no surface there
      }
      const double px = map.origin_x_m() + (i + 0.5) * res;
      const double py = map.origin_y_m() + (j + 0.5) * res;
      const double d2 = (px - x) * (px - x) + (py - y) * (py - y);
      if (d2 <= best) {
        best = d2;
        *query = static_cast<int>(c->size());
      }
      c->push_back(
          pcl::PointXYZ(static_cast<float>(px), static_cast<float>(py), map.cell(i, j).height_m));
    }
  }
  return c;
}

void triangulate(const NormalCloud::Ptr& smoothed, double radius, SurfacePatch* out) {
  if (smoothed->size() < 3) {
    return;
  }
  pcl::search::KdTree<pcl::PointNormal>::Ptr tree(new pcl::search::KdTree<pcl::PointNormal>);
  tree->setInputCloud(smoothed);
  pcl::GreedyProjectionTriangulation<pcl::PointNormal> gp3;
  // Edges no longer than the MLS radius: a gap wider than that (unseen cells) stays open.
  gp3.setSearchRadius(radius);
  gp3.setMu(2.5);
  gp3.setMaximumNearestNeighbors(24);
  gp3.setMaximumSurfaceAngle(M_PI / 3.0);
  gp3.setMinimumAngle(M_PI / 18.0);
  gp3.setMaximumAngle(2.0 * M_PI / 3.0);
  gp3.setNormalConsistency(false);
  gp3.setInputCloud(smoothed);
  gp3.setSearchMethod(tree);
  std::vector<pcl::Vertices> polygons;
  gp3.reconstruct(polygons);
  out->mesh.reserve(polygons.size());
  for (const pcl::Vertices& p : polygons) {
    if (p.vertices.size() != 3) {
      continue;
    }
    SurfaceTriangle t;
    for (int k = 0; k < 3; ++k) {
      t.v[k] = smoothed->points[p.vertices[static_cast<size_t>(k)]].getVector3fMap();
    }
    out->mesh.push_back(t);
  }
}

// What a fit says at a query point: the normal of the fit's (Gaussian-weighted) plane, not of the
// polynomial at the point (the foot rests on the neighbourhood, and the polynomial's slope
// follows the noise of a few cells), the query projected onto the polynomial, its curvatures.
void read_fit(const pcl::MLSResult& fit, const Eigen::Vector3d& query, int min_neighbours,
              SurfaceFit* out) {
  out->status = SurfaceStatus::kFitFailed;
  if (!fit.valid) {
    return;
  }
  const auto proj = fit.projectPoint(query, pcl::MLSResult::SIMPLE, min_neighbours);
  Eigen::Vector3d n = fit.plane_normal.normalized();
  if (!n.allFinite() || !proj.point.allFinite()) {
    return;
  }
  if (n.z() < 0.0) {
    n = -n;  // MLS normals have no side; terrain faces up
  }
  out->point_W_m = proj.point.cast<float>();
  out->normal_W = n.cast<float>();
  out->slope_rad = std::acos(std::clamp(n.z(), -1.0, 1.0));
  out->surface_variation = static_cast<double>(fit.curvature);
  out->curvature_1pm = 0.0;
  if (fit.order > 1) {
    const Eigen::Vector2f k = fit.calculatePrincipalCurvatures(proj.u, proj.v);
    out->curvature_1pm = static_cast<double>(k.cwiseAbs().maxCoeff());
  }
  out->status = SurfaceStatus::kOk;
}

// PCL's MLS set up the same way for one window and for a batch of cells: a polynomial of the
// configured order over the search radius, normals computed, the fits kept for their curvature.
void configure_mls(pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointNormal>& mls,
                   const Cloud::Ptr& cloud, const pcl::search::KdTree<pcl::PointXYZ>::Ptr& tree,
                   const SurfaceConfig& config) {
  mls.setInputCloud(cloud);
  mls.setSearchMethod(tree);
  mls.setPolynomialOrder(config.polynomial_order);
  mls.setSearchRadius(config.search_radius_m);
  mls.setComputeNormals(true);
  mls.setCacheMLSResults(true);
  mls.setProjectionMethod(pcl::MLSResult::SIMPLE);
}

}  // namespace

SurfacePatch reconstruct_surface(const ElevationMap& map, double x_m, double y_m,
                                 const SurfaceConfig& config) {
  SurfacePatch out;
  int ci, cj;
  if (!std::isfinite(x_m) || !std::isfinite(y_m) || !map.index_of(x_m, y_m, &ci, &cj)) {
    out.status = SurfaceStatus::kOutside;
    return out;
  }
  int q = -1;
  const Cloud::Ptr cloud =
      window_cloud(map, ci, cj, config.half_cells, x_m, y_m, config.max_query_gap_m, &q);
  out.points = cloud->size();
  if (q < 0) {
    out.status = SurfaceStatus::kNotSeen;
    return out;
  }
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(cloud);
  pcl::Indices nn;
  std::vector<float> d2;
  out.neighbours = static_cast<size_t>(
      tree->radiusSearch(cloud->points[static_cast<size_t>(q)], config.search_radius_m, nn, d2));
  if (out.neighbours < static_cast<size_t>(config.min_neighbours)) {
    out.status = SurfaceStatus::kTooFew;
    return out;
  }
  pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointNormal> mls;
  configure_mls(mls, cloud, tree, config);
  if (!config.whole_window && !config.mesh) {
    // One fit, at the query's cell (its neighbourhood is still the whole window).
    mls.setIndices(pcl::IndicesPtr(new pcl::Indices{static_cast<pcl::index_t>(q)}));
  }
  NormalCloud::Ptr smoothed(new NormalCloud);
  mls.process(*smoothed);
  // The fit at the query's cell, and the query itself projected onto it.
  SurfaceFit f;
  read_fit(mls.getMLSResults()[static_cast<size_t>(q)],
           Eigen::Vector3d(x_m, y_m, cloud->points[static_cast<size_t>(q)].z),
           config.min_neighbours, &f);
  if (!f.valid()) {
    out.status = f.status;
    return out;
  }
  out.point_W_m = f.point_W_m;
  out.normal_W = f.normal_W;
  out.slope_rad = f.slope_rad;
  out.surface_variation = f.surface_variation;
  out.curvature_1pm = f.curvature_1pm;
  out.smoothed_W_m.reserve(smoothed->size());
  for (const auto& p : smoothed->points) {
    out.smoothed_W_m.push_back(p.getVector3fMap());
  }
  if (config.mesh) {
    triangulate(smoothed, config.search_radius_m, &out);
  }
  out.status = SurfaceStatus::kOk;
  return out;
}

void fit_surfaces(const ElevationMap& map, int ci, int cj, int half_cells, const CellIndex* queries,
                  size_t count, const SurfaceConfig& config, SurfaceFit* out) {
  const double res = map.resolution_m();
  const int h = half_cells + static_cast<int>(std::ceil(config.search_radius_m / res));
  // The cloud of the observed cells, and which point each cell of the window is (-1: none).
  const int n = 2 * h + 1;
  std::vector<int> point_of(static_cast<size_t>(n * n), -1);
  Cloud::Ptr cloud(new Cloud);
  cloud->reserve(point_of.size());
  for (int i = std::max(0, ci - h); i <= std::min(map.cells() - 1, ci + h); ++i) {
    for (int j = std::max(0, cj - h); j <= std::min(map.cells() - 1, cj + h); ++j) {
      if (map.state(i, j) != CellState::kObserved) {
        continue;
      }
      point_of[static_cast<size_t>((i - ci + h) * n + (j - cj + h))] =
          static_cast<int>(cloud->size());
      cloud->push_back(pcl::PointXYZ(static_cast<float>(map.origin_x_m() + (i + 0.5) * res),
                                     static_cast<float>(map.origin_y_m() + (j + 0.5) * res),
                                     map.cell(i, j).height_m));
    }
  }
  const auto point_at = [&](const CellIndex& c) {
    const int a = c.i - ci + h, b = c.j - cj + h;
    return a < 0 || b < 0 || a >= n || b >= n ? -1 : point_of[static_cast<size_t>(a * n + b)];
  };
  pcl::IndicesPtr fitted(new pcl::Indices);
  for (size_t k = 0; k < count; ++k) {
    out[k] = SurfaceFit{};
    const int q = point_at(queries[k]);
    if (q >= 0) {
      fitted->push_back(q);
    }
  }
  if (fitted->empty()) {
    return;
  }
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(cloud);
  pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointNormal> mls;
  configure_mls(mls, cloud, tree, config);
  mls.setIndices(fitted);
  NormalCloud smoothed;
  mls.process(smoothed);
  const std::vector<pcl::MLSResult>& fits = mls.getMLSResults();
  for (size_t k = 0; k < count; ++k) {
    const int q = point_at(queries[k]);
    if (q < 0) {
      continue;  // kNotSeen
    }
    const pcl::PointXYZ& p = cloud->points[static_cast<size_t>(q)];
    if (fits[static_cast<size_t>(q)].num_neighbors < config.min_neighbours) {
      out[k].status = SurfaceStatus::kTooFew;
      continue;
    }
    read_fit(fits[static_cast<size_t>(q)], p.getVector3fMap().cast<double>(), config.min_neighbours,
             &out[k]);
  }
}

}  // namespace bluefoot::upper
