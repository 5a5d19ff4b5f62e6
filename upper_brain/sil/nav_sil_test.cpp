// The upper brain in the walking simulation is deterministic: the same nav_random seed gives the
// same walk, the same scans and the same detections. The ten-seed goal check: nav_seeds_test.cpp.
#include <gtest/gtest.h>

#include "sil/testing/nav_run.h"

namespace bluefoot::upper {
namespace {

TEST(NavSil, SameSeedSameRun) {
  const NavRun a = run_nav(BLUEFOOT_SCENARIO_DIR, 3, 12.0),
               b = run_nav(BLUEFOOT_SCENARIO_DIR, 3, 12.0);
  EXPECT_EQ(a.nav.path_length_m, b.nav.path_length_m);
  EXPECT_EQ(a.up.pose_x_m, b.up.pose_x_m);
  EXPECT_EQ(a.up.pose_y_m, b.up.pose_y_m);
  EXPECT_EQ(a.up.scans, b.up.scans);
  EXPECT_EQ(a.up.detections, b.up.detections);
  EXPECT_GT(a.nav.path_length_m, 0.1);  // it walked
}

}  // namespace
}  // namespace bluefoot::upper
