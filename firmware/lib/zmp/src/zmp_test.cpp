// The ZMP controller (eq. 5.10-5.13, errata 12-13): the static ZMP against the whole-robot COG
// of the kinematics library, the support polygon margin, the workspace force's directions, and
// the closed loop with the IK moving the ZMP onto its target.
#include "bluefoot/zmp/zmp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "bluefoot/kinematics/kinematics.h"
#include "bluefoot/zmp/zmp_model.h"

namespace bluefoot {
namespace zmp {
namespace {

using Vec3d = Vec3T<double>;

const RobotModel& robot() {
  return bluefoot_default_model();
}

TEST(Zmp, StaticZmpIsTheGroundProjectionOfTheWholeCog) {
  // Eq. 5.12 as resolved (errata 12) equals the vertical projection of eq. 5.11's COG for any
  // support weights: an identity (docs/gait.md), checked over random poses in double (1e-12 m)
  // and float (2e-6 m: float32 sums of ~30 point masses at ~0.2 m).
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0), w01(0.0, 1.0);
  for (int n = 0; n < 300; ++n) {
    TrunkPoseT<double> trunk;
    trunk.position_m = Vec3d(0.1 * u(rng), 0.1 * u(rng), 0.13 + 0.02 * u(rng));
    trunk.rpy_rad = Vec3d(0.2 * u(rng), 0.2 * u(rng), 3.0 * u(rng));
    double q[kJointCount], w[kLegs];
    float qf[kJointCount], wf[kLegs];
    for (int k = 0; k < kJointCount; ++k) {
      q[k] = u(rng);
      qf[k] = static_cast<float>(q[k]);
    }
    for (int i = 0; i < kLegs; ++i) {
      w[i] = n % 3 == 0 ? (i % 2 == 0 ? 1.0 : 0.0) : w01(rng);
      wf[i] = static_cast<float>(w[i]);
    }
    const Vec3d g(0, 0, -1);
    const Vec3d plane(0.0, 0.0, -0.02);
    Vec3d cog_out;
    const Vec3d p = zmp_static<double>(robot(), trunk, q, w, g, plane, Vec3d(0, 0, 1), &cog_out);
    const Vec3d cog = robot_cog_world<double>(robot(), trunk, q);
    EXPECT_NEAR(p(0), cog(0), 1e-12);
    EXPECT_NEAR(p(1), cog(1), 1e-12);
    EXPECT_NEAR(p(2), -0.02, 1e-12);
    EXPECT_LT((cog_out - cog).norm(), 1e-12);
    TrunkPose tf;
    tf.position_m = trunk.position_m.cast<float>();
    tf.rpy_rad = trunk.rpy_rad.cast<float>();
    const Vec3f pf = zmp_static<float>(robot(), tf, qf, wf, Vec3f(0, 0, -1), Vec3f(0, 0, -0.02f),
                                       Vec3f(0, 0, 1));
    EXPECT_LT((pf.cast<double>() - p).norm(), 2e-6);
  }
}

TEST(Zmp, SwingLegsMoveTheZmpTowardThem) {
  // The thesis's point (5.4): a leg in the air shifts the ZMP toward itself, by its mass times
  // its offset over the total mass. Lift FL forward-outward: the ZMP moves toward +x +y.
  TrunkPoseT<double> trunk;
  trunk.position_m = Vec3d(0, 0, 0.13);
  double q[kJointCount];
  for (int k = 0; k < kJointCount; ++k) {
    q[k] = static_cast<double>(robot().standing_q_rad[k % kJointsPerLeg]);
  }
  const double w[kLegs] = {0.0, 1.0, 1.0, 1.0};
  const Vec3d base =
      zmp_static<double>(robot(), trunk, q, w, Vec3d(0, 0, -1), Vec3d::Zero(), Vec3d(0, 0, 1));
  q[1] = 0.5;  // FL lateral hip up: the leg reaches out horizontally
  const Vec3d lifted =
      zmp_static<double>(robot(), trunk, q, w, Vec3d(0, 0, -1), Vec3d::Zero(), Vec3d(0, 0, 1));
  // 0.6 mm: the leg's shank and foot (0.09 kg of the 1.93 kg) swing ~14 mm outward.
  EXPECT_GT(lifted(0), base(0) + 3e-4);
  EXPECT_GT(lifted(1), base(1) + 3e-4);
}

TEST(Zmp, TiltedGravityProjectsAlongGravity) {
  TrunkPoseT<double> trunk;
  trunk.position_m = Vec3d(0.01, 0.02, 0.13);
  double q[kJointCount] = {};
  const double w[kLegs] = {1, 1, 1, 1};
  const Vec3d g = Vec3d(0.17, -0.05, -1.0).normalized();
  Vec3d cog;
  const Vec3d p =
      zmp_static<double>(robot(), trunk, q, w, g, Vec3d(0, 0, -0.1), Vec3d(0, 0, 1), &cog);
  EXPECT_NEAR(p(2), -0.1, 1e-12);
  EXPECT_LT((p - cog).cross(g).norm(), 1e-12);  // on the line through the COG along g
}

TEST(Zmp, SupportMargin) {
  const Vec3d feet[kLegs] = {Vec3d(0.1, 0.1, 0), Vec3d(-0.1, 0.1, 0), Vec3d(-0.1, -0.1, 0),
                             Vec3d(0.1, -0.1, 0)};
  const double all[kLegs] = {1, 1, 1, 1};
  int used = 0;
  EXPECT_NEAR(zmp_support_margin<double>(feet, all, 0.5, Vec3d(0, 0, 0), &used), 0.1, 1e-12);
  EXPECT_EQ(used, 4);
  EXPECT_NEAR(zmp_support_margin<double>(feet, all, 0.5, Vec3d(0.05, 0, 0)), 0.05, 1e-12);
  EXPECT_NEAR(zmp_support_margin<double>(feet, all, 0.5, Vec3d(0.13, 0, 0)), -0.03, 1e-12);
  // Walk: FR swinging, triangle FL RL RR; the centre is on its hypotenuse FL-RR.
  const double three[kLegs] = {1, 1, 1, 0};
  EXPECT_NEAR(zmp_support_margin<double>(feet, three, 0.5, Vec3d(0, 0, 0), &used), 0.0, 1e-12);
  EXPECT_EQ(used, 3);
  EXPECT_GT(zmp_support_margin<double>(feet, three, 0.5, Vec3d(-0.03, 0.03, 0)), 0.0);
  EXPECT_LT(zmp_support_margin<double>(feet, three, 0.5, Vec3d(0.03, -0.03, 0)), 0.0);
  // Trot: the diagonal FL-RR; on it the margin is 0, off it minus the distance.
  const double two[kLegs] = {1, 0, 1, 0};
  EXPECT_NEAR(zmp_support_margin<double>(feet, two, 0.5, Vec3d(0.02, 0.02, 0)), 0.0, 1e-12);
  EXPECT_NEAR(zmp_support_margin<double>(feet, two, 0.5, Vec3d(0.02, -0.02, 0)),
              -0.02 * std::sqrt(2.0), 1e-12);
  const double none[kLegs] = {0, 0, 0, 0};
  EXPECT_LT(zmp_support_margin<double>(feet, none, 0.5, Vec3d(0, 0, 0), &used), 0.0);
  EXPECT_EQ(used, 0);
}

TEST(Zmp, ReachForceDirections) {
  // Errata 13: pulled toward a foot that is too far, pushed away from one too close, ~0 inside.
  const ZmpModelT<double> m = zmp_model_cast<double>(zmp_default_model());
  TrunkPoseT<double> trunk;
  trunk.position_m = Vec3d(0, 0, 0.13);
  Vec3d feet[kLegs];
  const double mid = 0.5 * (m.reach_min_m + m.reach_max_m);
  auto place = [&](int i, double r) {
    const Vec3d hip = hip_transform<double>(robot(), i, trunk).position_m;
    const double s = static_cast<double>(robot().leg_angle_rad[i]);
    feet[i] = Vec3d(hip(0) + r * std::cos(s), hip(1) + r * std::sin(s), 0.0);
  };
  for (int i = 0; i < kLegs; ++i) {
    place(i, mid);
  }
  double f[2];
  zmp_reach_force<double>(m, robot(), trunk, feet, f);
  EXPECT_LT(std::hypot(f[0], f[1]), 1e-6);  // symmetric and e^-8.5 each
  place(0, m.reach_max_m + 0.01);           // FL (+x +y) too far: pulled toward it
  zmp_reach_force<double>(m, robot(), trunk, feet, f);
  EXPECT_GT(f[0], 1.0);
  EXPECT_GT(f[1], 1.0);
  place(0, m.reach_min_m - 0.01);  // too close: pushed away from it
  zmp_reach_force<double>(m, robot(), trunk, feet, f);
  EXPECT_LT(f[0], -1.0);
  EXPECT_LT(f[1], -1.0);
}

// Closed loop: feet fixed in W, the trunk placed at virtual body + offset, joints from the IK,
// the ZMP controller moving the offset. Returns the final output.
ZmpOutput settle(const float weights[kLegs], const Vec3f& start_offset, float seconds, ZmpState& s,
                 float* worst_offset = nullptr) {
  const ZmpModel m = zmp_default_model();
  const RobotModel& r = robot();
  Vec3f feet[kLegs];
  for (int i = 0; i < kLegs; ++i) {
    const float rad = r.hip_offset_m + 0.13f;
    feet[i] = Vec3f(rad * std::cos(r.leg_angle_rad[i]), rad * std::sin(r.leg_angle_rad[i]), 0.0f);
  }
  zmp_reset(s);
  s.offset_m[0] = start_offset(0);
  s.offset_m[1] = start_offset(1);
  ZmpOutput o{};
  const int n = static_cast<int>(seconds / 0.01f);
  for (int k = 0; k < n; ++k) {
    ZmpInput in;
    in.trunk.position_m = Vec3f(s.offset_m[0], s.offset_m[1], 0.13f);
    const float gamma[kLegs] = {r.gait.ankle_gamma_rad, r.gait.ankle_gamma_rad,
                                r.gait.ankle_gamma_rad, r.gait.ankle_gamma_rad};
    IkResult ik[kLegs];
    EXPECT_EQ(robot_ik_world<float>(r, in.trunk, feet, gamma, in.q_rad, ik), kIkOk);
    for (int i = 0; i < kLegs; ++i) {
      in.foot_m[i] = feet[i];
      in.support_weight[i] = weights[i];
    }
    zmp_update(m, r, s, in, 0.01f, o);
    if (worst_offset != nullptr) {
      *worst_offset = std::max(*worst_offset, std::hypot(s.offset_m[0], s.offset_m[1]));
    }
  }
  return o;
}

TEST(Zmp, ClosedLoopPutsTheZmpOnTheSupportCentre) {
  ZmpState s;
  const float all[kLegs] = {1, 1, 1, 1};
  const ZmpOutput o = settle(all, Vec3f(0.03f, -0.02f, 0.0f), 4.0f, s);
  // Critically damped at omega_n = 5 rad/s (scaled by the trunk's share of the mass, ~0.8):
  // after 4 s the ZMP is within 0.5 mm of the centre.
  EXPECT_NEAR(o.zmp_m(0), o.target_m(0), 5e-4f);
  EXPECT_NEAR(o.zmp_m(1), o.target_m(1), 5e-4f);
  EXPECT_EQ(o.support_feet, 4);
  EXPECT_GT(o.support_margin_m, 0.1f);
}

TEST(Zmp, WalkSupportTriangleGetsTheZmpInside) {
  // FR lifted (weight 0, its joints still on the ground here): the target is the centroid of
  // the triangle FL RL RR, 74 mm from the centre; the trunk moves toward it until its offset
  // nears max_offset_m (0.04 m), which puts the ZMP ~29 mm inside the triangle.
  ZmpState s;
  const float three[kLegs] = {1, 1, 1, 0};
  float worst = 0.0f;
  const ZmpOutput o = settle(three, Vec3f::Zero(), 4.0f, s, &worst);
  EXPECT_GT(o.support_margin_m, 0.025f);
  // Near the bound; the workspace force of the far feet holds it a little inside (39 mm).
  EXPECT_GT(std::hypot(o.offset_m[0], o.offset_m[1]), 0.03f);
  EXPECT_LT(o.zmp_m(0), 0.0f);
  EXPECT_GT(o.zmp_m(1), 0.0f);
  EXPECT_LE(worst, zmp_default_model().max_offset_m + 1e-6f);
}

TEST(Zmp, OffsetIsBounded) {
  const ZmpModel m = zmp_default_model();
  ZmpState s;
  zmp_reset(s);
  ZmpInput in;
  in.trunk.position_m = Vec3f(0, 0, 0.13f);
  in.target_valid = true;
  in.target_m = Vec3f(5.0f, 0.0f, 0.0f);  // far away
  for (int i = 0; i < kLegs; ++i) {
    in.foot_m[i] = Vec3f(0.2f * std::cos(robot().leg_angle_rad[i]),
                         0.2f * std::sin(robot().leg_angle_rad[i]), 0.0f);
  }
  ZmpOutput o;
  for (int k = 0; k < 500; ++k) {
    zmp_update(m, robot(), s, in, 0.01f, o);
    ASSERT_LE(std::hypot(o.offset_m[0], o.offset_m[1]), m.max_offset_m + 1e-6f);
  }
  EXPECT_NEAR(o.offset_m[0], m.max_offset_m, 1e-6f);
}

TEST(Zmp, BadInputsHoldTheOffset) {
  const ZmpModel m = zmp_default_model();
  ZmpState s;
  zmp_reset(s);
  s.offset_m[0] = 0.01f;
  ZmpInput in;
  in.trunk.position_m = Vec3f(0, 0, 0.13f);
  in.q_rad[5] = std::numeric_limits<float>::quiet_NaN();
  ZmpOutput o;
  zmp_update(m, robot(), s, in, 0.01f, o);
  in.q_rad[5] = 0.0f;
  in.foot_m[2](1) = std::numeric_limits<float>::infinity();
  zmp_update(m, robot(), s, in, 0.01f, o);
  in.foot_m[2](1) = 0.0f;
  zmp_update(m, robot(), s, in, -0.01f, o);
  EXPECT_EQ(s.rejected_inputs, 3u);
  EXPECT_EQ(o.offset_m[0], 0.01f);
  EXPECT_EQ(s.offset_m[0], 0.01f);
}

}  // namespace
}  // namespace zmp
}  // namespace bluefoot
