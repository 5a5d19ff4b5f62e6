// The short in-process fuzz run of both parsers (ASan in the host-asan preset). The long run
// (1e7 inputs each) is `upper_lidar_fuzz --inputs 10000000`; its result is in docs/upper_brain.md.
#include "drivers/lidar_fuzz.h"

#include <gtest/gtest.h>

namespace bluefoot::upper {
namespace {

TEST(LidarFuzz, ScipSurvivesAndResyncsWithinOneFrame) {
  const FuzzReport r = fuzz_scip(1, 20000);
  EXPECT_EQ(r.malformed, 0u);
  EXPECT_EQ(r.y_delivered, r.inputs);
  EXPECT_GT(r.x_delivered, r.inputs * 99 / 100);
  EXPECT_GT(r.parser_errors, r.inputs / 2);  // the damage was seen, not silently accepted
}

TEST(LidarFuzz, Xv11SurvivesAndResyncsWithinOneFrame) {
  const FuzzReport r = fuzz_xv11(2, 50000);
  EXPECT_EQ(r.malformed, 0u);
  EXPECT_EQ(r.y_delivered, r.inputs);
  EXPECT_GT(r.x_delivered, r.inputs * 999 / 1000);
  EXPECT_GT(r.parser_errors, r.inputs / 2);
}

TEST(LidarFuzz, Xv11DriverPathSurvivesAndResyncsWithinOneFrame) {
  const FuzzReport r = fuzz_xv11_driver(3, 30000);
  EXPECT_EQ(r.malformed, 0u);
  EXPECT_EQ(r.y_delivered, r.inputs);
  EXPECT_GT(r.x_delivered, r.inputs * 99 / 100);  // lost only where a hang-up came first
  EXPECT_GT(r.parser_errors, r.inputs / 2);
  EXPECT_GT(r.scans, r.inputs / 60);  // 3 packets an input: a turn every 30 inputs, most pass
}

}  // namespace
}  // namespace bluefoot::upper
