#include "bluefoot/attitude/attitude_filter.h"

#include "bluefoot/attitude/ekf_core.h"
#include "bluefoot/attitude/lever_arm.h"

namespace bluefoot::attitude {

namespace {

/// Most prediction sub-steps of one interval (a gap up to reinit_gap_s is cut into pieces of
/// max_step_s; the defaults need 10).
constexpr int kMaxSubsteps = 64;

/// Roll and pitch that put the measured up direction f/|f| on earth z, yaw zero.
template <typename T>
QuatT<T> tilt_from_accel(const Vec3T<T>& f) {
  const T roll = std::atan2(f.y(), f.z());
  const T pitch = std::atan2(-f.x(), std::sqrt(f.y() * f.y() + f.z() * f.z()));
  return quat_from_euler_zyx<T>(roll, pitch, T(0));
}

/// Unit field in W under the estimate, its dip [rad, + down] and horizontal part.
template <typename T>
void field_angles(const QuatT<T>& q_WB, const Vec3T<T>& u_B, T* dip, T* horizontal) {
  const Vec3T<T> m_W = q_WB * u_B;
  *horizontal = std::sqrt(m_W.x() * m_W.x() + m_W.y() * m_W.y());
  *dip = std::atan2(-m_W.z(), *horizontal);
}

/// Adds `var` to the covariance of rotations about earth z (yaw) or normal to it (tilt) only.
template <typename T>
void open_axis(AttitudeStateT<T>& s, T var, bool yaw) {
  const Vec3T<T> v = s.q_WB.conjugate() * Vec3T<T>::UnitZ();
  const Mat3T<T> vv = v * v.transpose();
  s.P.template block<3, 3>(0, 0) += var * (yaw ? vv : Mat3T<T>(Mat3T<T>::Identity() - vv));
}

/// Turns the heading so the field's horizontal part points along earth x (keeps roll, pitch).
template <typename T>
void align_yaw(AttitudeStateT<T>& s, const Vec3T<T>& u_B) {
  const Vec3T<T> m_W = s.q_WB * u_B;
  const T psi = -std::atan2(m_W.y(), m_W.x());
  s.q_WB = (QuatT<T>(Eigen::AngleAxis<T>(psi, Vec3T<T>::UnitZ())) * s.q_WB).normalized();
}

template <typename T>
uint64_t window_us(const AttitudeModelT<T>& m) {
  const T w = m.accel_window_s * T(1e6);
  return w > T(0) ? static_cast<uint64_t>(w + T(0.5)) : 0U;
}

/// Empties the window; the next one spans from `stamp_us` to `stamp_us` + accel_window_s.
/// Window ends are kept in integer microseconds so the float and double filters (and any two
/// runs) close their windows on the same samples.
template <typename T>
void reset_window(const AttitudeModelT<T>& m, AttitudeStateT<T>& s, uint64_t stamp_us) {
  s.accel_sum_B.setZero();
  s.accel_n = T(0);
  s.accel_window_start_us = stamp_us;
  s.accel_window_end_us = stamp_us + window_us(m);
  s.accel_w_sum = T(0);
}

/// Variance [(m/s^2)^2 per axis] of a window mean from its samples' rotation into the present
/// body frame, which does not average down with the window's length: with a gyro scale error e
/// the rotation of a window turned by mean|w| span is wrong by up to e mean|w| span, half of
/// that on average over its samples, so g e mean|w| span / 2 of error on the mean.
/// Why the lever arm left after the model's correction (one accelerometer at an unknown point)
/// is not a term here: de-weighting fast-rotation windows by r mean|w|^2 (r = 1-5 cm) made the
/// worst hand-held tilt worse (docs/attitude.md): there the gyro's scale error tilts the
/// estimate faster than the lever arm biases the window, and the gravity update is the only
/// correction.
template <typename T>
T rotation_variance(const AttitudeModelT<T>& m, const AttitudeStateT<T>& s, T span) {
  const T n = s.accel_n > T(0) ? s.accel_n : T(1);
  const T turn = m.gravity * m.gyro_scale_error * (s.accel_w_sum / n) * span * T(0.5);
  return turn * turn;
}

template <typename T>
void start(const AttitudeModelT<T>& m, AttitudeStateT<T>& s, const AttitudeInputT<T>& in,
           const Vec3T<T>& f, bool mag_ok) {
  s.q_WB = tilt_from_accel<T>(f);
  s.P.setZero();
  const T tilt_var = m.init_tilt_std * m.init_tilt_std;
  s.P.template block<3, 3>(0, 0) = Mat3T<T>::Identity() * tilt_var;
  const T b0 = m.gyro_bias_init_std * m.gyro_bias_init_std;
  if (s.bias_prior_std > T(0)) {
    s.P.template block<3, 3>(3, 3) = Mat3T<T>::Identity() * (s.bias_prior_std * s.bias_prior_std);
  } else if (s.counters.reinits == 0) {
    s.gyro_bias.setZero();
    s.P.template block<3, 3>(3, 3) = Mat3T<T>::Identity() * b0;
  } else {
    // A re-start after a gap keeps the bias it had learned (and its uncertainty).
    s.P.template block<3, 3>(3, 3) = Mat3T<T>::Identity() * b0 * T(0.25);
  }
  s.yaw_from_mag = false;
  if (mag_ok) {
    const Vec3T<T> u = in.mag / in.mag.norm();
    T dip;
    T hor;
    field_angles(s.q_WB, u, &dip, &hor);
    if (hor >= m.mag_min_horizontal) {
      align_yaw(s, u);
      s.yaw_from_mag = true;
      s.mag_ref_valid = true;
      s.mag_ref_norm = in.mag.norm();
      s.mag_ref_dip = dip;
      open_axis(s, m.init_yaw_std * m.init_yaw_std - tilt_var, true);
    }
  }
  if (!s.yaw_from_mag) {
    open_axis(s, -tilt_var * T(0.999), true);  // yaw defined by the start: (nearly) certain
  }
  s.gyro_lp = in.gyro_radps;
  s.accel_lp = f;
  s.rest_s = T(0);
  s.mag_reject_s = T(0);
  s.rate_radps = in.gyro_radps - s.gyro_bias;
  reset_window(m, s, in.stamp_us);
  {
    // A (re-)start knows nothing of the motion: the noise starts from the prior.
    const T rho = m.accel_dynamic_density > m.accel_dynamic_floor ? m.accel_dynamic_density
                                                                  : m.accel_dynamic_floor;
    s.accel_noise_density2 = rho * rho > T(0) ? rho * rho : T(1e-12);
    s.accel_recent_density2 = s.accel_noise_density2;
  }
  s.since_start_s = T(0);
  s.last_stamp_us = in.stamp_us;
  s.gyro_prev = in.gyro_radps;
  s.last_dt_s = m.max_step_s;
  s.initialized = true;
}

template <typename T>
void predict_interval(const AttitudeModelT<T>& m, AttitudeStateT<T>& s, const Vec3T<T>& gyro,
                      T dt) {
  T left = dt;
  for (int k = 0; k < kMaxSubsteps && left > T(0); ++k) {
    const T h = left > m.max_step_s ? m.max_step_s : left;
    // The window's sum follows the body: from the old body frame into the new one.
    s.accel_sum_B = quat_exp<T>(Vec3T<T>(-(gyro - s.gyro_bias) * h)) * s.accel_sum_B;
    ekf_predict(m, s, gyro, h);
    left -= h;
  }
  if (dt > m.max_step_s) {
    // The motion during a gap is not known from one sample: the attitude may be off by as much
    // as the present rate over the gap.
    const T extra = (gyro - s.gyro_bias).norm() * (dt - m.max_step_s);
    s.P.template block<3, 3>(0, 0) += Mat3T<T>::Identity() * (extra * extra);
  }
}

template <typename T>
void rest_detect(const AttitudeModelT<T>& m, AttitudeStateT<T>& s, const Vec3T<T>& gyro,
                 const Vec3T<T>& f, bool have_f, T dt) {
  const T a = dt / (m.rest_lp_tau_s + dt);
  s.gyro_lp += a * (gyro - s.gyro_lp);
  if (have_f) {
    s.accel_lp += a * (f - s.accel_lp);
  }
  const bool still = (s.gyro_lp - s.gyro_bias).norm() < m.rest_gyro_max &&
                     (gyro - s.gyro_lp).norm() < m.rest_gyro_dev_max && have_f &&
                     (f - s.accel_lp).norm() < m.rest_accel_dev_max;
  s.rest_s = still ? s.rest_s + dt : T(0);
  s.last.at_rest = s.rest_s >= m.rest_time_s;
  if (s.last.at_rest) {
    ekf_rest_update(m, s, gyro, dt);
    ++s.counters.rest_updates;
  }
}

/// Accumulates the sample's specific force; at the end of a window (accel_window_s) the window
/// mean is fused. Why a window and not each sample: the trunk's mean acceleration over any span
/// is the change of its velocity over that span divided by its length, so the mean of
/// contiguous windows is unbiased whatever the motion (impacts included), while gating single
/// samples keeps the smooth phases of a gait and drops its impacts: a biased tilt (measured:
/// 2.7 deg of pitch while trotting). So a rejected window is not dropped but extended, until it
/// passes or reaches accel_recover_s: then a NIS-rejected one (plausible norm) re-opens the tilt
/// and is forced, a norm-rejected one (sustained acceleration) is dropped and counted.
/// The noise of the window mean is adapted from the innovations (covariance matching).
template <typename T>
void accel_step(const AttitudeModelT<T>& m, AttitudeStateT<T>& s, const Vec3T<T>& f,
                uint64_t stamp_us, uint64_t dt_us) {
  if (static_cast<T>(dt_us) * T(1e-6) > m.max_step_s) {
    // The samples before a gap were rotated across motion one sample cannot tell: start anew.
    reset_window(m, s, stamp_us);
  }
  s.accel_sum_B += f;
  s.accel_n += T(1);
  s.accel_w_sum += s.rate_radps.norm();
  s.last.accel_tried = false;
  // The sample nearest the window's end closes it.
  if (stamp_us + dt_us / 2U < s.accel_window_end_us) {
    return;
  }
  const T span = static_cast<T>(stamp_us - s.accel_window_start_us) * T(1e-6);
  if (!(span > T(0))) {
    return;
  }
  const Vec3T<T> f_mean = s.accel_sum_B / s.accel_n;
  const T floor2 = m.accel_dynamic_floor * m.accel_dynamic_floor;
  const T density2 = s.accel_noise_density2 > floor2 ? s.accel_noise_density2 : floor2;
  // The density covers the sensors' white noise too (its window variance is sigma^2 dt / span).
  const T var_rot = rotation_variance(m, s, span);
  const T var_f = density2 / span + var_rot;
  AccelUpdateInfo<T> info;
  UpdateResult r = ekf_accel_update(m, s, f_mean, var_f, false, &info);
  if (r != UpdateResult::kRejectedGate && s.since_start_s >= m.mag_warmup_s) {
    // (Not in the warm-up: there the innovations carry the start's error, not the noise.)
    // Innovation covariance matching: what |y|^2 holds beyond the state's share is the
    // measurement's (2 dof), as a density. One window may raise it by at most a factor 30 (one
    // freak window is not the noise).
    // The rotation's share is known and not the noise: it is not learned.
    T sample = ((info.y2 - info.hph_trace) * T(0.5) * m.gravity * m.gravity - var_rot) * span;
    const T cap = T(30) * density2;
    sample = sample < cap ? sample : cap;
    const T a = span < m.accel_adapt_tau_s ? span / m.accel_adapt_tau_s : T(1);
    // A single sample may be negative (the state explained more than all): clamping it would
    // bias the average up; the average itself is kept above the floor.
    s.accel_noise_density2 += a * (sample - s.accel_noise_density2);
    s.accel_noise_density2 = s.accel_noise_density2 > floor2 ? s.accel_noise_density2 : floor2;
    // The mean rises within a few windows but falls no faster than tau allows (each sample is
    // at least -tr(H P H^T)): from the start value to a standing robot's noise that took 45 s,
    // and the NIS of those 45 s was far below its band. A short-memory mean of the same
    // samples caps it: the long mean may exceed it at most accel_adapt_fall_ratio-fold (white
    // noise alone brings the short mean that low almost never), so it falls as fast as the
    // data say and the steady state is the long mean's.
    const T tau_recent = m.accel_adapt_recent_s;
    const T a_recent = span < tau_recent ? span / tau_recent : T(1);
    s.accel_recent_density2 += a_recent * (sample - s.accel_recent_density2);
    // A negative short mean says the covariance is too large (after a start or a re-opened
    // tilt the state's share dominates), not that the noise is small: no cap from it.
    if (s.accel_recent_density2 > T(0)) {
      const T recent2 = s.accel_recent_density2 > floor2 ? s.accel_recent_density2 : floor2;
      const T cap2 = m.accel_adapt_fall_ratio * recent2;
      s.accel_noise_density2 = s.accel_noise_density2 < cap2 ? s.accel_noise_density2 : cap2;
    }
  }
  const T limit = m.accel_recover_s;
  if (r == UpdateResult::kRejectedNis) {
    ++s.counters.accel_rejected_nis;
    if (span + T(0.5) * m.accel_window_s < limit) {
      s.accel_window_end_us += window_us(m);  // extended by one window
    } else {
      // Long disagreement with a plausible gravity: the tilt is lost, not the sensor.
      open_axis(s, m.init_tilt_std * m.init_tilt_std, false);
      r = ekf_accel_update(m, s, f_mean, var_f, true, &info);
      ++s.counters.accel_recoveries;
    }
  } else if (r == UpdateResult::kRejectedGate) {
    ++s.counters.accel_rejected_norm;
    if (span + T(0.5) * m.accel_window_s < m.accel_recover_s) {
      s.accel_window_end_us += window_us(m);
    } else {
      ++s.counters.accel_dropped;
      reset_window(m, s, stamp_us);
    }
  }
  if (r == UpdateResult::kUsed) {
    ++s.counters.accel_used;
    reset_window(m, s, stamp_us);
  }
  s.last.accel_used = r == UpdateResult::kUsed;
  s.last.accel_tried = r != UpdateResult::kRejectedGate;
  s.last.accel_nis = static_cast<float>(info.nis);
}

template <typename T>
void mag_step(const AttitudeModelT<T>& m, AttitudeStateT<T>& s, const Vec3T<T>& mag, T dt) {
  const T n = mag.norm();
  const Vec3T<T> u = mag / n;
  T dip;
  T hor;
  field_angles(s.q_WB, u, &dip, &hor);
  if (!(hor >= m.mag_min_horizontal)) {
    ++s.counters.mag_rejected_horizontal;
    return;
  }
  if (!s.mag_ref_valid || !s.yaw_from_mag) {
    // First usable field (none at start): it defines north from now on.
    if (!s.yaw_from_mag) {
      align_yaw(s, u);
      open_axis(s, m.init_yaw_std * m.init_yaw_std, true);
      s.yaw_from_mag = true;
    }
    s.mag_ref_valid = true;
    s.mag_ref_norm = n;
    s.mag_ref_dip = dip;
    return;
  }
  const bool warmup = s.since_start_s < m.mag_warmup_s;
  if (warmup) {
    // The start's tilt (and so the dip it saw) may be poor: the reference follows each sample
    // until the tilt has settled; only the NIS gate applies.
    s.mag_ref_norm = n;
    s.mag_ref_dip = dip;
  }
  const bool norm_ok = std::fabs(n / s.mag_ref_norm - T(1)) <= m.mag_norm_gate;
  const bool dip_ok = std::fabs(dip - s.mag_ref_dip) <= m.mag_dip_gate;
  UpdateResult r = UpdateResult::kRejectedGate;
  T nis = T(0);
  if (!norm_ok) {
    ++s.counters.mag_rejected_norm;
  } else if (!dip_ok) {
    ++s.counters.mag_rejected_dip;
  } else {
    r = ekf_mag_update(m, s, u, warmup, &nis);
    if (r == UpdateResult::kRejectedNis) {
      ++s.counters.mag_rejected_nis;
    }
  }
  if (r == UpdateResult::kUsed) {
    ++s.counters.mag_used;
    s.mag_reject_s = T(0);
    // Track slow changes of the reference (temperature, location).
    const T a = dt / (m.mag_reference_tau_s + dt);
    s.mag_ref_norm += a * (n - s.mag_ref_norm);
    s.mag_ref_dip += a * (dip - s.mag_ref_dip);
  } else {
    s.mag_reject_s += dt;
    const T limit = norm_ok && dip_ok ? m.accel_recover_s : m.mag_relearn_s;
    if (s.mag_reject_s >= limit) {
      // Rejected for long: either the heading drifted (NIS) or the place's field differs from
      // the reference (norm, dip). Take the present field and re-open the heading.
      // The heading is re-aligned outright: an update would be refused by the same NIS gate.
      s.mag_ref_norm = n;
      s.mag_ref_dip = dip;
      align_yaw(s, u);
      open_axis(s, m.init_yaw_std * m.init_yaw_std, true);
      r = UpdateResult::kUsed;
      ++s.counters.mag_relearned;
      s.mag_reject_s = T(0);
    }
  }
  s.last.mag_used = r == UpdateResult::kUsed;
  s.last.mag_nis = static_cast<float>(nis);
}

}  // namespace

template <typename T>
bool attitude_update(const AttitudeModelT<T>& m, AttitudeStateT<T>& s,
                     const AttitudeInputT<T>& in) {
  ++s.counters.samples;
  s.last.accel_used = false;
  s.last.mag_used = false;
  if (!all_finite(in.gyro_radps)) {
    ++s.counters.rejected_nonfinite;
    return false;
  }
  const bool a1 = in.has_accel1 && all_finite(in.accel1_mps2);
  const bool a2 = in.has_accel2 && all_finite(in.accel2_mps2);
  if ((in.has_accel1 && !a1) || (in.has_accel2 && !a2)) {
    ++s.counters.accel_nonfinite;
  }
  const bool mag_ok = in.has_mag && all_finite(in.mag) && in.mag.norm() > T(0);
  if (in.has_mag && !mag_ok) {
    ++s.counters.mag_nonfinite;
  }
  // Specific force at the trunk origin (lever_arm.h); the rate of this sample for the
  // centripetal terms.
  const Vec3T<T> w = in.gyro_radps - s.gyro_bias;
  // Angular acceleration from consecutive gyro samples (zero at a start or across a gap).
  Vec3T<T> alpha = Vec3T<T>::Zero();
  if (s.initialized && in.stamp_us > s.last_stamp_us) {
    const T h = static_cast<T>(in.stamp_us - s.last_stamp_us) * T(1e-6);
    if (h <= m.max_step_s) {
      alpha = (in.gyro_radps - s.gyro_prev) / h;
    }
  }
  Vec3T<T> f = Vec3T<T>::Zero();
  if (a1 && a2) {
    f = specific_force_at_origin<T>(in.accel1_mps2, m.accel1_B_m, in.accel2_mps2, m.accel2_B_m, w,
                                    alpha);
  } else if (a1) {
    f = specific_force_at_origin<T>(in.accel1_mps2, m.accel1_B_m, w, alpha);
  } else if (a2) {
    f = specific_force_at_origin<T>(in.accel2_mps2, m.accel2_B_m, w, alpha);
  }
  const bool have_f = (a1 || a2) && f.norm() > T(0);

  if (s.initialized && in.stamp_us < s.last_stamp_us) {
    // A small step back is a bad stamp: dropped. A large one is a clock that restarted (a
    // sensor reset): the filter re-starts from this sample rather than wait for the old time.
    ++s.counters.rejected_time;
    if (static_cast<T>(s.last_stamp_us - in.stamp_us) * T(1e-6) <= m.reinit_gap_s) {
      return false;
    }
    ++s.counters.reinits;
    s.initialized = false;
  }
  const T dt = s.initialized ? static_cast<T>(in.stamp_us - s.last_stamp_us) * T(1e-6) : T(0);
  if (s.initialized && dt > m.reinit_gap_s) {
    ++s.counters.reinits;
    ++s.counters.gaps;
    s.initialized = false;
  }
  if (!s.initialized) {
    // Only a plausible gravity starts the filter: a body in free fall (a robot dropped onto its
    // feet, a part tossed) or shaken says nothing about the tilt.
    if (!have_f || !(std::fabs(f.norm() - m.gravity) <= m.accel_norm_gate)) {
      ++s.counters.start_deferred;
      return false;
    }
    start(m, s, in, f, mag_ok);
    return true;
  }
  if (dt > T(0)) {
    s.since_start_s += dt;
    if (dt > m.max_step_s) {
      ++s.counters.gaps;
    }
    // The rate over the interval: the mean of its two end samples (second order; a sample is
    // the rate at its stamp). After a gap the older sample says nothing: the new one alone.
    const Vec3T<T> w_mid =
        dt <= m.max_step_s ? Vec3T<T>(T(0.5) * (s.gyro_prev + in.gyro_radps)) : in.gyro_radps;
    predict_interval(m, s, w_mid, dt);
    rest_detect(m, s, in.gyro_radps, f, have_f, dt);
  } else {
    ++s.counters.repeated_time;
  }
  const uint64_t dt_us = in.stamp_us - s.last_stamp_us;
  s.last_stamp_us = in.stamp_us;
  s.gyro_prev = in.gyro_radps;
  s.rate_radps = in.gyro_radps - s.gyro_bias;
  // A repeated stamp carries the same instant: its measurements are fused once more with the
  // weight of one full step (its noise is independent); the rejection timers do not advance.
  if (dt > T(0)) {
    s.last_dt_s = dt < m.max_step_s ? dt : m.max_step_s;
  }
  s.last.accel_tried = false;
  if (have_f) {
    accel_step(m, s, f, in.stamp_us, dt_us);
  }
  if (mag_ok) {
    mag_step(m, s, in.mag, dt);
  }
  return true;
}

template bool attitude_update<float>(const AttitudeModelT<float>&, AttitudeStateT<float>&,
                                     const AttitudeInputT<float>&);
template bool attitude_update<double>(const AttitudeModelT<double>&, AttitudeStateT<double>&,
                                      const AttitudeInputT<double>&);

}  // namespace bluefoot::attitude
