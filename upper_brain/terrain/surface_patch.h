// Surface reconstruction on small windows (thesis 6.2, "3D surface reconstruction"): the fused
// point cloud around a candidate foothold (the observed cells of the elevation map, one point per
// cell) is smoothed by moving least squares (pcl::MovingLeastSquares, a local plane plus a
// second-order polynomial per point, after M. Alexa et al., "Computing and rendering point set
// surfaces", IEEE TVCG 2003), which gives each point a normal and a curvature; optionally the
// smoothed points are meshed by greedy projection triangulation
// (pcl::GreedyProjectionTriangulation, Z. C. Marton et al., ICRA 2009). Only observed cells enter:
// where nothing was seen there is no point, no fit and no triangle, and a query with no observed
// cell next to it has no surface. The cost is bounded by the window: at most (2 half_cells + 1)^2
// points.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "terrain/elevation_map.h"

namespace bluefoot::upper {

struct SurfaceConfig {
  int half_cells = 4;             ///< window of (2 h + 1)^2 cells: 9 x 9 cm at 1 cm
  double search_radius_m = 0.03;  ///< MLS neighbourhood: 29 cells, 2.5 foot radii
  int polynomial_order = 2;
  double max_query_gap_m = 0.011;  ///< nearest observed cell centre to the query (one cell)
  int min_neighbours = 10;         ///< observed cells within the radius for a fit at the query
  bool whole_window = false;       ///< fit every window point, not only the query's (smoothed_W_m)
  bool mesh = false;  ///< also triangulate the window (GreedyProjectionTriangulation; implies
                      ///< whole_window)
};

enum class SurfaceStatus : uint8_t {
  kOk = 0,
  kNotSeen,    ///< no observed cell within max_query_gap_m of the query
  kTooFew,     ///< fewer than min_neighbours observed cells around it
  kOutside,    ///< the query is outside the map
  kFitFailed,  ///< MLS gave no valid surface there
};

struct SurfaceTriangle {
  Eigen::Vector3f v[3];
};

struct SurfacePatch {
  SurfaceStatus status = SurfaceStatus::kNotSeen;
  bool valid() const { return status == SurfaceStatus::kOk; }
  Eigen::Vector3f point_W_m = Eigen::Vector3f::Zero();  ///< the smoothed surface at the query
  Eigen::Vector3f normal_W = Eigen::Vector3f::UnitZ();  ///< of the MLS plane; unit, up
  double slope_rad = 0.0;                               ///< angle of the normal from vertical
  double surface_variation = 0.0;  ///< lambda0 / (lambda0 + lambda1 + lambda2): 0 on a plane
  double curvature_1pm = 0.0;      ///< largest principal curvature of the fitted polynomial
  size_t points = 0;               ///< observed cells in the window
  size_t neighbours = 0;           ///< of the query's cell within the radius
  std::vector<Eigen::Vector3f> smoothed_W_m;  ///< the fitted points after MLS (all with
                                              ///< whole_window, else the query's cell)
  std::vector<SurfaceTriangle> mesh;          ///< when SurfaceConfig::mesh
};

/// The surface of `map` around world (x_m, y_m).
SurfacePatch reconstruct_surface(const ElevationMap& map, double x_m, double y_m,
                                 const SurfaceConfig& config = SurfaceConfig{});

/// The MLS fit at one map cell: its plane and the cell centre projected onto the polynomial.
struct SurfaceFit {
  SurfaceStatus status = SurfaceStatus::kNotSeen;
  bool valid() const { return status == SurfaceStatus::kOk; }
  Eigen::Vector3f point_W_m = Eigen::Vector3f::Zero();
  Eigen::Vector3f normal_W = Eigen::Vector3f::UnitZ();  ///< unit, up
  double slope_rad = 0.0;
  double surface_variation = 0.0;
  double curvature_1pm = 0.0;
};

struct CellIndex {
  int i = 0, j = 0;
};

/// The MLS fits at `count` observed cells from one cloud of the observed cells within
/// `half_cells` + the MLS radius of (ci, cj): one k-d tree and one MLS pass for all of them (what a
/// foothold search over a few dozen candidates needs; nav/foothold_surface.h). A query cell that
/// is not observed, or has fewer than min_neighbours observed cells within the radius, gets no
/// fit. At most (2 (half_cells + radius cells) + 1)^2 points.
void fit_surfaces(const ElevationMap& map, int ci, int cj, int half_cells, const CellIndex* queries,
                  size_t count, const SurfaceConfig& config, SurfaceFit* out);

const char* to_string(SurfaceStatus s);

}  // namespace bluefoot::upper
