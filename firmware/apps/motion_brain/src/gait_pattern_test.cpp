// Foot trajectories and gait phases (gait_pattern.h, gait_phases.h).
#include <gtest/gtest.h>

#include <cmath>

#include "bluefoot/apps/motion_brain/gait_pattern.h"
#include "bluefoot/apps/motion_brain/gait_phases.h"

namespace bluefoot::apps {
namespace {

TEST(GaitPattern, StanceFootStaysOnTheGroundWhileTheBodyMoves) {
  // Over a stance the foot moves against the body by exactly v * T_stance, linearly, at z = 0.
  const Vec3f nominal(0.157f, 0.157f, -0.115f);
  const BodyTwist tw{0.1f, 0.0f, 0.0f};
  const float T = 0.3f;
  const Vec3f a = foot_target(nominal, tw, T, 0.03f, LegPhase{false, 0.0f});
  const Vec3f b = foot_target(nominal, tw, T, 0.03f, LegPhase{false, 1.0f});
  EXPECT_NEAR(a.x() - b.x(), 0.1f * T, 1e-6f);
  EXPECT_NEAR(a.z(), nominal.z(), 1e-7f);
  EXPECT_NEAR(0.5f * (a.x() + b.x()), nominal.x(), 1e-6f);  // centred on the nominal point
}

TEST(GaitPattern, SwingReturnsTheFootAndLiftsIt) {
  const Vec3f nominal(0.157f, -0.157f, -0.115f);
  const BodyTwist tw{0.1f, 0.0f, 0.0f};
  const Vec3f start = foot_target(nominal, tw, 0.3f, 0.03f, LegPhase{true, 0.0f});
  const Vec3f mid = foot_target(nominal, tw, 0.3f, 0.03f, LegPhase{true, 0.5f});
  const Vec3f end = foot_target(nominal, tw, 0.3f, 0.03f, LegPhase{true, 1.0f});
  const Vec3f stance_start = foot_target(nominal, tw, 0.3f, 0.03f, LegPhase{false, 0.0f});
  const Vec3f stance_end = foot_target(nominal, tw, 0.3f, 0.03f, LegPhase{false, 1.0f});
  // Continuous at both boundaries: swing starts where stance ended and ends where it begins.
  EXPECT_NEAR((start - stance_end).norm(), 0.0f, 1e-6f);
  EXPECT_NEAR((end - stance_start).norm(), 0.0f, 1e-6f);
  EXPECT_NEAR(mid.z() - nominal.z(), 0.03f, 1e-6f);
  EXPECT_NEAR(mid.x(), nominal.x(), 1e-6f);
}

TEST(GaitPattern, TurningMovesEachFootAlongItsCircle) {
  const Vec3f p(0.157f, 0.157f, 0.0f);
  const Vec3f v = body_velocity_at(BodyTwist{0.0f, 0.0f, 0.3f}, p);
  EXPECT_NEAR(v.dot(p), 0.0f, 1e-7f);  // tangential
  EXPECT_NEAR(v.norm(), 0.3f * std::hypot(0.157f, 0.157f), 1e-6f);
}

TEST(GaitPhases, TrotPairsAndWalkSequence) {
  GaitPhases g;
  g.reset(GaitKind::kTrot, 0.5f);
  EXPECT_FLOAT_EQ(g.phase(0), g.phase(2));
  EXPECT_FLOAT_EQ(wrap01(g.phase(0) - g.phase(1)), 0.5f);
  // Switch to the walk: the offsets blend over the blend time, then hold the walk's.
  for (int k = 0; k < 200; ++k)
    g.update(0.01f, 1.0f, GaitKind::kWalk, 0.75f, 1.0f);
  float off[kLegCount];
  gait_offsets(GaitKind::kWalk, off);
  for (int i = 0; i < kLegCount; ++i) {
    EXPECT_NEAR(wrap01(g.phase(0) - g.phase(i) + 1e-4f) - 1e-4f, off[i], 1e-4f) << i;
  }
  EXPECT_NEAR(g.duty(), 0.75f, 1e-6f);
  EXPECT_GT(g.touch_downs(), 4u);
}

TEST(GaitPhases, SplitPhase) {
  const LegPhase a = split_phase(0.125f, 0.75f);
  EXPECT_TRUE(a.swing);
  EXPECT_FLOAT_EQ(a.progress, 0.5f);
  const LegPhase b = split_phase(0.625f, 0.75f);
  EXPECT_FALSE(b.swing);
  EXPECT_FLOAT_EQ(b.progress, 0.5f);
  EXPECT_FLOAT_EQ(wrap01(-0.25f), 0.75f);
  EXPECT_FLOAT_EQ(wrap01(NAN), 0.0f);
}

}  // namespace
}  // namespace bluefoot::apps
