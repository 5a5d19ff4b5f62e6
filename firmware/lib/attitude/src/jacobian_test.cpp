// The measurement and transition Jacobians of ekf_core.h against central finite differences of
// the functions they linearise, in double (tight) and float32 (the firmware's scalar).
#include <gtest/gtest.h>

#include "bluefoot/attitude/ekf_core.h"

namespace bluefoot::attitude {
namespace {

template <typename T>
QuatT<T> some_attitude(int k) {
  const T r = T(0.3) * T(k % 5) - T(0.6);
  const T p = T(0.25) * T(k % 3) - T(0.2);
  const T y = T(0.7) * T(k) - T(2.0);
  return quat_from_euler_zyx<T>(r, p, y);
}

template <typename T>
QuatT<T> perturbed(const QuatT<T>& q, int axis, T h) {
  Vec3T<T> d = Vec3T<T>::Zero();
  d[axis] = h;
  return q * quat_exp<T>(d);
}

template <typename T>
void check_accel_jacobian(T h, T tol) {
  for (int k = 0; k < 12; ++k) {
    const QuatT<T> q = some_attitude<T>(k);
    const Mat3T<T> H = accel_H(q);
    for (int j = 0; j < 3; ++j) {
      const Vec3T<T> fd = (accel_h(perturbed(q, j, h)) - accel_h(perturbed(q, j, -h))) / (T(2) * h);
      EXPECT_LT((H.col(j) - fd).norm(), tol) << "attitude " << k << " column " << j;
    }
  }
}

TEST(AttitudeJacobian, AccelMatchesFiniteDifferencesDouble) {
  check_accel_jacobian<double>(1e-6, 1e-8);
}
TEST(AttitudeJacobian, AccelMatchesFiniteDifferencesFloat) {
  check_accel_jacobian<float>(1e-2F, 1e-4F);
}

template <typename T>
void check_mag_jacobian(T h, T tol) {
  const Vec3T<T> field_W(std::cos(T(1.1)), T(0.2), -std::sin(T(1.1)));
  for (int k = 0; k < 12; ++k) {
    const QuatT<T> q = some_attitude<T>(k);
    // The field the sensor sees, slightly off the estimate (a heading error of 0.1 rad).
    const QuatT<T> q_true = QuatT<T>(Eigen::AngleAxis<T>(T(0.1), Vec3T<T>::UnitZ())) * q;
    const Vec3T<T> u = (q_true.conjugate() * field_W).normalized();
    const Eigen::Matrix<T, 1, 3> H = mag_H_full(q, u);
    for (int j = 0; j < 3; ++j) {
      const T fd =
          wrap_pi<T>(mag_h(perturbed(q, j, h), u) - mag_h(perturbed(q, j, -h), u)) / (T(2) * h);
      EXPECT_NEAR(H(j), fd, tol) << "attitude " << k << " column " << j;
    }
    // The heading Jacobian is H_full restricted to rotations about earth z: moving along
    // d_theta = R^T e_z changes the heading by exactly that angle, and H_heading says so.
    const Vec3T<T> v = q.conjugate() * Vec3T<T>::UnitZ();
    const T dpsi = (wrap_pi<T>(mag_h(QuatT<T>(q * quat_exp<T>(Vec3T<T>(v * h))), u) -
                               mag_h(QuatT<T>(q * quat_exp<T>(Vec3T<T>(-v * h))), u))) /
                   (T(2) * h);
    EXPECT_NEAR(dpsi, T(1), tol);
    EXPECT_NEAR(mag_H_heading(q).dot(v), T(1), tol);
    EXPECT_NEAR(H.dot(v), T(1), tol * T(10));
  }
}

TEST(AttitudeJacobian, MagMatchesFiniteDifferencesDouble) {
  check_mag_jacobian<double>(1e-6, 1e-7);
}
TEST(AttitudeJacobian, MagMatchesFiniteDifferencesFloat) {
  check_mag_jacobian<float>(1e-2F, 2e-3F);
}

// F of the prediction: propagate a true state and a nominal state that differ by a small error
// dx through the same gyro sample; the error after the step must be F dx to first order.
template <typename T>
void check_transition(T eps, T tol) {
  AttitudeModelT<T> m{};
  m.gyro_noise_density = T(0);
  m.gyro_bias_walk = T(0);
  m.gyro_scale_error = T(0);
  const Vec3T<T> gyro(T(0.8), T(-1.3), T(2.1));
  const T dt = T(0.01);
  for (int j = 0; j < kErrorStates; ++j) {
    AttitudeStateT<T> nom;
    nom.q_WB = some_attitude<T>(j);
    nom.gyro_bias = Vec3T<T>(T(0.02), T(-0.01), T(0.03));
    nom.P.setIdentity();
    Vec6T<T> dx = Vec6T<T>::Zero();
    dx[j] = eps;
    AttitudeStateT<T> tru = nom;
    tru.q_WB = nom.q_WB * quat_exp<T>(Vec3T<T>(dx.template head<3>()));
    tru.gyro_bias += dx.template tail<3>();
    // F from the covariance: P' = F I F^T + 0 gives F F^T only, so build F the same way the
    // predict step does by predicting P = e_j e_j^T and reading the column through the
    // rank-one result.
    AttitudeStateT<T> probe = nom;
    probe.P = Mat6T<T>::Zero();
    probe.P(j, j) = T(1);
    ekf_predict(m, probe, gyro, dt);
    ekf_predict(m, nom, gyro, dt);
    ekf_predict(m, tru, gyro, dt);
    // The propagated error.
    const QuatT<T> dq = nom.q_WB.conjugate() * tru.q_WB;
    Vec6T<T> err;
    err.template head<3>() = T(2) * dq.vec() * (dq.w() < T(0) ? T(-1) : T(1));
    err.template tail<3>() = tru.gyro_bias - nom.gyro_bias;
    // probe.P = F e_j e_j^T F^T = c c^T with c = F e_j: compare c c^T with err err^T / eps^2.
    const Mat6T<T> expect = err * err.transpose() / (eps * eps);
    EXPECT_LT((probe.P - expect).norm(), tol) << "error state " << j;
  }
}

TEST(AttitudeJacobian, TransitionMatchesPropagatedErrorsDouble) {
  check_transition<double>(1e-6, 1e-5);
}
TEST(AttitudeJacobian, TransitionMatchesPropagatedErrorsFloat) {
  check_transition<float>(1e-3F, 1e-2F);
}

}  // namespace
}  // namespace bluefoot::attitude
