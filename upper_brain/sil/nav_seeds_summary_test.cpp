// The navigation goal over the ten seeds that nav_seeds_test.cpp ran (a ctest fixture:
// this test runs after all ten and fails when one of them did not record a result). The results
// are deleted once read, so a later run can never pass on stale ones.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "sil/testing/nav_seed_results.h"

namespace bluefoot::upper {
namespace {

TEST(NavSil, NineOfTenSeedsReachTheGoalThroughRandomBoxes) {
  int reached = 0, recorded = 0;
  double spl = 0.0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const auto r = read_nav_seed_result(BLUEFOOT_NAV_SEED_DIR, seed);
    EXPECT_TRUE(r.has_value()) << "seed " << seed << " recorded no result";
    if (!r) {
      continue;
    }
    ++recorded;
    reached += r->reached;
    spl += r->spl;
    std::remove(nav_seed_result_path(BLUEFOOT_NAV_SEED_DIR, seed).c_str());
  }
  ASSERT_EQ(recorded, 10);
  EXPECT_GE(reached, 9);        // the goal: at least 90 %
  EXPECT_GE(spl / 10.0, 0.55);  // measured 0.72 (docs/upper_brain.md): a regression shows
}

}  // namespace
}  // namespace bluefoot::upper
