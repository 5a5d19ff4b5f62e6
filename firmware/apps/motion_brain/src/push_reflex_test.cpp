// The push reflex's gate (push_reflex.h): a sustained push switches it on and the hold keeps it
// on; impacts that change direction, sub-threshold forces and non-finite samples do not.
#include "bluefoot/apps/motion_brain/push_reflex.h"

#include <gtest/gtest.h>

#include <limits>

namespace bluefoot::apps {
namespace {

constexpr float kDt = 0.01f;
constexpr PushReflexParams kP{0.02f, 20.0f, 0.5f};

TEST(PushReflex, SustainedPushSwitchesOnAndHolds) {
  PushReflexState s;
  const float push[2] = {0.0f, 25.0f};
  // Filtered (a = dt / filter_s = 0.5): 12.5, 18.75, 21.9 m/s^2.
  EXPECT_FALSE(push_reflex_update(kP, s, push, kDt));
  EXPECT_FALSE(push_reflex_update(kP, s, push, kDt));
  EXPECT_TRUE(push_reflex_update(kP, s, push, kDt));
  for (int k = 0; k < 8; ++k)
    push_reflex_update(kP, s, push, kDt);
  const float none[2] = {0.0f, 0.0f};
  int on_steps = 0;
  for (int k = 0; k < 100; ++k)
    on_steps += push_reflex_update(kP, s, none, kDt) ? 1 : 0;
  // On for about the hold time after the filtered force falls under the threshold.
  EXPECT_GE(on_steps, 48);
  EXPECT_LE(on_steps, 52);
}

TEST(PushReflex, AlternatingImpactsAndWeakForcesStayOff) {
  PushReflexState s;
  for (int k = 0; k < 200; ++k) {
    const float sgn = (k % 2 == 0) ? 1.0f : -1.0f;
    const float impact[2] = {sgn * 25.0f, -sgn * 25.0f};  // 35 m/s^2, sustained it would fire
    EXPECT_FALSE(push_reflex_update(kP, s, impact, kDt)) << k;
  }
  const float steady[2] = {25.0f, -25.0f};
  bool fired = false;
  for (int k = 0; k < 5; ++k)
    fired = push_reflex_update(kP, s, steady, kDt) || fired;
  EXPECT_TRUE(fired);  // the same magnitude, held in one direction
  PushReflexState w;
  const float weak[2] = {12.0f, 12.0f};  // 17 m/s^2, sustained
  for (int k = 0; k < 200; ++k)
    EXPECT_FALSE(push_reflex_update(kP, w, weak, kDt));
}

TEST(PushReflex, NonFiniteSamplesCountAsZero) {
  PushReflexState s;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const float bad[2] = {nan, inf};
  for (int k = 0; k < 10; ++k)
    EXPECT_FALSE(push_reflex_update(kP, s, bad, kDt));
  EXPECT_EQ(s.a_lp[0], 0.0f);
  EXPECT_EQ(s.a_lp[1], 0.0f);
}

}  // namespace
}  // namespace bluefoot::apps
