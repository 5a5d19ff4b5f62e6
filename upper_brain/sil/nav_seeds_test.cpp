// The upper brain walks the robot through nav_random's seeded box worlds, one ctest entry per seed
// (seeds 1-10) so that ctest spreads the runs over the cores. Each seed asserts what must hold on
// every run and records whether it reached the goal; the summary test (nav_seeds_summary_test.cpp)
// asserts the rate over all ten. The 50 seeds: tools/bluefoot bench nav.
#include <gtest/gtest.h>

#include "sil/testing/nav_run.h"
#include "sil/testing/nav_seed_results.h"

namespace bluefoot::upper {
namespace {

class NavSeed : public ::testing::TestWithParam<int> {};

TEST_P(NavSeed, WalksTheBoxWorldWithoutFallingOrLinkErrors) {
  const uint64_t seed = static_cast<uint64_t>(GetParam());
  const NavRun r = run_nav(BLUEFOOT_SCENARIO_DIR, seed);
  EXPECT_EQ(r.falls, 0);
  EXPECT_EQ(r.boxes, 5u);
  ASSERT_TRUE(r.nav.have_shortest);
  // The upper brain saw the world through its drivers: SCIP scans, EXI states, no errors.
  EXPECT_GT(r.up.urg_scans, 100u);
  EXPECT_EQ(r.up.urg_parser_errors, 0u);
  EXPECT_EQ(r.up.link_rejected, 0u);
  EXPECT_GT(r.up.link_states, 1000u);
  if (r.nav.goal_reached) {
    EXPECT_LE(r.nav.final_distance_m, 0.15);
    EXPECT_GE(r.nav.path_length_m, r.nav.shortest_path_m);  // nobody beats the grid search
  }
  ASSERT_TRUE(write_nav_seed_result(BLUEFOOT_NAV_SEED_DIR,
                                    NavSeedResult{seed, r.nav.goal_reached, r.nav.spl}));
}

INSTANTIATE_TEST_SUITE_P(Seeds, NavSeed, ::testing::Range(1, 11));

}  // namespace
}  // namespace bluefoot::upper
