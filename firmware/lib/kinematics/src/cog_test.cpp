// COG (eq. 5.11): the standing pose against a hand computation, invariance under trunk motion,
// and agreement with the COG of the rigid bodies the simulator builds.
#include "bluefoot/kinematics/cog.h"

#include <gtest/gtest.h>

#include <random>

namespace bluefoot {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Vec3d = Vec3T<double>;

void standing_q(double q[kJointCount]) {
  for (int k = 0; k < kJointCount; ++k) {
    q[k] = static_cast<double>(bluefoot_default_model().standing_q_rad[k % kJointsPerLeg]);
  }
}

TEST(Cog, StandingPoseByHand) {
  // Trunk core 900 g at z = +30 mm; per leg (hip frame, a = 65 mm, standing pose):
  //   servos 54.6 g at z = 0, 0, 0, -a; brackets 9, 7, 7, 7 g at z = 0, 0, -a/2, -3a/2;
  //   foot 9 g at z = -2a. By symmetry x = y = 0.
  const double per_leg = 0.0546 * -0.065 + 0.007 * -0.0325 + 0.007 * -0.0975 + 0.009 * -0.13;
  const double total = 0.900 + 4 * (4 * 0.0546 + 0.009 + 3 * 0.007 + 0.009);
  const double z = (0.900 * 0.030 + 4 * per_leg) / total;  // = 2.324 mm
  double q[kJointCount];
  standing_q(q);
  double m_t = 0;
  const Vec3d cog =
      robot_cog_world<double>(bluefoot_default_model(), TrunkPoseT<double>(), q, &m_t);
  EXPECT_NEAR(m_t, 1.9296, 1e-6);
  EXPECT_NEAR(total, 1.9296, 1e-12);
  // sigma_i is stored as float, so the four legs are symmetric to ~1e-8 only.
  EXPECT_NEAR(cog(0), 0.0, 1e-7);
  EXPECT_NEAR(cog(1), 0.0, 1e-7);
  EXPECT_NEAR(cog(2), z, 1e-8);
  EXPECT_NEAR(z, 0.0023238, 1e-6);
}

TEST(Cog, MovesWithTheTrunk) {
  const RobotModel& m = bluefoot_default_model();
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 200; ++n) {
    double q[kJointCount];
    for (double& v : q) {
      v = u(rng);
    }
    TrunkPoseT<double> trunk;
    trunk.position_m = Vec3d(u(rng), u(rng), u(rng));
    trunk.rpy_rad = Vec3d(u(rng), u(rng), kPi * u(rng));
    const Vec3d c0 = robot_cog_world<double>(m, TrunkPoseT<double>(), q);
    const Vec3d c = robot_cog_world<double>(m, trunk, q);
    EXPECT_LT((c - trunk_transform<double>(trunk).apply(c0)).norm(), 1e-12);
  }
}

TEST(Cog, EqualsTheCogOfTheRigidBodies) {
  // The simulator's bodies (trunk box, 16 link boxes, 4 foot spheres) and the eq. 5.11 point
  // masses describe the same mass distribution.
  const RobotModel& m = bluefoot_default_model();
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int n = 0; n < 200; ++n) {
    double q[kJointCount];
    for (double& v : q) {
      v = u(rng);
    }
    TrunkPoseT<double> trunk;
    trunk.rpy_rad = Vec3d(0.3 * u(rng), 0.3 * u(rng), u(rng));
    const Vec3d tc(m.trunk.com_m[0], m.trunk.com_m[1], m.trunk.com_m[2]);
    Vec3d moment = static_cast<double>(m.trunk.mass_kg) * trunk_transform<double>(trunk).apply(tc);
    double mass = static_cast<double>(m.trunk.mass_kg);
    for (int i = 0; i < kLegCount; ++i) {
      PoseT<double> frames[kJointsPerLeg];
      leg_link_frames_world<double>(m, i, trunk, q + 4 * i, frames);
      for (int j = 0; j < kJointsPerLeg; ++j) {
        const BoxBody& b = m.link[j];
        moment += static_cast<double>(b.mass_kg) *
                  frames[j].apply(Vec3d(b.com_m[0], b.com_m[1], b.com_m[2]));
        mass += static_cast<double>(b.mass_kg);
      }
      const Vec3d fc(m.foot.center_m[0], m.foot.center_m[1], m.foot.center_m[2]);
      moment += static_cast<double>(m.foot.mass_kg) * frames[3].apply(fc);
      mass += static_cast<double>(m.foot.mass_kg);
    }
    const Vec3d cog = robot_cog_world<double>(m, trunk, q);
    EXPECT_LT((moment / mass - cog).norm(), 1e-8);
  }
}

TEST(Cog, LegMassPointsSitOnJointsAndLinkMidpoints) {
  const RobotModel& m = bluefoot_default_model();
  const double q[4] = {0, 0, -kPi / 2, 0};
  LegMassPointsT<double> lm;
  leg_mass_points_world<double>(m, kRearRight, TrunkPoseT<double>(), q, lm);
  LegPointsT<double> p;
  leg_fk_world<double>(m, kRearRight, TrunkPoseT<double>(), q, p);
  EXPECT_LT((lm.position_m[3] - p.joint_m[3]).norm(), 1e-15);
  EXPECT_LT((lm.position_m[7] - 0.5 * (p.joint_m[3] + p.foot_m)).norm(), 1e-15);
  EXPECT_LT((lm.position_m[8] - p.foot_m).norm(), 1e-15);
  EXPECT_NEAR(lm.mass_kg[0], 0.0546, 1e-7);
  EXPECT_NEAR(lm.mass_kg[4], 0.009, 1e-7);
  EXPECT_NEAR(lm.mass_kg[8], 0.009, 1e-7);
}

}  // namespace
}  // namespace bluefoot
