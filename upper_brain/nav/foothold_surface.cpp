#include "nav/foothold_surface.h"

#include <array>
#include <cmath>

namespace bluefoot::upper {

namespace {
constexpr int kMaxReach = 8;  // search radius in cells (4 cm at 1 cm; larger radii are clipped)
constexpr int kSide = 2 * kMaxReach + 1;
}  // namespace

FootPlane foot_plane(const SurfaceFit& fit, double cx, double cy) {
  FootPlane p;
  const Eigen::Vector3d n = fit.normal_W.cast<double>();
  const Eigen::Vector3d q = fit.point_W_m.cast<double>();
  if (!fit.valid() || !(n.z() > 0.1) || !n.allFinite() || !q.allFinite()) {
    return p;  // no fit, or a "ground" steeper than 84 deg: not a plane to stand on
  }
  // The plane through the projected point with the fit's normal, written about the cell centre.
  p.a = -n.x() / n.z();
  p.b = -n.y() / n.z();
  p.h_m = q.z() + p.a * (cx - q.x()) + p.b * (cy - q.y());
  p.valid = true;
  return p;
}

Foothold best_foothold_on_surface(const ElevationMap& map, const FootholdModel& m,
                                  const SurfaceConfig& surface, double x, double y, double ref) {
  int ci, cj;
  if (!std::isfinite(x) || !std::isfinite(y) || !map.index_of(x, y, &ci, &cj)) {
    return Foothold{};
  }
  const double res = map.resolution_m();
  const int r = std::min(kMaxReach, static_cast<int>(std::floor(m.search_radius_m / res)));
  const double x0 = map.origin_x_m() + (ci + 0.5) * res;
  const double y0 = map.origin_y_m() + (cj + 0.5) * res;
  // The candidates best_foothold will look at (cell centres within the search radius).
  std::array<CellIndex, kSide * kSide> cells{};
  std::array<int, kSide * kSide> slot{};
  size_t count = 0;
  for (int di = -r; di <= r; ++di) {
    for (int dj = -r; dj <= r; ++dj) {
      const size_t k = static_cast<size_t>((di + r) * kSide + dj + r);
      slot[k] = -1;
      if (std::hypot(x0 + di * res - x, y0 + dj * res - y) > m.search_radius_m) {
        continue;
      }
      slot[k] = static_cast<int>(count);
      cells[count++] = CellIndex{ci + di, cj + dj};
    }
  }
  std::array<SurfaceFit, kSide * kSide> fits;
  fit_surfaces(map, ci, cj, r, cells.data(), count, surface, fits.data());
  const FootPlaneSource planes = [&](int i, int j) {
    const int di = i - ci, dj = j - cj;
    if (di < -r || dj < -r || di > r || dj > r) {
      return FootPlane{};
    }
    const int s = slot[static_cast<size_t>((di + r) * kSide + dj + r)];
    return s < 0 ? FootPlane{}
                 : foot_plane(fits[static_cast<size_t>(s)], x0 + di * res, y0 + dj * res);
  };
  return best_foothold(map, m, x, y, ref, &planes);
}

}  // namespace bluefoot::upper
