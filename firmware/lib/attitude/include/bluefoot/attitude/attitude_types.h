// Plain data of the trunk attitude filter (thesis 2.3.1: an EKF over the AutoPilot's 12-axis IMU):
// the model (noise densities, gates, mounting points; constant), the inputs of one IMU sample and
// the state (estimate, covariance, detectors, counters). Frames: body B = the IMU/trunk frame
// (REP-103: x forward, y left, z up); earth W: z up, x towards horizontal magnetic north (with a
// magnetometer; else the start heading), y = z x x. q_WB rotates B vectors into W.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "bluefoot/attitude/rotation_math.h"

namespace bluefoot::attitude {

/// Error state: d_theta (3, rad, body frame: q_true = q (x) exp(d_theta)) and d_bias (3, rad/s).
inline constexpr int kErrorStates = 6;
template <typename T>
using Mat6T = Eigen::Matrix<T, kErrorStates, kErrorStates>;
template <typename T>
using Vec6T = Eigen::Matrix<T, kErrorStates, 1>;

/// Everything constant about the filter. Units in the field names or comments; values and
/// sources in docs/attitude.md and the parameter table (attitude.toml).
template <typename T>
struct AttitudeModelT {
  // --- gyro ---
  T gyro_noise_density;  ///< angle random walk [rad/s/sqrt(Hz)]
  T gyro_bias_walk;      ///< bias random walk [rad/s^2/sqrt(Hz)] (bias instability proxy)
  T gyro_scale_error;    ///< scale/misalignment uncertainty [1], as noise on |omega|
  T gyro_bias_init_std;  ///< prior std of each bias component [rad/s]
  T gyro_bias_max;       ///< the estimated bias is clamped to +/- this [rad/s]
  // --- accelerometers ---
  T gravity;                 ///< [m/s^2]
  T accel_dynamic_density;   ///< start value of the adapted noise density [m/s^2 sqrt(s)]
  T accel_dynamic_floor;     ///< least adapted noise density [m/s^2 sqrt(s)]
  T accel_adapt_tau_s;       ///< time constant of the noise adaptation [s]
  T accel_adapt_recent_s;    ///< time constant of its short-memory companion [s]
  T accel_adapt_fall_ratio;  ///< the adapted density^2 is at most this times the companion's [1]
  T accel_window_s;          ///< the specific force is averaged over windows this long [s]
  T accel_norm_gate;         ///< | |f| - g | above this: update skipped [m/s^2]
  T accel_nis_gate;          ///< NIS above this: update skipped (chi-square, 2 dof) [1]
  T accel_recover_s;         ///< window extended this long: re-opened (NIS) or dropped (norm) [s]
  Vec3T<T> accel1_B_m;       ///< mounting point of accelerometer 1 in B [m]
  Vec3T<T> accel2_B_m;       ///< mounting point of accelerometer 2 in B [m]
  // --- magnetometer (any unit; only directions and ratios are used) ---
  T mag_heading_std;      ///< heading measurement noise [rad]
  T mag_norm_gate;        ///< | |m| / reference - 1 | above this: rejected [1]
  T mag_dip_gate;         ///< | dip - reference dip | above this: rejected [rad]
  T mag_nis_gate;         ///< NIS above this: rejected (chi-square, 1 dof) [1]
  T mag_reference_tau_s;  ///< time constant of the reference norm/dip tracking [s]
  T mag_relearn_s;        ///< rejected this long: the present field becomes the reference [s]
  T mag_min_horizontal;   ///< horizontal part of the unit field below this: no heading [1]
  T mag_warmup_s;         ///< after a start the reference follows each sample this long [s]
  // --- start-up, time ---
  T init_tilt_std;  ///< prior std of roll and pitch after the first sample [rad]
  T init_yaw_std;   ///< prior std of yaw from the first magnetometer sample [rad]
  T max_step_s;     ///< longest interval integrated from one gyro sample [s]
  T reinit_gap_s;   ///< a gap longer than this re-initialises from the next sample [s]
  // --- rest detection (zero-rate update of the bias) ---
  T rest_gyro_max;       ///< |low-passed rate - bias| below this [rad/s]
  T rest_gyro_dev_max;   ///< |rate - low-passed rate| below this [rad/s]
  T rest_accel_dev_max;  ///< |f - low-passed f| below this [m/s^2]
  T rest_time_s;         ///< for this long before the zero-rate update starts [s]
  T rest_lp_tau_s;       ///< time constant of the low-passed rate and force [s]
  T rest_motion_std;     ///< residual motion allowed at rest [rad/s]
};

/// One IMU sample as the filter takes it (SI units, body frame B).
template <typename T>
struct AttitudeInputT {
  uint64_t stamp_us = 0;  ///< sample time [us]; must not go backwards
  Vec3T<T> gyro_radps = Vec3T<T>::Zero();
  Vec3T<T> accel1_mps2 = Vec3T<T>::Zero();  ///< specific force at accelerometer 1
  Vec3T<T> accel2_mps2 = Vec3T<T>::Zero();  ///< specific force at accelerometer 2
  Vec3T<T> mag = Vec3T<T>::Zero();          ///< magnetic field, any consistent unit
  bool has_accel1 = true;
  bool has_accel2 = false;
  bool has_mag = false;
};

/// Counted events (rejections are never silent).
struct AttitudeCounters {
  uint32_t samples = 0;             ///< samples offered
  uint32_t rejected_nonfinite = 0;  ///< NaN/inf gyro (whole sample dropped)
  uint32_t rejected_time = 0;       ///< time stamp going backwards (sample dropped)
  uint32_t repeated_time = 0;       ///< zero interval: no prediction
  uint32_t gaps = 0;                ///< intervals longer than max_step_s
  uint32_t reinits = 0;             ///< re-initialisations after a long gap
  uint32_t start_deferred = 0;      ///< samples before the start (no plausible gravity yet)
  uint32_t accel_used = 0;
  uint32_t accel_nonfinite = 0;
  uint32_t accel_rejected_norm = 0;  ///< window means off g (the window is extended)
  uint32_t accel_rejected_nis = 0;   ///< window means NIS-rejected (the window is extended)
  uint32_t accel_dropped = 0;        ///< windows dropped after accel_recover_s of norm rejection
  uint32_t accel_recoveries = 0;     ///< tilt covariance re-opened after long NIS rejection
  uint32_t mag_used = 0;
  uint32_t mag_nonfinite = 0;
  uint32_t mag_rejected_norm = 0;
  uint32_t mag_rejected_dip = 0;
  uint32_t mag_rejected_nis = 0;
  uint32_t mag_rejected_horizontal = 0;
  uint32_t mag_relearned = 0;
  uint32_t rest_updates = 0;
};

/// What the last update did (for logs and the NIS consistency check).
struct AttitudeDiagnostics {
  bool accel_used = false;
  bool mag_used = false;
  bool at_rest = false;
  float accel_nis = 0.0F;    ///< NIS of the last accel update attempt (of the sample's window)
  bool accel_tried = false;  ///< a window ended at this sample (accel_nis is fresh)
  float mag_nis = 0.0F;
};

/// Everything that changes. Plain data, fixed size.
template <typename T>
struct AttitudeStateT {
  QuatT<T> q_WB = QuatT<T>::Identity();    ///< attitude, body to earth
  Vec3T<T> gyro_bias = Vec3T<T>::Zero();   ///< [rad/s]
  Mat6T<T> P = Mat6T<T>::Identity();       ///< error-state covariance
  Vec3T<T> rate_radps = Vec3T<T>::Zero();  ///< bias-corrected angular rate of the last sample, B
  Vec3T<T> gyro_prev = Vec3T<T>::Zero();   ///< raw rate of the previous sample [rad/s]
  bool initialized = false;
  /// > 0: the start keeps gyro_bias as the prior with this std [rad/s] (a bias known from an
  /// earlier run); 0: the prior is zero with gyro_bias_init_std.
  T bias_prior_std = T(0);
  bool yaw_from_mag = false;  ///< yaw is referenced to magnetic north
  uint64_t last_stamp_us = 0;
  T last_dt_s = T(0.01);  ///< last positive interval, at most max_step_s [s]
  // magnetometer reference (learned at start, tracked slowly)
  bool mag_ref_valid = false;
  T mag_ref_norm = T(0);  ///< input units
  T mag_ref_dip = T(0);   ///< [rad], positive when the field points down
  T mag_reject_s = T(0);  ///< time rejected in a row [s]
  // accelerometer window: the specific force of the samples since the last update, summed in
  // the present body frame (rotated by each prediction step), and the adapted noise density
  Vec3T<T> accel_sum_B = Vec3T<T>::Zero();  ///< [m/s^2]
  T accel_n = T(0);                         ///< samples in the window
  uint64_t accel_window_start_us = 0;       ///< stamp the window's span starts at [us]
  uint64_t accel_window_end_us = 0;         ///< the sample nearest this closes it [us]
  T accel_w_sum = T(0);                     ///< sum of |w| of the window's samples [rad/s]
  T accel_noise_density2 = T(0);            ///< adapted density^2 [(m/s^2)^2 s]; 0: not yet
  T accel_recent_density2 = T(0);           ///< the same over a short memory [(m/s^2)^2 s]
  T since_start_s = T(0);                   ///< time since the last (re-)start [s]
  // rest detector
  Vec3T<T> gyro_lp = Vec3T<T>::Zero();
  Vec3T<T> accel_lp = Vec3T<T>::Zero();
  T rest_s = T(0);
  AttitudeCounters counters;
  AttitudeDiagnostics last;
};

using AttitudeModel = AttitudeModelT<float>;
using AttitudeInput = AttitudeInputT<float>;
using AttitudeState = AttitudeStateT<float>;

}  // namespace bluefoot::attitude
