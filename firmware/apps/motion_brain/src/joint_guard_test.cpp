// The joint guard (joint_guard.h): no non-finite or out-of-limit target leaves it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "bluefoot/apps/motion_brain/joint_guard.h"

namespace bluefoot::apps {
namespace {

TEST(JointGuard, NonFiniteTargetIsRefusedAndTheLastSafePoseHeld) {
  const RobotModel& m = bluefoot_default_model();
  JointGuard g(m, 0.02f, 0.1f);
  float in[kJointCount], out[kJointCount];
  for (int k = 0; k < kJointCount; ++k)
    in[k] = m.standing_q_rad[k % 4] + 0.05f;
  ASSERT_TRUE(g.apply(in, out));
  float held[kJointCount];
  for (int k = 0; k < kJointCount; ++k)
    held[k] = out[k];
  in[7] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(g.apply(in, out));
  for (int k = 0; k < kJointCount; ++k)
    EXPECT_EQ(out[k], held[k]);
  in[7] = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(g.apply(in, out));
  EXPECT_EQ(g.counters().non_finite, 2u);
}

TEST(JointGuard, RandomTargetsAlwaysLeaveInsideTheLimitsAndSlowEnough) {
  const RobotModel& m = bluefoot_default_model();
  JointGuard g(m, 0.02f, 0.1f);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-10.0f, 10.0f);
  float in[kJointCount], out[kJointCount], prev[kJointCount];
  for (int k = 0; k < kJointCount; ++k)
    prev[k] = g.last_safe()[k];
  for (int it = 0; it < 2000; ++it) {
    for (float& q : in)
      q = u(rng);
    ASSERT_TRUE(g.apply(in, out));
    ASSERT_TRUE(g.within_limits(out));
    for (int k = 0; k < kJointCount; ++k) {
      ASSERT_LE(std::fabs(out[k] - prev[k]), 0.1f + 1e-6f);
      prev[k] = out[k];
    }
  }
  EXPECT_GT(g.counters().range_clamps, 0u);
  EXPECT_GT(g.counters().rate_clamps, 0u);
}

}  // namespace
}  // namespace bluefoot::apps
