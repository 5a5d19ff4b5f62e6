// Kinematic odometry (leg_odometry.h): feet held in the world while the trunk moves (IK of the
// feet from the true trunk pose gives the joint angles a real robot would report); the odometry
// must follow the true trunk, including its height, pitching and climbing.
#include "bluefoot/kinematics/leg_odometry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "bluefoot/kinematics/leg_ik.h"

namespace bluefoot {
namespace {

constexpr float kHeight = 0.13f;  // motion_brain.stand_height_m

struct Rig {
  const RobotModel& model = bluefoot_default_model();
  Vec3f feet[kLegCount];  // world
  float gamma[kLegCount];
  Rig() {
    for (int i = 0; i < kLegCount; ++i) {
      const float s = model.leg_angle_rad[i], r = model.hip_offset_m + 0.13f;
      feet[i] = Vec3f(r * std::cos(s), r * std::sin(s), model.foot.radius_m);
      gamma[i] = model.gait.ankle_gamma_rad;
    }
  }
  // Joint angles for the trunk at p (world), attitude rpy, feet where they are.
  void joints(const Vec3f& p, const float rpy[3], float q[kJointCount]) const {
    TrunkPose t;
    t.position_m = p;
    t.rpy_rad = Vec3f(rpy[0], rpy[1], rpy[2]);
    IkResult res[kLegCount];
    ASSERT_EQ(robot_ik_world<float>(model, t, feet, gamma, q, res), kIkOk);
  }
};

TEST(LegOdometry, StartsAtTheTrunkHeightOverTheStanceFeet) {
  Rig rig;
  const float rpy[3] = {0.02f, -0.03f, 0.4f};
  float q[kJointCount];
  rig.joints(Vec3f(0.0f, 0.0f, kHeight), rpy, q);
  LegOdometryState s;
  ASSERT_TRUE(leg_odometry_start(rig.model, s, q, rpy, 0x0F, 0.0f, 0.12f));
  EXPECT_NEAR(s.position_m.z(), kHeight, 1e-4f);
  EXPECT_EQ(s.position_m.x(), 0.0f);
  LegOdometryState none;
  ASSERT_TRUE(leg_odometry_start(rig.model, none, q, rpy, 0x00, 0.01f, 0.12f));
  EXPECT_NEAR(none.position_m.z(), 0.13f, 1e-6f);  // no foot down: the fallback height
}

TEST(LegOdometry, FollowsATrunkThatSwaysBobsAndPitchesOverFixedFeet) {
  Rig rig;
  float q[kJointCount];
  const float rpy0[3] = {0.0f, 0.0f, 0.0f};
  rig.joints(Vec3f(0.0f, 0.0f, kHeight), rpy0, q);
  LegOdometryState s;
  ASSERT_TRUE(leg_odometry_start(rig.model, s, q, rpy0, 0x0F, 0.0f, kHeight));
  const float dt = 0.01f;
  Vec3f p(0.0f, 0.0f, kHeight);
  for (int k = 1; k <= 100; ++k) {
    const float t = dt * static_cast<float>(k);
    p = Vec3f(0.02f * std::sin(3.0f * t), 0.01f * std::sin(5.0f * t),
              kHeight + 0.004f * std::sin(9.4f * t));
    const float rpy[3] = {0.02f * std::sin(4.0f * t), 0.03f * std::sin(9.4f * t), 0.1f * t};
    rig.joints(p, rpy, q);
    // The fallback must not be used: a wrong one shows.
    ASSERT_TRUE(leg_odometry_update(rig.model, s, q, rpy, 0x0F, Vec3f(1.0f, 0.0f, 0.0f), dt));
  }
  EXPECT_NEAR(s.position_m.x(), p.x(), 1e-4f);
  EXPECT_NEAR(s.position_m.y(), p.y(), 1e-4f);
  EXPECT_NEAR(s.position_m.z(), p.z(), 1e-4f);
  EXPECT_EQ(s.leg_updates, 100u);
  EXPECT_EQ(s.fallback_updates, 0u);
}

TEST(LegOdometry, WalksAndClimbsWithAlternatingStancePairs) {
  // A trot: the diagonal pairs take turns; each stance pair pushes the trunk 3 cm forward, then
  // the swing pair lands 6 cm ahead, the second time on a 2 cm step.
  Rig rig;
  float q[kJointCount];
  const float rpy[3] = {0.0f, 0.0f, 0.0f};
  Vec3f p(0.0f, 0.0f, kHeight);
  rig.joints(p, rpy, q);
  LegOdometryState s;
  ASSERT_TRUE(leg_odometry_start(rig.model, s, q, rpy, 0x0F, 0.0f, kHeight));
  const uint8_t pairs[2] = {0x05, 0x0A};  // legs 1+3, 2+4
  for (int half = 0; half < 6; ++half) {
    const uint8_t stance = pairs[half % 2];
    for (int k = 1; k <= 30; ++k) {
      p.x() += 0.001f;
      p.z() += half >= 2 ? 0.02f / 180.0f : 0.0f;  // the trunk rises as it climbs
      rig.joints(p, rpy, q);
      ASSERT_TRUE(leg_odometry_update(rig.model, s, q, rpy, stance, Vec3f::Zero(), 0.01f));
    }
    // The swing pair lands ahead (the joints change, but no stance foot moved): double support.
    for (int i = 0; i < kLegCount; ++i) {
      if (!((stance >> i) & 1u)) {
        rig.feet[i].x() += 0.06f;
        rig.feet[i].z() = rig.model.foot.radius_m + (half >= 1 ? 0.02f : 0.0f);
      }
    }
    rig.joints(p, rpy, q);
    ASSERT_TRUE(leg_odometry_update(rig.model, s, q, rpy, 0x0F, Vec3f(1.0f, 0.0f, 0.0f), 0.01f));
  }
  EXPECT_NEAR(s.position_m.x(), p.x(), 1e-4f);
  EXPECT_NEAR(s.position_m.z(), p.z(), 1e-4f);
  EXPECT_EQ(s.fallback_updates, 0u);
}

TEST(LegOdometry, FallbackWithoutStanceAndNonFiniteInputRefused) {
  Rig rig;
  float q[kJointCount];
  const float rpy[3] = {0.0f, 0.0f, 0.0f};
  rig.joints(Vec3f(0.0f, 0.0f, kHeight), rpy, q);
  LegOdometryState s;
  EXPECT_FALSE(
      leg_odometry_update(rig.model, s, q, rpy, 0x0F, Vec3f::Zero(), 0.01f));  // not started
  ASSERT_TRUE(leg_odometry_start(rig.model, s, q, rpy, 0x0F, 0.0f, kHeight));
  ASSERT_TRUE(leg_odometry_update(rig.model, s, q, rpy, 0x00, Vec3f(0.1f, 0.0f, 0.0f), 0.01f));
  EXPECT_NEAR(s.position_m.x(), 0.001f, 1e-7f);
  float bad[kJointCount];
  for (int k = 0; k < kJointCount; ++k)
    bad[k] = q[k];
  bad[5] = NAN;
  const Vec3f before = s.position_m;
  EXPECT_FALSE(leg_odometry_update(rig.model, s, bad, rpy, 0x0F, Vec3f::Zero(), 0.01f));
  const float bad_rpy[3] = {0.0f, INFINITY, 0.0f};
  EXPECT_FALSE(leg_odometry_update(rig.model, s, q, bad_rpy, 0x0F, Vec3f::Zero(), 0.01f));
  EXPECT_FALSE(leg_odometry_start(rig.model, s, bad, rpy, 0x0F, 0.0f, kHeight));
  EXPECT_EQ(s.position_m, before);
  EXPECT_EQ(s.rejected, 4u);
}

}  // namespace
}  // namespace bluefoot
