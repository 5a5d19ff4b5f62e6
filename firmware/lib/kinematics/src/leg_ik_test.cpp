// IK (eq. 4.10-4.11, errata 3) against the FK: seeded round trips over the workspace of every leg
// with varied trunk poses (float32 and double), then the unreachable, NaN and inf cases.
#include "bluefoot/kinematics/leg_ik.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

namespace bluefoot {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A random configuration on the IK branch: `margin` rad inside the joint limits, knee up
// (q3 <= -margin) and the foot outward of the hip-yaw axis (r >= 5 mm in the leg plane).
void random_branch_q(std::mt19937_64& rng, double margin, double q[4]) {
  const RobotModel& m = bluefoot_default_model();
  for (;;) {
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const double lo = static_cast<double>(m.joint_limit[j].min_rad) + margin;
      const double hi = j == 2 ? -margin : static_cast<double>(m.joint_limit[j].max_rad) - margin;
      q[j] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    const double r =
        0.065 * (1 + std::cos(q[1]) + std::cos(q[1] + q[2]) + std::cos(q[1] + q[2] + q[3]));
    if (r >= 0.005) {
      return;
    }
  }
}

TrunkPoseT<double> random_trunk(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pos(-1.0, 1.0), tilt(-0.6, 0.6), yaw(-kPi, kPi);
  TrunkPoseT<double> t;
  t.position_m = Vec3T<double>(pos(rng), pos(rng), 0.5 * (pos(rng) + 1.0));
  t.rpy_rad = Vec3T<double>(tilt(rng), tilt(rng), yaw(rng));
  return t;
}

// FK(IK(p)) = p for n random reachable targets; returns the largest error [m].
template <typename T>
double round_trip_max_error(int n, std::uint64_t seed, int* not_ok) {
  const RobotModel& m = bluefoot_default_model();
  std::mt19937_64 rng(seed);
  double worst = 0.0;
  *not_ok = 0;
  for (int k = 0; k < n; ++k) {
    const int leg = k % kLegCount;
    double q[4];
    random_branch_q(rng, 0.01, q);
    const TrunkPoseT<double> trunk = random_trunk(rng);
    LegPointsT<double> pts;
    leg_fk_world<double>(m, leg, trunk, q, pts);
    const double gamma = q[1] + q[2] + q[3];
    TrunkPoseT<T> trunk_t;
    trunk_t.position_m = trunk.position_m.cast<T>();
    trunk_t.rpy_rad = trunk.rpy_rad.cast<T>();
    const IkResultT<T> ik =
        leg_ik_world<T>(m, leg, trunk_t, pts.foot_m.cast<T>(), static_cast<T>(gamma));
    if (ik.status != kIkOk) {
      ++*not_ok;
    }
    LegPointsT<T> back;
    leg_fk_world<T>(m, leg, trunk_t, ik.q_rad, back);
    worst = std::fmax(worst, (back.foot_m.template cast<double>() - pts.foot_m).norm());
  }
  return worst;
}

TEST(LegIk, RoundTripFloat32) {
  int not_ok = 0;
  const double err = round_trip_max_error<float>(100000, 42, &not_ok);
  EXPECT_EQ(not_ok, 0);
  EXPECT_LT(err, 1e-5) << "largest FK(IK(p)) - p in float32";
  std::printf("largest round-trip error %.3g m\n", err);
}

TEST(LegIk, RoundTripDouble) {
  int not_ok = 0;
  const double err = round_trip_max_error<double>(100000, 43, &not_ok);
  EXPECT_EQ(not_ok, 0);
  EXPECT_LT(err, 1e-9) << "largest FK(IK(p)) - p in double";
  std::printf("largest round-trip error %.3g m\n", err);
}

TEST(LegIk, RecoversTheBranchAnglesAndGamma) {
  const RobotModel& m = bluefoot_default_model();
  std::mt19937_64 rng(5);
  for (int k = 0; k < 20000; ++k) {
    double q[4];
    random_branch_q(rng, 0.01, q);
    const Vec3T<double> p = leg_foot_hip<double>(m, q);
    const IkResultT<double> ik = leg_ik_hip<double>(m, p, q[1] + q[2] + q[3]);
    ASSERT_EQ(ik.status, kIkOk);
    for (int j = 0; j < kJointsPerLeg; ++j) {
      EXPECT_NEAR(ik.q_rad[j], q[j], 1e-7) << "joint " << j;
    }
    EXPECT_LT((ik.foot_m - p).norm(), 1e-12);
  }
}

TEST(LegIk, StandingPoseFromItsFootPoint) {
  const RobotModel& m = bluefoot_default_model();
  const IkResult ik = leg_ik_hip<float>(m, Vec3f(0.13f, 0.0f, -0.13f), -0.5f * 3.14159265f);
  EXPECT_EQ(ik.status, kIkOk);
  for (int j = 0; j < kJointsPerLeg; ++j) {
    EXPECT_NEAR(ik.q_rad[j], m.standing_q_rad[j], 1e-5);
  }
}

bool finite_in_limits(const IkResult& r) {
  const RobotModel& m = bluefoot_default_model();
  for (int j = 0; j < kJointsPerLeg; ++j) {
    if (!std::isfinite(r.q_rad[j]) || r.q_rad[j] < m.joint_limit[j].min_rad ||
        r.q_rad[j] > m.joint_limit[j].max_rad) {
      return false;
    }
  }
  return ik_detail::finite3<float>(r.foot_m);
}

TEST(LegIk, TooFarMovesOntoTheOuterEdgeOfTheSameRay) {
  const RobotModel& m = bluefoot_default_model();
  const float gamma = -0.5f * 3.14159265f;
  const IkResult r = leg_ik_hip<float>(m, Vec3f(0.5f, 0.0f, -0.3f), gamma);
  EXPECT_TRUE(r.status & kIkOutOfReach);
  EXPECT_FALSE(r.status & kIkInvalidInput);
  EXPECT_TRUE(finite_in_limits(r));
  // The ankle point sits at full reach from the lateral hip, on the ray toward the target's ankle.
  LegPoints p;
  leg_fk_hip<float>(m, r.q_rad, p);
  const Vec3f ankle_dir = Vec3f(0.5f - 0.065f, 0.0f, -0.3f + 0.065f).normalized();
  const Vec3f got = p.joint_m[3] - p.joint_m[1];
  EXPECT_NEAR(got.norm(), 0.13f, 1e-5f);
  EXPECT_NEAR(got.normalized().dot(ankle_dir), 1.0f, 1e-5f);
  EXPECT_NEAR(r.q_rad[1] + r.q_rad[2] + r.q_rad[3], gamma, 1e-5f);
}

TEST(LegIk, TooCloseMovesOntoTheInnerEdge) {
  const RobotModel& m = bluefoot_default_model();
  float d_min = 0, d_max = 0;
  leg_ankle_reach<float>(m, d_min, d_max);
  EXPECT_NEAR(d_min, 2 * 0.065f * std::sin(15.0f * 3.14159265f / 180.0f), 1e-6f);  // knee -150
  EXPECT_NEAR(d_max, 0.13f, 1e-7f);
  // Ankle target 5 mm from the lateral hip, and exactly on it.
  for (float off : {0.005f, 0.0f}) {
    const IkResult r = leg_ik_hip<float>(m, Vec3f(0.065f + off, 0.0f, -0.065f), -1.5707963f);
    EXPECT_TRUE(r.status & kIkOutOfReach);
    EXPECT_TRUE(finite_in_limits(r));
    LegPoints p;
    leg_fk_hip<float>(m, r.q_rad, p);
    EXPECT_NEAR((p.joint_m[3] - p.joint_m[1]).norm(), d_min, 1e-5f);
  }
}

TEST(LegIk, JointLimitsAreClampedAndFlagged) {
  const RobotModel& m = bluefoot_default_model();
  // Foot sideways at 80 deg of yaw (limit 60), and a gamma the ankle cannot make.
  const IkResult a = leg_ik_hip<float>(m, Vec3f(0.03f, 0.17f, -0.1f), -1.5707963f);
  EXPECT_TRUE(a.status & kIkJointLimit);
  EXPECT_NEAR(a.q_rad[0], m.joint_limit[0].max_rad, 1e-6f);
  EXPECT_TRUE(finite_in_limits(a));
  const IkResult b = leg_ik_hip<float>(m, Vec3f(0.15f, 0.0f, -0.1f), 2.8f);
  EXPECT_TRUE(b.status & kIkJointLimit);
  EXPECT_TRUE(finite_in_limits(b));
}

TEST(LegIk, NanAndInfGiveTheStandingPose) {
  const RobotModel& m = bluefoot_default_model();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const float bad[] = {nan, inf, -inf};
  for (float v : bad) {
    for (int k = 0; k < 4; ++k) {
      Vec3f p(0.13f, 0.0f, -0.13f);
      float gamma = -1.5f;
      if (k < 3) {
        p(k) = v;
      } else {
        gamma = v;
      }
      const IkResult r = leg_ik_hip<float>(m, p, gamma);
      EXPECT_EQ(r.status, kIkInvalidInput);
      EXPECT_TRUE(finite_in_limits(r));
      for (int j = 0; j < kJointsPerLeg; ++j) {
        EXPECT_EQ(r.q_rad[j], m.standing_q_rad[j]);
      }
      // World version, bad target or bad trunk.
      TrunkPose trunk;
      const IkResult w = leg_ik_world<float>(m, 1, trunk, p, gamma);
      EXPECT_EQ(w.status, kIkInvalidInput);
      EXPECT_TRUE(finite_in_limits(w));
      TrunkPose bad_trunk;
      (k < 3 ? bad_trunk.position_m : bad_trunk.rpy_rad)(k % 3) = v;
      const IkResult t = leg_ik_world<float>(m, 2, bad_trunk, Vec3f(0.2f, 0.2f, -0.13f), -1.5f);
      EXPECT_EQ(t.status, kIkInvalidInput);
      EXPECT_TRUE(finite_in_limits(t));
    }
  }
}

TEST(LegIk, HugeFiniteInputsStayFinite) {
  const RobotModel& m = bluefoot_default_model();
  const float big = std::numeric_limits<float>::max();
  const float values[] = {big, -big, 1e30f, -1e20f, 1e-38f};
  for (float v : values) {
    const IkResult r = leg_ik_hip<float>(m, Vec3f(v, v, -v), v);
    EXPECT_TRUE(finite_in_limits(r)) << v;
    TrunkPose trunk;
    trunk.position_m = Vec3f(-v, v, v);
    const IkResult w = leg_ik_world<float>(m, 3, trunk, Vec3f(v, -v, v), -1.5f);
    EXPECT_TRUE(finite_in_limits(w)) << v;
    EXPECT_FALSE(w.status & kIkInvalidInput);
  }
}

// Largest joint-angle step along a straight path of n steps from a to b (hip frame).
double max_step(const Vec3f& a, const Vec3f& b, float gamma, int n) {
  const RobotModel& m = bluefoot_default_model();
  IkResult prev = leg_ik_hip<float>(m, a, gamma);
  double worst = 0.0;
  for (int k = 1; k <= n; ++k) {
    const float s = static_cast<float>(k) / static_cast<float>(n);
    const IkResult cur = leg_ik_hip<float>(m, a + s * (b - a), gamma);
    for (int j = 0; j < kJointsPerLeg; ++j) {
      worst = std::fmax(worst, std::fabs(static_cast<double>(cur.q_rad[j] - prev.q_rad[j])));
    }
    prev = cur;
  }
  return worst;
}

TEST(LegIk, FallbackIsContinuousAcrossTheWorkspaceEdges) {
  // Paths that run from inside the workspace through its outer edge, its inner edge, the hip-yaw
  // limit and the ankle limit. A jump would stay the same size when the step shrinks; for a
  // continuous map the largest step shrinks with it.
  struct Path {
    Vec3f a, b;
    float gamma;
  };
  const Path paths[] = {
      {Vec3f(0.12f, 0.0f, -0.10f), Vec3f(0.60f, 0.10f, -0.40f), -1.5707963f},    // outer edge
      {Vec3f(0.15f, 0.02f, -0.05f), Vec3f(0.066f, 0.0f, 0.07f), -1.5707963f},    // inner edge
      {Vec3f(0.15f, -0.05f, -0.10f), Vec3f(0.02f, 0.20f, -0.10f), -1.5707963f},  // yaw limit
      {Vec3f(0.20f, 0.0f, -0.20f), Vec3f(0.20f, 0.0f, 0.25f), -1.0f},  // ankle, lateral hip limits
  };
  for (const Path& p : paths) {
    const double coarse = max_step(p.a, p.b, p.gamma, 2000);
    const double fine = max_step(p.a, p.b, p.gamma, 32000);
    std::printf("path: largest step %.4g rad (2000 steps), %.4g rad (32000 steps)\n", coarse, fine);
    EXPECT_LT(coarse, 0.2);
    EXPECT_LT(fine, 0.5 * coarse) << "coarse " << coarse << " fine " << fine;
  }
}

}  // namespace
}  // namespace bluefoot
