// Velocity kinematics (eq. 4.12-4.14, errata 4): the Jacobian against central differences of the
// FK, the hip-frame foot velocity against differences of a moving trunk and leg, and the damped
// least-squares joint velocities.
#include "bluefoot/kinematics/leg_velocity.h"
#include "bluefoot/kinematics/leg_ik.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>

#include <cmath>
#include <limits>
#include <random>

namespace bluefoot {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Vec3d = Vec3T<double>;
using Mat3d = Mat3T<double>;

Vec3d vee(const Mat3d& s) {
  return Vec3d(s(2, 1), s(0, 2), s(1, 0));
}

// Orientation of link 4 (the foot) relative to the hip frame.
Mat3d foot_rotation_hip(const RobotModel& m, const double q[4]) {
  PoseT<double> frames[4];
  leg_link_frames_world<double>(m, 0, TrunkPoseT<double>(), q, frames);
  return hip_transform<double>(m, 0, TrunkPoseT<double>()).rotation.transpose() *
         frames[3].rotation;
}

TEST(LegVelocity, JacobianMatchesCentralDifferencesOfTheFk) {
  const RobotModel& m = bluefoot_default_model();
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> ang(-kPi, kPi);
  const double h = 1e-6;
  for (int n = 0; n < 500; ++n) {
    const double q[4] = {ang(rng), ang(rng), ang(rng), ang(rng)};
    const LegJacobianT<double> jac = leg_jacobian_hip<double>(m, q);
    const Mat3d r0 = foot_rotation_hip(m, q);
    for (int k = 0; k < kJointsPerLeg; ++k) {
      double qp[4] = {q[0], q[1], q[2], q[3]}, qm[4] = {q[0], q[1], q[2], q[3]};
      qp[k] += h;
      qm[k] -= h;
      const Vec3d dp = (leg_foot_hip<double>(m, qp) - leg_foot_hip<double>(m, qm)) / (2 * h);
      const Vec3d w =
          vee((foot_rotation_hip(m, qp) - foot_rotation_hip(m, qm)) / (2 * h) * r0.transpose());
      EXPECT_LT((jac.col(k).head<3>() - dp).norm(), 1e-8) << "joint " << k;
      EXPECT_LT((jac.col(k).tail<3>() - w).norm(), 1e-8) << "joint " << k;
    }
    // Float32 Jacobian agrees with the double one.
    const float qf[4] = {static_cast<float>(q[0]), static_cast<float>(q[1]),
                         static_cast<float>(q[2]), static_cast<float>(q[3])};
    EXPECT_LT((leg_jacobian_hip<float>(m, qf).cast<double>() - jac).norm(), 1e-6);
  }
}

TEST(LegVelocity, JacobianHasRankFourAwayFromSingularities) {
  const RobotModel& m = bluefoot_default_model();
  const double q[4] = {0.2, 0.3, -1.2, 0.4};
  const Eigen::JacobiSVD<LegJacobianT<double>> svd(leg_jacobian_hip<double>(m, q));
  EXPECT_GT(svd.singularValues()(3), 1e-3);
  // Stretched leg: joints 2-4 all move the foot vertically, rank drops to 3.
  const double q0[4] = {0, 0, 0, 0};
  const Eigen::JacobiSVD<LegJacobianT<double>> s0(leg_jacobian_hip<double>(m, q0));
  EXPECT_LT(s0.singularValues()(3), 1e-12);
}

// Trunk and leg moving together: p_b(t), theta_b(t), q(t) linear in t.
struct Motion {
  TrunkPoseT<double> trunk0;
  Vec3d v_b, rpy_rate;
  double q0[4], qd[4];
  TrunkPoseT<double> trunk(double t) const {
    TrunkPoseT<double> tr;
    tr.position_m = trunk0.position_m + t * v_b;
    tr.rpy_rad = trunk0.rpy_rad + t * rpy_rate;
    return tr;
  }
  void q(double t, double out[4]) const {
    for (int j = 0; j < 4; ++j) {
      out[j] = q0[j] + t * qd[j];
    }
  }
};

TEST(LegVelocity, FootVelocityInTheHipFrameEq412To414) {
  const RobotModel& m = bluefoot_default_model();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double h = 1e-6;
  for (int n = 0; n < 400; ++n) {
    const int leg = n % kLegCount;
    Motion mo;
    mo.trunk0.position_m = Vec3d(u(rng), u(rng), u(rng));
    mo.trunk0.rpy_rad = Vec3d(0.5 * u(rng), 0.5 * u(rng), 3 * u(rng));
    mo.v_b = Vec3d(u(rng), u(rng), u(rng));
    mo.rpy_rate = Vec3d(2 * u(rng), 2 * u(rng), 2 * u(rng));
    for (int j = 0; j < 4; ++j) {
      mo.q0[j] = u(rng);
      mo.qd[j] = 3 * u(rng);
    }
    // World-frame quantities by central differences.
    double qp[4], qm[4], q0[4];
    mo.q(h, qp);
    mo.q(-h, qm);
    mo.q(0, q0);
    LegPointsT<double> pp, pm, p0;
    leg_fk_world<double>(m, leg, mo.trunk(h), qp, pp);
    leg_fk_world<double>(m, leg, mo.trunk(-h), qm, pm);
    leg_fk_world<double>(m, leg, mo.trunk(0), q0, p0);
    const Vec3d v_foot = (pp.foot_m - pm.foot_m) / (2 * h);
    const Mat3d rb = rotation_rpy<double>(mo.trunk(0).rpy_rad);
    TrunkTwistT<double> tw;
    tw.velocity_mps = mo.v_b;
    tw.angular_rate_radps = vee(
        (rotation_rpy<double>(mo.trunk(h).rpy_rad) - rotation_rpy<double>(mo.trunk(-h).rpy_rad)) /
        (2 * h) * rb.transpose());
    PoseT<double> fp[4], fm[4], f0[4];
    leg_link_frames_world<double>(m, leg, mo.trunk(h), qp, fp);
    leg_link_frames_world<double>(m, leg, mo.trunk(-h), qm, fm);
    leg_link_frames_world<double>(m, leg, mo.trunk(0), q0, f0);
    const Vec3d w_foot =
        vee((fp[3].rotation - fm[3].rotation) / (2 * h) * f0[3].rotation.transpose());
    // Relative motion in the hip frame must be J q_dot.
    const Eigen::Matrix<double, 4, 1> qdot(mo.qd[0], mo.qd[1], mo.qd[2], mo.qd[3]);
    const Vec6T<double> x_dot = leg_jacobian_hip<double>(m, q0) * qdot;
    const Vec3d v_hip = foot_velocity_hip<double>(m, leg, mo.trunk(0), tw, p0.foot_m, v_foot);
    const Vec3d w_hip = foot_angular_velocity_hip<double>(m, leg, mo.trunk(0), tw, w_foot);
    EXPECT_LT((v_hip - x_dot.head<3>()).norm(), 1e-7);
    EXPECT_LT((w_hip - x_dot.tail<3>()).norm(), 1e-7);
  }
}

TEST(LegVelocity, DampedLeastSquaresRecoversConsistentVelocities) {
  const RobotModel& m = bluefoot_default_model();
  const double q[4] = {0.2, 0.3, -1.2, 0.4};
  const LegJacobianT<double> jac = leg_jacobian_hip<double>(m, q);
  const Vec4T<double> qdot_true(0.5, -1.0, 2.0, 0.3);
  const Vec6T<double> x_dot = jac * qdot_true;
  Vec4T<double> qdot;
  EXPECT_EQ(joint_velocities_dls<double>(jac, x_dot, Vec6T<double>::Ones(), 1e-6, qdot), kIkOk);
  EXPECT_LT((qdot - qdot_true).norm(), 1e-6);
  // Translation-only task: the foot velocity is met, the angular rows are ignored.
  Vec6T<double> w;
  w << 1, 1, 1, 0, 0, 0;
  Vec6T<double> x_lin = x_dot;
  x_lin.tail<3>() << 5, -7, 9;
  EXPECT_EQ(joint_velocities_dls<double>(jac, x_lin, w, 1e-6, qdot), kIkOk);
  EXPECT_LT((jac.topRows<3>() * qdot - x_dot.head<3>()).norm(), 1e-6);
}

TEST(LegVelocity, DampedLeastSquaresIsBoundedAtTheSingularity) {
  const RobotModel& m = bluefoot_default_model();
  const float q0[4] = {0, 0, 0, 0};  // stretched: no radial foot velocity possible
  const LegJacobian jac = leg_jacobian_hip<float>(m, q0);
  Vec6T<float> x_dot;
  x_dot << 1, 0, 0, 0, 0, 0;
  for (float lambda : {0.1f, 0.01f, 0.001f}) {
    Vec4T<float> qdot;
    EXPECT_EQ(joint_velocities_dls<float>(jac, x_dot, Vec6T<float>::Ones(), lambda, qdot), kIkOk);
    EXPECT_TRUE(qdot.allFinite());
    // || (J^T J + l^2 I)^-1 J^T || <= 1 / (2 l).
    EXPECT_LE(qdot.norm(), 1.0f / (2.0f * lambda) * 1.0001f);
  }
}

TEST(LegVelocity, DampedLeastSquaresRejectsBadInput) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const float q[4] = {0.2f, 0.3f, -1.2f, 0.4f};
  const LegJacobian jac = leg_jacobian_hip<float>(bluefoot_default_model(), q);
  Vec4T<float> qdot;
  Vec6T<float> x = Vec6T<float>::Ones();
  const Vec6T<float> ones = Vec6T<float>::Ones();
  EXPECT_EQ(joint_velocities_dls<float>(jac, x, ones, 0.0f, qdot), kIkInvalidInput);
  EXPECT_EQ(joint_velocities_dls<float>(jac, x, ones, nan, qdot), kIkInvalidInput);
  EXPECT_EQ(joint_velocities_dls<float>(jac, x, -ones, 0.01f, qdot), kIkInvalidInput);
  x(2) = inf;
  EXPECT_EQ(joint_velocities_dls<float>(jac, x, ones, 0.01f, qdot), kIkInvalidInput);
  EXPECT_TRUE(qdot.isZero());
  x(2) = nan;
  EXPECT_EQ(joint_velocities_dls<float>(jac, x, ones, 0.01f, qdot), kIkInvalidInput);
  EXPECT_TRUE(qdot.isZero());
}

TEST(LegVelocity, FootGammaVelocitiesAreTheDerivativeOfTheIk) {
  // q_dot from the velocity kinematics equals the central difference of the IK along the task.
  const RobotModel& m = bluefoot_default_model();
  std::mt19937_64 rng(61);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double h = 1e-6;
  int used = 0;
  for (int n = 0; n < 300; ++n) {
    const double q[4] = {0.8 * u(rng), 0.9 * u(rng), -1.4 + 0.9 * u(rng), 0.9 * u(rng)};
    const Vec3d p = leg_foot_hip<double>(m, q);
    const double gamma = q[1] + q[2] + q[3];
    const Vec3d p_dot(u(rng), u(rng), u(rng));
    const double gamma_dot = u(rng);
    const IkResultT<double> plus = leg_ik_hip<double>(m, p + h * p_dot, gamma + h * gamma_dot);
    const IkResultT<double> minus = leg_ik_hip<double>(m, p - h * p_dot, gamma - h * gamma_dot);
    if ((plus.status | minus.status) != kIkOk) {
      continue;  // off the IK branch (foot behind the yaw axis)
    }
    ++used;
    Vec4T<double> q_dot;
    EXPECT_EQ(joint_velocities_foot_gamma<double>(m, q, p_dot, gamma_dot, 1e-9, q_dot), kIkOk);
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const double fd = (plus.q_rad[j] - minus.q_rad[j]) / (2 * h);
      EXPECT_NEAR(q_dot(j), fd, 1e-5 * (1 + std::fabs(fd))) << j;  // fast near the yaw axis
    }
  }
  EXPECT_GT(used, 200);
  Vec4T<double> q_dot;
  const double q0[4] = {0, 0, 0, 0};
  EXPECT_EQ(joint_velocities_foot_gamma<double>(m, q0, Vec3d(1, 0, 0), 0.0, 0.01, q_dot), kIkOk);
  EXPECT_TRUE(q_dot.allFinite());
  EXPECT_EQ(joint_velocities_foot_gamma<double>(m, q0, Vec3d(1, 0, 0), 0.0, 0.0, q_dot),
            kIkInvalidInput);
}

}  // namespace
}  // namespace bluefoot
