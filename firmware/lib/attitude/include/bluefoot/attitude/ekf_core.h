// The multiplicative (error-state) EKF steps: gyro prediction, gravity-direction update, heading-
// only magnetometer update, zero-rate update. Nominal state q_WB, b; error state
// dx = (d_theta, d_b) with q_true = q (x) exp(d_theta) (d_theta in B) and b_true = b + d_b.
// Equations and their derivation: docs/attitude.md. The measurement functions and their
// Jacobians are public so the tests can check one against finite differences of the other.
#pragma once

#include "bluefoot/attitude/attitude_types.h"

namespace bluefoot::attitude {

// --- measurement functions and their Jacobians w.r.t. d_theta (the d_b columns are zero) ---

/// Accelerometer: the unit up direction seen in B, h_a = R^T e_z.
template <typename T>
Vec3T<T> accel_h(const QuatT<T>& q_WB) {
  return q_WB.conjugate() * Vec3T<T>::UnitZ();
}
/// d h_a / d d_theta = [h_a]x  (R_true^T e_z = exp(-[d_theta]x) R^T e_z = h + h x d_theta).
template <typename T>
Mat3T<T> accel_H(const QuatT<T>& q_WB) {
  return skew<T>(accel_h(q_WB));
}

/// Magnetometer heading: the azimuth of the measured field in W, h_m = atan2(m_W.y, m_W.x) with
/// m_W = R u (u = m/|m|). Zero when the estimate's x axis points to magnetic north.
template <typename T>
T mag_h(const QuatT<T>& q_WB, const Vec3T<T>& u_B) {
  const Vec3T<T> m_W = q_WB * u_B;
  return std::atan2(m_W.y(), m_W.x());
}
/// Full Jacobian of h_m (it depends on roll and pitch too, through the dip of the field):
/// d m_W = -R [u]x d_theta, d h_m / d m_W = (-m_y, m_x, 0) / (m_x^2 + m_y^2).
template <typename T>
Eigen::Matrix<T, 1, 3> mag_H_full(const QuatT<T>& q_WB, const Vec3T<T>& u_B) {
  const Vec3T<T> m_W = q_WB * u_B;
  const T h2 = m_W.x() * m_W.x() + m_W.y() * m_W.y();
  Eigen::Matrix<T, 1, 3> dh_dm;
  dh_dm << -m_W.y() / h2, m_W.x() / h2, T(0);
  return -dh_dm * q_WB.toRotationMatrix() * skew<T>(u_B);
}
/// Heading-only Jacobian: the part of H_full along a rotation about earth z, e_z^T R. A rotation
/// d_psi about W's z is d_theta = R^T e_z d_psi in B and changes h_m by exactly d_psi.
template <typename T>
Eigen::Matrix<T, 1, 3> mag_H_heading(const QuatT<T>& q_WB) {
  return (q_WB.conjugate() * Vec3T<T>::UnitZ()).transpose();
}

// --- the filter steps ---

/// Prediction over dt [s] with the bias-corrected rate w = gyro - b (eq. in docs/attitude.md):
/// q <- q (x) exp(w dt); F = [[exp(-[w dt]x), -J_r dt], [0, I]]; Q from the noise densities.
template <typename T>
void ekf_predict(const AttitudeModelT<T>& m, AttitudeStateT<T>& s, const Vec3T<T>& gyro, T dt) {
  const Vec3T<T> w = gyro - s.gyro_bias;
  const Vec3T<T> theta = w * dt;
  s.q_WB = (s.q_WB * quat_exp<T>(theta)).normalized();
  Mat6T<T> F = Mat6T<T>::Identity();
  F.template block<3, 3>(0, 0) = quat_exp<T>(-theta).toRotationMatrix();
  // d_b enters through the right Jacobian of exp, J_r(theta) = I - [theta]x / 2 + O(theta^2).
  F.template block<3, 3>(0, 3) = -(Mat3T<T>::Identity() - T(0.5) * skew<T>(theta)) * dt;
  // Angle noise: white rate noise plus the scale/misalignment error, taken as white with a 1 s
  // correlation time (its variance grows with |w|^2 over each second of rotation).
  const T scale = m.gyro_scale_error * w.norm();
  const T q_theta = (m.gyro_noise_density * m.gyro_noise_density + scale * scale * T(1)) * dt;
  const T q_bias = m.gyro_bias_walk * m.gyro_bias_walk * dt;
  Mat6T<T> P = F * s.P * F.transpose();
  for (int i = 0; i < 3; ++i) {
    P(i, i) += q_theta;
    P(i + 3, i + 3) += q_bias;
  }
  s.P = T(0.5) * (P + P.transpose());
}

/// Applies an error-state correction dx to the nominal state (the reset Jacobian is taken as I).
template <typename T>
void ekf_inject(const AttitudeModelT<T>& m, AttitudeStateT<T>& s, const Vec6T<T>& dx) {
  s.q_WB = (s.q_WB * quat_exp<T>(Vec3T<T>(dx.template head<3>()))).normalized();
  s.gyro_bias += dx.template tail<3>();
  for (int i = 0; i < 3; ++i) {
    const T b = s.gyro_bias[i];
    s.gyro_bias[i] =
        b > m.gyro_bias_max ? m.gyro_bias_max : (b < -m.gyro_bias_max ? -m.gyro_bias_max : b);
  }
}

/// Joseph-form covariance update P = (I - K H) P (I - K H)^T + K R K^T: valid for any gain K,
/// so it stays right when the magnetometer's gain is projected onto the heading.
template <typename T, int M>
void ekf_joseph(AttitudeStateT<T>& s, const Eigen::Matrix<T, kErrorStates, M>& K,
                const Eigen::Matrix<T, M, kErrorStates>& H, const Eigen::Matrix<T, M, M>& R) {
  const Mat6T<T> A = Mat6T<T>::Identity() - K * H;
  const Mat6T<T> P = A * s.P * A.transpose() + K * R * K.transpose();
  s.P = T(0.5) * (P + P.transpose());
}

/// Result of one measurement update attempt.
enum class UpdateResult : uint8_t { kUsed, kRejectedGate, kRejectedNis };

/// What one gravity update attempt saw (for the noise adaptation and the NIS checks).
template <typename T>
struct AccelUpdateInfo {
  T nis = T(0);        ///< y^T S^-1 y (about 2 dof)
  T y2 = T(0);         ///< |y|^2 of the direction innovation [1]
  T hph_trace = T(0);  ///< trace(H P H^T): the part of E|y|^2 the state explains [1]
  T var = T(0);        ///< R per axis used [1]
};

/// Gravity-direction update from the (window-mean) specific force f_B [m/s^2] at the trunk
/// origin, whose per-axis noise variance is var_f [(m/s^2)^2].
/// y = (I - h h^T) f/g, h = R^T e_z, H = [[h]x, 0]; R_meas = var_f / g^2 I. Skipped when the
/// norm is off g by more than accel_norm_gate. The NIS (2 dof: the innovation is normal to h)
/// is gated; `force` accepts regardless (recovery after a long rejection).
template <typename T>
UpdateResult ekf_accel_update(const AttitudeModelT<T>& m, AttitudeStateT<T>& s, const Vec3T<T>& f_B,
                              T var_f, bool force, AccelUpdateInfo<T>* info) {
  const T n = f_B.norm();
  const T dev = n - m.gravity;
  if (!(std::fabs(dev) <= m.accel_norm_gate) || n <= T(0)) {
    return UpdateResult::kRejectedGate;
  }
  // The innovation is the part of f/g normal to the predicted up direction h, not f/|f| - h:
  // it is linear in f, so the mean over windows stays the mean force's (dividing by each
  // window's own norm would weight windows with impacts, whose norm is large, less than the
  // smooth phases between them: a biased tilt while walking). To first order both are
  // [h]x d_theta.
  const Vec3T<T> h = accel_h(s.q_WB);
  const Vec3T<T> fg = f_B / m.gravity;
  const Vec3T<T> y = fg - h * h.dot(fg);
  Eigen::Matrix<T, 3, kErrorStates> H = Eigen::Matrix<T, 3, kErrorStates>::Zero();
  H.template block<3, 3>(0, 0) = skew<T>(h);
  // No extra weight on the norm deviation: a window holding an impact has a large norm, and
  // weighting it less than the smooth phases biases the tilt as gating does (measured: 0.8 deg
  // more pitch error while trotting). The adapted var_f covers the impacts' share.
  const T var = var_f / (m.gravity * m.gravity);
  const Mat3T<T> R = Mat3T<T>::Identity() * var;
  const Mat3T<T> HPH = H * s.P * H.transpose();
  const Mat3T<T> S = HPH + R;
  const Mat3T<T> S_inv = S.inverse();
  const T nis = y.dot(S_inv * y);
  info->nis = nis;
  info->y2 = y.squaredNorm();
  info->hph_trace = HPH.trace();
  info->var = var;
  if (!force && !(nis <= m.accel_nis_gate)) {
    return UpdateResult::kRejectedNis;
  }
  const Eigen::Matrix<T, kErrorStates, 3> K = s.P * H.transpose() * S_inv;
  ekf_inject(m, s, Vec6T<T>(K * y));
  ekf_joseph<T, 3>(s, K, H, R);
  return UpdateResult::kUsed;
}

/// Heading-only magnetometer update from the unit field u_B. Innovation y = -h_m (wrapped), with
/// the heading Jacobian; the gain is projected so the correction is a rotation about earth z and
/// a bias change about the same axis only: the magnetometer can never tilt the attitude.
/// `force` accepts regardless of the NIS (the warm-up after a start).
template <typename T>
UpdateResult ekf_mag_update(const AttitudeModelT<T>& m, AttitudeStateT<T>& s, const Vec3T<T>& u_B,
                            bool force, T* nis_out) {
  const T y = wrap_pi<T>(-mag_h(s.q_WB, u_B));
  const Eigen::Matrix<T, 1, 3> Hh = mag_H_heading(s.q_WB);
  Eigen::Matrix<T, 1, kErrorStates> H = Eigen::Matrix<T, 1, kErrorStates>::Zero();
  H.template head<3>() = Hh;
  const T r = m.mag_heading_std * m.mag_heading_std;
  const T S = (H * s.P * H.transpose())(0, 0) + r;
  const T nis = y * y / S;
  *nis_out = nis;
  if (!force && !(nis <= m.mag_nis_gate)) {
    return UpdateResult::kRejectedNis;
  }
  Eigen::Matrix<T, kErrorStates, 1> K = s.P * H.transpose() / S;
  // Projection onto the body-frame direction of earth z (v = R^T e_z = Hh^T).
  const Vec3T<T> v = Hh.transpose();
  K.template head<3>() = v * v.dot(K.template head<3>());
  K.template tail<3>() = v * v.dot(K.template tail<3>());
  ekf_inject(m, s, Vec6T<T>(K * y));
  Eigen::Matrix<T, 1, 1> R;
  R(0, 0) = r;
  ekf_joseph<T, 1>(s, K, H, R);
  return UpdateResult::kUsed;
}

/// Zero-rate update at rest: z = gyro sample, h = b, H = [0, I], R = (sigma_g^2 / dt +
/// sigma_rest^2) I (the per-sample variance of white rate noise of density sigma_g).
template <typename T>
void ekf_rest_update(const AttitudeModelT<T>& m, AttitudeStateT<T>& s, const Vec3T<T>& gyro, T dt) {
  Eigen::Matrix<T, 3, kErrorStates> H = Eigen::Matrix<T, 3, kErrorStates>::Zero();
  H.template block<3, 3>(0, 3) = Mat3T<T>::Identity();
  const T var =
      m.gyro_noise_density * m.gyro_noise_density / dt + m.rest_motion_std * m.rest_motion_std;
  const Mat3T<T> R = Mat3T<T>::Identity() * var;
  const Mat3T<T> S = s.P.template block<3, 3>(3, 3) + R;
  const Eigen::Matrix<T, kErrorStates, 3> K = s.P * H.transpose() * S.inverse();
  const Vec3T<T> y = gyro - s.gyro_bias;
  ekf_inject(m, s, Vec6T<T>(K * y));
  ekf_joseph<T, 3>(s, K, H, R);
}

}  // namespace bluefoot::attitude
