#include "world/world.h"

#include <gtest/gtest.h>

#include <cmath>

namespace bluefoot::sim {
namespace {

const RobotModel& model() {
  return bluefoot_default_model();
}

std::array<double, kJointCount> standing_q() {
  std::array<double, kJointCount> q{};
  for (int k = 0; k < kJointCount; ++k) {
    q[static_cast<size_t>(k)] = model().standing_q_rad[k % kJointsPerLeg];
  }
  return q;
}

Pose at_height(double z) {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(0, 0, z);
  return T;
}

TEST(World, HingeAnglesMatchThePlacedJointAngles) {
  World w(model(), WorldConfig{});
  std::array<double, kJointCount> q{};
  for (int k = 0; k < kJointCount; ++k) {
    q[static_cast<size_t>(k)] = 0.1 * ((k % 4) + 1) * ((k / 4) % 2 == 0 ? 1 : -1);
  }
  w.place_robot(at_height(0.5), q);
  for (int k = 0; k < kJointCount; ++k) {
    EXPECT_NEAR(w.q(k), q[static_cast<size_t>(k)], 1e-9) << k;
  }
  EXPECT_NEAR(w.trunk_pose().translation().z(), 0.5, 1e-12);
}

TEST(World, DroppedRobotFallsWithG) {
  World w(model(), WorldConfig{});
  w.place_robot(at_height(2.0), standing_q());
  for (int i = 0; i < 300; ++i) {
    w.step();
  }
  const double t = w.time_s();
  EXPECT_NEAR(w.trunk_velocity_W().z(), -9.81 * t, 1e-6);
  // Semi-implicit Euler lags the exact parabola by g dt t / 2 (1.5 mm here).
  EXPECT_NEAR(w.trunk_pose().translation().z(), 2.0 - 0.5 * 9.81 * t * t, 2e-3);
  EXPECT_EQ(w.contact_count(), 0);
}

TEST(World, StandingContactForcesSumToTheWeight) {
  World w(model(), WorldConfig{});
  w.place_robot(at_height(static_cast<double>(model().standing_height_m) + 0.002), standing_q());
  double fz = 0.0;
  int n = 0;
  for (int i = 0; i < 3000; ++i) {
    w.step();
    if (i >= 2000) {
      fz += w.total_contact_force_W().z();
      ++n;
    }
  }
  const double weight = static_cast<double>(model().total_mass_kg) * 9.81;
  EXPECT_NEAR(fz / n, weight, 0.01 * weight);
  for (int leg = 0; leg < kLegCount; ++leg) {
    EXPECT_TRUE(w.foot_contact(leg)) << leg;
  }
  EXPECT_NEAR(w.trunk_pose().translation().z(), model().standing_height_m, 0.01);
}

TEST(World, JointFollowsAStepAtTheServoSpeedLimit) {
  WorldConfig cfg;
  cfg.gravity_mps2 = 0.0;
  World w(model(), cfg);
  w.place_robot(at_height(1.0), std::array<double, kJointCount>{});
  dJointID fix = dJointCreateFixed(w.ode_world(), nullptr);
  dJointAttach(fix, w.trunk_body(), nullptr);
  dJointSetFixed(fix);
  const int knee = 2;  // leg 1 knee
  const double target = -1.0;
  w.set_goal(knee, target);
  const double max_speed = static_cast<double>(model().servo.max_speed_radps);
  double peak = 0.0;
  double t_90 = -1.0;
  for (int i = 0; i < 1000; ++i) {
    w.step();
    peak = std::max(peak, std::fabs(w.qd(knee)));
    if (t_90 < 0.0 && w.q(knee) < 0.9 * w.q_ref(knee)) {
      t_90 = w.time_s();
    }
  }
  EXPECT_LE(peak, max_speed * 1.001);
  // Unloaded, only the gearbox friction keeps it below the top speed.
  EXPECT_GE(peak, max_speed * 0.9);
  // 0.9 rad at the top speed takes 0.9 / max_speed; acceleration and the approach add a little.
  EXPECT_GT(t_90, 0.9 / max_speed);
  EXPECT_LT(t_90, 1.25 * 0.9 / max_speed);
  EXPECT_NEAR(w.q(knee), w.q_ref(knee), 0.01);
}

}  // namespace
}  // namespace bluefoot::sim
