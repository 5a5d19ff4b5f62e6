// The trunk height held to the map through the feet: a map of known ground, a trunk whose
// reported height drifts; the corrected height must follow the truth, and feet on an edge or on
// cells never seen must be left out.
#include "terrain/foot_height_correction.h"

#include <gtest/gtest.h>

#include <cmath>

namespace bluefoot::upper {
namespace {

// A map of flat ground at `z` (with a 2 cm step up from x = `step_x`), every cell observed.
ElevationMap ground_map(double z, double step_x = 10.0) {
  ElevationMap map;
  map.recentre(0.0, 0.0, 0.0);
  std::vector<TerrainPoint> pts;
  for (int k = 0; k < 5; ++k) {
    for (double x = -0.5; x <= 0.5; x += 0.01) {
      for (double y = -0.3; y <= 0.3; y += 0.01) {
        TerrainPoint p;
        p.p_W_m = Eigen::Vector3d(x + 0.005, y + 0.005, z + (x + 0.005 >= step_x ? 0.02 : 0.0))
                      .cast<float>();
        p.var_z_m2 = 1e-5f;
        pts.push_back(p);
      }
    }
  }
  map.fuse(pts);
  return map;
}

// Four feet 0.13 m below the trunk at +-0.12 m, +-0.09 m (foot centres, trunk frame).
std::array<float, 12> feet() {
  return {0.12f,  0.09f,  -0.115f, -0.12f, 0.09f,  -0.115f,
          -0.12f, -0.09f, -0.115f, 0.12f,  -0.09f, -0.115f};
}

TEST(FootHeight, RemovesAHeightDriftOfTheOdometry) {
  const ElevationMap map = ground_map(0.0);
  FootHeightCorrection c;
  const double true_z =
      0.13;  // foot centres 0.115 below: contact points at 0 with the 15 mm radius
  double corrected = 0.0;
  for (int k = 0; k <= 1000; ++k) {  // 10 s at 100 Hz, drifting 2.5 mm/s up
    const double t = 0.01 * k;
    const double odo_z = true_z + 0.0025 * t;
    corrected = odo_z - c.offset_m();
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(0.0, 0.0, corrected);
    c.update(map, T, feet(), k % 50 < 25 ? 0x05 : 0x0A, t);  // a trot's pairs
  }
  // A first-order loop lags a ramp by rate x time constant: 2.5 mm; without it, 25 mm.
  EXPECT_NEAR(corrected, true_z, 0.003);
  EXPECT_GT(c.stats().feet_used, 1500u);
}

TEST(FootHeight, FeetOnAnEdgeOrOnUnseenCellsAreLeftOut) {
  // Feet at x = +-0.12 m; the step edge at 0.12 m runs under the front feet.
  const ElevationMap map = ground_map(0.0, 0.12);
  FootHeightCorrection c;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.0, 0.0, 0.14);  // 1 cm high
  c.update(map, T, feet(), 0x0F, 0.0);
  c.update(map, T, feet(), 0x0F, 0.01);
  EXPECT_EQ(c.stats().feet_refused, 4u);  // the front feet on the edge, twice
  EXPECT_EQ(c.stats().feet_used, 4u);     // the hind feet
  EXPECT_GT(c.offset_m(), 0.0);           // moving the trunk down
  // A map never seen: nothing happens.
  ElevationMap empty;
  empty.recentre(0.0, 0.0, 0.0);
  FootHeightCorrection d;
  d.update(empty, T, feet(), 0x0F, 0.0);
  d.update(empty, T, feet(), 0x0F, 0.5);
  EXPECT_EQ(d.offset_m(), 0.0);
  EXPECT_EQ(d.stats().updates, 0u);
  // No contacts: nothing either; NaN feet are skipped.
  std::array<float, 12> bad = feet();
  bad[0] = NAN;
  FootHeightCorrection e;
  e.update(map, T, bad, 0x01, 0.0);
  e.update(map, T, feet(), 0x00, 0.01);
  EXPECT_EQ(e.stats().updates, 0u);
}

}  // namespace
}  // namespace bluefoot::upper
