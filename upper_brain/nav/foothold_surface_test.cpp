// Footholds on the MLS surface against the foot window's own least-squares plane, on the two
// fixtures the choice was made on (docs/upper_brain.md, "Footholds"): noisy tilted planes (slope
// error of the chosen foothold) and noisy stairs (how often the chosen foothold is near an edge).
// Both are measured and printed; the asserts hold the reasons for the choice.
#include "nav/foothold_surface.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <vector>

namespace bluefoot::upper {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A 1.5 m map centred on (cx, 0) whose every cell saw `height` plus Gaussian noise of sigma_m.
ElevationMap noisy_map(double cx, const std::function<double(double, double)>& height,
                       double sigma_m, uint32_t seed, double dropout = 0.0) {
  ElevationMap map;
  map.recentre(cx, 0.0, 0.0);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_m);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<TerrainPoint> pts;
  const double res = map.resolution_m();
  for (int i = 0; i < map.cells(); ++i) {
    for (int j = 0; j < map.cells(); ++j) {
      const double x = map.origin_x_m() + (i + 0.5) * res;
      const double y = map.origin_y_m() + (j + 0.5) * res;
      if (u(rng) < dropout)
        continue;  // a cell the scans missed
      pts.push_back({Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y),
                                     static_cast<float>(height(x, y) + noise(rng))),
                     1e-6f});
    }
  }
  map.fuse(pts);
  return map;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty())
    return NAN;
  std::sort(v.begin(), v.end());
  const double n = static_cast<double>(v.size());
  return v[static_cast<size_t>(std::min(n - 1.0, std::floor(p * n)))];
}

using Query = std::function<Foothold(const ElevationMap&, double, double, double)>;

struct PlaneFigures {
  double median_deg = 0, p95_deg = 0, found = 0;
};

// Slope error of the chosen foothold on tilted planes (0, 10, 20 deg, three azimuths), 60
// nominal points each.
PlaneFigures plane_figures(const Query& query, double sigma_m) {
  std::vector<double> err;
  int asked = 0;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (double tilt_deg : {0.0, 10.0, 20.0}) {
    for (double az_deg : {0.0, 45.0, 120.0}) {
      const double t = std::tan(tilt_deg * kDeg), ca = std::cos(az_deg * kDeg),
                   sa = std::sin(az_deg * kDeg);
      const ElevationMap map = noisy_map(
          0.0, [&](double x, double y) { return t * (ca * x + sa * y); }, sigma_m,
          static_cast<uint32_t>(tilt_deg * 7 + az_deg));
      for (int k = 0; k < 60; ++k, ++asked) {
        const double x = u(rng), y = u(rng);
        const Foothold f = query(map, x, y, t * (ca * x + sa * y));
        if (f.found)
          err.push_back(std::abs(f.cost.slope_rad - tilt_deg * kDeg) / kDeg);
      }
    }
  }
  return {percentile(err, 0.5), percentile(err, 0.95), static_cast<double>(err.size()) / asked};
}

struct StairFigures {
  double near_edge = 0, found = 0, height_err_mm = 0;
};

// Three 2 cm steps with 15 cm treads from x = 0.3 m (the simulator's stairs); 400 nominal points
// over them. Near an edge: the chosen centre within 2.2 cm of a riser (the 12 mm foot plus one
// cell).
StairFigures stair_figures(const Query& query, double sigma_m, double rise_m, double dropout) {
  const auto tread = [&](double x) {
    return rise_m * (x < 0.3 ? 0.0 : x < 0.45 ? 1.0 : x < 0.6 ? 2.0 : 3.0);
  };
  const ElevationMap map = noisy_map(
      0.45, [&](double x, double) { return tread(x); }, sigma_m, 3, dropout);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> ux(0.22, 0.68), uy(-0.2, 0.2);
  int found = 0, near = 0, asked = 0;
  std::vector<double> herr;
  for (int k = 0; k < 400; ++k, ++asked) {
    const double x = ux(rng), y = uy(rng);
    const Foothold f = query(map, x, y, tread(x));
    if (!f.found)
      continue;
    ++found;
    double d = 1.0;
    for (double edge : {0.3, 0.45, 0.6})
      d = std::min(d, std::abs(f.x_m - edge));
    near += d < 0.022;
    herr.push_back(std::abs(f.z_m - tread(f.x_m)) * 1e3);
  }
  return {static_cast<double>(near) / std::max(1, found), static_cast<double>(found) / asked,
          percentile(herr, 0.95)};
}

const FootholdModel kModel;
const Query kWindowPlane = [](const ElevationMap& m, double x, double y, double ref) {
  return best_foothold(m, kModel, x, y, ref);
};
const Query kSurface = [](const ElevationMap& m, double x, double y, double ref) {
  return best_foothold_on_surface(m, kModel, SurfaceConfig{}, x, y, ref);
};

TEST(FootholdSurface, SlopeFromTheSurfaceIsCloserOnNoisyPlanes) {
  for (double sigma : {0.001, 0.003}) {
    const PlaneFigures w = plane_figures(kWindowPlane, sigma), s = plane_figures(kSurface, sigma);
    std::printf(
        "noisy plane, %.0f mm: slope error median / 95th %%, found: window plane %.2f / "
        "%.2f deg, %.2f; MLS surface %.2f / %.2f deg, %.2f\n",
        sigma * 1e3, w.median_deg, w.p95_deg, w.found, s.median_deg, s.p95_deg, s.found);
    EXPECT_LT(s.p95_deg, w.p95_deg);
    EXPECT_LT(s.median_deg, w.median_deg);
    EXPECT_GE(s.found, w.found - 0.02);
  }
}

TEST(FootholdSurface, StairsFigures) {
  struct Case {
    double sigma, rise, dropout;
  };
  for (const Case& c : {Case{0.001, 0.02, 0.0}, Case{0.003, 0.02, 0.0}, Case{0.003, 0.02, 0.2},
                        Case{0.001, 0.008, 0.0}, Case{0.003, 0.008, 0.2}}) {
    const StairFigures w = stair_figures(kWindowPlane, c.sigma, c.rise, c.dropout),
                       s = stair_figures(kSurface, c.sigma, c.rise, c.dropout);
    std::printf(
        "stairs, rise %.0f mm, noise %.0f mm, dropout %.0f %%: near an edge, found, height "
        "error 95th %%: window plane %.3f, %.2f, %.1f mm; MLS surface %.3f, %.2f, %.1f mm\n",
        c.rise * 1e3, c.sigma * 1e3, c.dropout * 100, w.near_edge, w.found, w.height_err_mm,
        s.near_edge, s.found, s.height_err_mm);
    EXPECT_LE(s.near_edge, w.near_edge);
    EXPECT_GE(s.found, w.found - 0.02);
    EXPECT_LT(s.height_err_mm, 3.0 * c.sigma * 1e3);  // the tread's height, within the noise
    if (c.rise < kModel.edge_threshold_m) {
      // A lip lower than the edge threshold: the window plane does not see it as an edge, the
      // wider surface fit tilts over it.
      EXPECT_LT(s.near_edge, 0.5 * w.near_edge);
    }
  }
}

TEST(FootholdSurface, NothingWhereNothingWasSeen) {
  ElevationMap map;
  map.recentre(0.0, 0.0, 0.0);
  std::vector<TerrainPoint> pts;
  for (int i = 0; i < map.cells(); ++i) {
    for (int j = 0; j < map.cells(); ++j) {
      const float x = static_cast<float>(map.origin_x_m() + (i + 0.5) * map.resolution_m());
      const float y = static_cast<float>(map.origin_y_m() + (j + 0.5) * map.resolution_m());
      if (x < 0.2f)
        pts.push_back({Eigen::Vector3f(x, y, 0.0f), 1e-6f});
    }
  }
  map.fuse(pts);
  EXPECT_TRUE(best_foothold_on_surface(map, kModel, SurfaceConfig{}, 0.0, 0.0, 0.0).found);
  // Deep in the never-seen half, and on its border: no surface, no foothold.
  EXPECT_FALSE(best_foothold_on_surface(map, kModel, SurfaceConfig{}, 0.4, 0.0, 0.0).found);
  const Foothold border = best_foothold_on_surface(map, kModel, SurfaceConfig{}, 0.2, 0.0, 0.0);
  if (border.found) {
    EXPECT_LT(border.x_m, 0.2 - kModel.foot_radius_m);
  }
  EXPECT_FALSE(best_foothold_on_surface(map, kModel, SurfaceConfig{}, NAN, 0.0, 0.0).found);
  EXPECT_FALSE(best_foothold_on_surface(map, kModel, SurfaceConfig{}, 5.0, 0.0, 0.0).found);
}

TEST(FootholdSurface, OnATiltedPlaneTheFootholdLiesOnIt) {
  const double t = std::tan(15.0 * kDeg);
  const ElevationMap map = noisy_map(
      0.0, [&](double x, double) { return t * x; }, 0.001, 4);
  const Foothold f = best_foothold_on_surface(map, kModel, SurfaceConfig{}, 0.1, 0.05, t * 0.1);
  ASSERT_TRUE(f.found);
  EXPECT_NEAR(f.z_m, t * f.x_m, 0.002);
  EXPECT_NEAR(f.cost.slope_rad, 15.0 * kDeg, 3.0 * kDeg);
  EXPECT_LT(f.cost.roughness_m, 0.002);
  // Past the slope limit (0.35 rad = 20 deg): refused.
  const double steep = std::tan(25.0 * kDeg);
  const ElevationMap m2 = noisy_map(
      0.0, [&](double x, double) { return steep * x; }, 0.001, 4);
  EXPECT_FALSE(best_foothold_on_surface(m2, kModel, SurfaceConfig{}, 0.1, 0.05, steep * 0.1).found);
}

}  // namespace
}  // namespace bluefoot::upper
