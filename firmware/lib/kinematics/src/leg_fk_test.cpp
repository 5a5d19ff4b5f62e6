// FK (eq. 4.1-4.9) against hand computations and against an independent product of the
// Denavit-Hartenberg matrices of Table 9. The hand-computed configurations are listed in
// docs/robot_model.md ("FK check configurations").
#include "bluefoot/kinematics/leg_fk.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

namespace bluefoot {
namespace {

constexpr double kPi = 3.14159265358979323846;
// The model's a = 0.065f, seen in double.
const double kA = static_cast<double>(0.065f);
const double kHip = static_cast<double>(0.09215f) / std::sqrt(2.0);  // |x| = |y| of each hip

void expect_vec(const Vec3T<double>& got, double x, double y, double z, double tol = 1e-7) {
  EXPECT_NEAR(got(0), x, tol);
  EXPECT_NEAR(got(1), y, tol);
  EXPECT_NEAR(got(2), z, tol);
}

TEST(LegFk, StretchedLegLiesAlongTheHipX) {
  const double q[4] = {0, 0, 0, 0};
  LegPointsT<double> p;
  leg_fk_hip<double>(bluefoot_default_model(), q, p);
  expect_vec(p.joint_m[0], 0, 0, 0);
  expect_vec(p.joint_m[1], 0.065, 0, 0);
  expect_vec(p.joint_m[2], 0.130, 0, 0);
  expect_vec(p.joint_m[3], 0.195, 0, 0);
  expect_vec(p.foot_m, 0.260, 0, 0);
}

TEST(LegFk, StandingPose) {
  const double q[4] = {0, 0, -kPi / 2, 0};
  LegPointsT<double> p;
  leg_fk_hip<double>(bluefoot_default_model(), q, p);
  expect_vec(p.joint_m[2], 0.130, 0, 0);
  expect_vec(p.joint_m[3], 0.130, 0, -0.065);
  expect_vec(p.foot_m, 0.130, 0, -0.130);
}

TEST(LegFk, YawedAndRaised) {
  // q1 = 90 deg turns the leg plane onto +y; q2 = 90 deg points the rest straight up.
  const double q[4] = {kPi / 2, kPi / 2, 0, 0};
  LegPointsT<double> p;
  leg_fk_hip<double>(bluefoot_default_model(), q, p);
  expect_vec(p.joint_m[1], 0, 0.065, 0);
  expect_vec(p.joint_m[2], 0, 0.065, 0.065);
  expect_vec(p.foot_m, 0, 0.065, 0.195);
}

TEST(LegFk, GeneralConfiguration) {
  // q = (-45, 30, -90, 60) deg: q2+q3 = -60, q2+q3+q4 = 0.
  // r = a (1 + cos 30 + cos(-60) + 1) = 3.3660254 a, z = a (sin 30 + sin(-60)) = -0.3660254 a.
  const double q[4] = {-kPi / 4, kPi / 6, -kPi / 2, kPi / 3};
  const Vec3T<double> p = leg_foot_hip<double>(bluefoot_default_model(), q);
  const double r = 3.3660254037844 * kA;
  expect_vec(p, r / std::sqrt(2.0), -r / std::sqrt(2.0), -0.3660254037844 * kA);
}

TEST(LegFk, WorldFrameLegPlacement) {
  const RobotModel& m = bluefoot_default_model();
  const double q0[4] = {0, 0, 0, 0};
  TrunkPoseT<double> trunk;
  LegPointsT<double> p;
  // Stretched legs point along sigma_i: FL (+,+), RL (-,+), RR (-,-), FR (+,-) (errata 2).
  const double sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
  const double reach = kHip + 4 * kA / std::sqrt(2.0);
  for (int i = 0; i < kLegCount; ++i) {
    leg_fk_world<double>(m, i, trunk, q0, p);
    expect_vec(p.joint_m[0], sx[i] * kHip, sy[i] * kHip, 0);
    expect_vec(p.foot_m, sx[i] * reach, sy[i] * reach, 0);
  }
  // Yaw +90 deg turns the front-left leg to the rear-left corner.
  trunk.rpy_rad = Vec3T<double>(0, 0, kPi / 2);
  leg_fk_world<double>(m, kFrontLeft, trunk, q0, p);
  expect_vec(p.foot_m, -reach, reach, 0);
  // Standing front-left leg, trunk rolled +90 deg (left side up) and moved to (1, 2, 3):
  // body offset (0.157084, 0.157084, -0.13) -> Rx(90) -> (0.157084, 0.13, 0.157084).
  trunk.rpy_rad = Vec3T<double>(kPi / 2, 0, 0);
  trunk.position_m = Vec3T<double>(1, 2, 3);
  const double qs[4] = {0, 0, -kPi / 2, 0};
  leg_fk_world<double>(m, kFrontLeft, trunk, qs, p);
  const double h = kHip + 2 * kA / std::sqrt(2.0);
  expect_vec(p.foot_m, 1 + h, 2 + 2 * kA, 3 + h);
  // Pitch +90 deg (nose down): body +x goes to world -z.
  trunk.rpy_rad = Vec3T<double>(0, kPi / 2, 0);
  trunk.position_m.setZero();
  leg_fk_world<double>(m, kFrontRight, trunk, q0, p);
  expect_vec(p.foot_m, 0, -reach, -reach);
}

// Independent FK: 4x4 DH matrices of Table 9 multiplied out, trunk attitude from Eigen's
// AngleAxis (eq. 4.1, 4.7-4.9).
Eigen::Matrix4d dh_matrix(const DhRow& row, double q) {
  const double t = static_cast<double>(row.theta_offset_rad) + q;
  // Table 9's twists are multiples of pi/2, stored as float: use the exact value.
  const double al = std::round(static_cast<double>(row.alpha_rad) / (kPi / 2)) * (kPi / 2);
  Eigen::Matrix4d h;
  h << std::cos(t), -std::sin(t) * std::cos(al), std::sin(t) * std::sin(al),
      static_cast<double>(row.a_m) * std::cos(t),  //
      std::sin(t), std::cos(t) * std::cos(al), -std::cos(t) * std::sin(al),
      static_cast<double>(row.a_m) * std::sin(t),  //
      0, std::sin(al), std::cos(al), static_cast<double>(row.d_m), 0, 0, 0, 1;
  return h;
}

TEST(LegFk, MatchesTheDhMatrixProductEverywhere) {
  const RobotModel& m = bluefoot_default_model();
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> ang(-kPi, kPi), pos(-1.0, 1.0);
  for (int n = 0; n < 2000; ++n) {
    const int leg = n % kLegCount;
    TrunkPoseT<double> trunk;
    trunk.position_m = Vec3T<double>(pos(rng), pos(rng), pos(rng));
    trunk.rpy_rad = Vec3T<double>(ang(rng), 0.5 * ang(rng), ang(rng));
    const double q[4] = {ang(rng), ang(rng), ang(rng), ang(rng)};
    Eigen::Matrix3d rb = (Eigen::AngleAxisd(trunk.rpy_rad(2), Eigen::Vector3d::UnitZ()) *
                          Eigen::AngleAxisd(trunk.rpy_rad(1), Eigen::Vector3d::UnitY()) *
                          Eigen::AngleAxisd(trunk.rpy_rad(0), Eigen::Vector3d::UnitX()))
                             .toRotationMatrix();
    const double sigma = static_cast<double>(m.leg_angle_rad[leg]);
    Eigen::Matrix4d h = Eigen::Matrix4d::Identity();
    h.topLeftCorner<3, 3>() = rb * Eigen::AngleAxisd(sigma, Eigen::Vector3d::UnitZ());
    h.topRightCorner<3, 1>() =
        trunk.position_m + rb * (static_cast<double>(m.hip_offset_m) *
                                 Eigen::Vector3d(std::cos(sigma), std::sin(sigma), 0));
    LegPointsT<double> p;
    leg_fk_world<double>(m, leg, trunk, q, p);
    for (int j = 0; j < kJointsPerLeg; ++j) {
      EXPECT_LT((h.topRightCorner<3, 1>() - p.joint_m[j]).norm(), 1e-12);
      h = h * dh_matrix(m.dh[j], q[j]);
    }
    EXPECT_LT((h.topRightCorner<3, 1>() - p.foot_m).norm(), 1e-12);
  }
}

TEST(LegFk, LinkFramesSitOnTheirJointsAndPointAlongTheLinks) {
  const RobotModel& m = bluefoot_default_model();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ang(-kPi, kPi);
  for (int n = 0; n < 200; ++n) {
    TrunkPoseT<double> trunk;
    trunk.rpy_rad = Vec3T<double>(ang(rng), 0.4 * ang(rng), ang(rng));
    const double q[4] = {ang(rng), ang(rng), ang(rng), ang(rng)};
    const int leg = n % kLegCount;
    PoseT<double> frames[4];
    leg_link_frames_world<double>(m, leg, trunk, q, frames);
    LegPointsT<double> p;
    leg_fk_world<double>(m, leg, trunk, q, p);
    const Vec3T<double> z_body = rotation_rpy<double>(trunk.rpy_rad).col(2);
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const Mat3T<double>& r = frames[j].rotation;
      EXPECT_LT((r.transpose() * r - Mat3T<double>::Identity()).norm(), 1e-12);
      EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
      EXPECT_LT((frames[j].position_m - p.joint_m[j]).norm(), 1e-12);
      const Vec3T<double>& next = j < 3 ? p.joint_m[j + 1] : p.foot_m;
      EXPECT_LT((frames[j].apply(Vec3T<double>(kA, 0, 0)) - next).norm(), 1e-12);
    }
    // Joint 1 turns about the body's z; joints 2-4 about one common horizontal axis.
    EXPECT_LT((frames[0].rotation.col(2) - z_body).norm(), 1e-12);
    EXPECT_NEAR(frames[1].rotation.col(2).dot(z_body), 0.0, 1e-12);
    EXPECT_LT((frames[2].rotation.col(2) - frames[1].rotation.col(2)).norm(), 1e-12);
    EXPECT_LT((frames[3].rotation.col(2) - frames[1].rotation.col(2)).norm(), 1e-12);
  }
}

TEST(LegFk, FloatAgreesWithDouble) {
  const RobotModel& m = bluefoot_default_model();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ang(-kPi, kPi);
  for (int n = 0; n < 1000; ++n) {
    const double qd[4] = {ang(rng), ang(rng), ang(rng), ang(rng)};
    const float qf[4] = {static_cast<float>(qd[0]), static_cast<float>(qd[1]),
                         static_cast<float>(qd[2]), static_cast<float>(qd[3])};
    const Vec3T<double> pd = leg_foot_hip<double>(m, qd);
    const Vec3f pf = leg_foot_hip<float>(m, qf);
    EXPECT_LT((pf.cast<double>() - pd).norm(), 2e-7);
  }
}

}  // namespace
}  // namespace bluefoot
