// The CPG of thesis 5.2 (eq. 5.1-5.4) with the errata-10 coupling: four Hopf oscillators, one
// per leg (FL, RL, RR, FR), turning clockwise at the shaped frequency of eq. 5.4, pulled toward
// the gait's phase pattern by a diffusive rotation coupling, modulated by the reflexes of eq.
// 5.2-5.3, integrated with fixed-step RK4. Header templates (float32 in the firmware, double in
// the host tests); the float instantiations are compiled in src/cpg_float.cpp.
//
//   y_i' = a (Psi_M,i Gamma - |y_i|^2) y_i + Psi_w,i w_i(y2_i) J y_i
//          + k sum_{j != i} (R(2pi (psi_i - psi_j)) y_j - y_i),        J = [0 1; -1 0]
//   w_i  = w_st sig(-zeta y2_i) + w_sw sig(zeta y2_i),  w_st = pi f / beta, w_sw = pi f / (1-beta)
//
// In the coordinates z_i = R(-2pi psi_i) y_i the oscillators are identical (for beta = 0.5 and
// no reflex) and the coupling is k times the Laplacian of the complete graph, so by partial
// contraction (Wang & Slotine 2005) all z_i converge to each other from ANY state when
// 4 k > a Gamma: the gait's pattern is the only attractor. docs/gait.md has the argument and
// the measured lock times (beta != 0.5 included).
#pragma once

#include <cmath>

#include "bluefoot/cpg/cpg_types.h"

namespace bluefoot {
namespace cpg {
namespace detail {

template <typename T>
constexpr T kTwoPi = static_cast<T>(6.283185307179586476925);

template <typename T>
T sigmoid(T x) {
  // Clamped so exp() never overflows in float32; sig(+-40) is 0 or 1 to float precision.
  const T c = x > T(40) ? T(40) : (x < T(-40) ? T(-40) : x);
  return T(1) / (T(1) + std::exp(-c));
}

/// x mod 1 in [0, 1).
template <typename T>
T wrap01(T x) {
  T r = x - std::floor(x);
  return r >= T(1) ? T(0) : r;
}

/// x mod 1 in [-0.5, 0.5].
template <typename T>
T wrap_half(T x) {
  return x - std::round(x);
}

template <typename T>
bool finite(T x) {
  return std::isfinite(x);
}

/// Time phase of a point on the shaped limit cycle: alpha in [0, 2pi) is the forward angle
/// (-atan2(y2, y1)), 0 at touch-down; table[k] is the fraction of the cycle the eq. 5.4
/// oscillator takes from alpha = 0 to alpha = 2pi k / kShapeCells (duty_shaping() fills it).
/// Linear within a cell. Returns cycles in [0, 1).
template <typename T>
T time_phase(T alpha, const T* table) {
  const T x = alpha * static_cast<T>(kShapeCells) / kTwoPi<T>;
  int k = static_cast<int>(x);
  k = k < 0 ? 0 : (k >= kShapeCells ? kShapeCells - 1 : k);
  return wrap01(table[k] + (x - static_cast<T>(k)) * (table[k + 1] - table[k]));
}

/// Inverse of time_phase: cycles in [0, 1) -> forward angle in [0, 2pi) (binary search, 7 steps).
template <typename T>
T forward_angle(T tau, const T* table) {
  int lo = 0, hi = kShapeCells;  // table[lo] <= tau < table[hi]
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    if (table[mid] <= tau) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  const T span = table[lo + 1] - table[lo];
  const T frac = span > T(0) ? (tau - table[lo]) / span : T(0);
  return (static_cast<T>(lo) + frac) * kTwoPi<T> / static_cast<T>(kShapeCells);
}

/// Coefficients held constant over one update() (computed from the inputs at its start).
template <typename T>
struct StepCoefficients {
  T omega_stance;            // w_st [rad/s]
  T omega_swing;             // w_sw [rad/s]
  const T* time_table;       // time phase of the shaped cycle (CpgStateT::shape_table)
  const T (*unit_table)[2];  // circle points at uniform time phases (CpgStateT::shape_unit)
  T reflex[kLegs];           // sig part of psi_i (eq. 5.2), without the swing factor mu_i
  T lag[kLegs][kLegs];       // psi_i - psi_j [cycles]
  /// beta = 0.5: the time phase is the angle, and the coupling target is the rotation
  /// R(2pi (psi_i - psi_j)) y_j (no atan2 and no trigonometry per pair).
  bool uniform;
  T rot_cos[kLegs][kLegs];  // cos(2pi (psi_i - psi_j)), when uniform
  T rot_sin[kLegs][kLegs];  // sin(2pi (psi_i - psi_j)), when uniform
};

/// The right-hand side of the CPG ODE (see the file comment). The coupling target of leg i from
/// leg j is the point of leg j's circle whose time phase is leg j's minus (psi_i - psi_j): for
/// beta = 0.5 that is R(2pi (psi_i - psi_j)) y_j; for beta != 0.5 the pull is toward the same
/// lag in time, not in angle, so the stance/swing speed difference of eq. 5.4 does not bias it.
template <typename T>
void derivative(const CpgModelT<T>& m, const StepCoefficients<T>& c, const T y1[kLegs],
                const T y2[kLegs], T d1[kLegs], T d2[kLegs]) {
  T tau[kLegs], radius[kLegs];
  for (int j = 0; j < kLegs && !c.uniform; ++j) {
    radius[j] = std::sqrt(y1[j] * y1[j] + y2[j] * y2[j]);
    T alpha = -std::atan2(y2[j], y1[j]);
    if (alpha < T(0)) {
      alpha += kTwoPi<T>;
    }
    tau[j] = time_phase(alpha, c.time_table);
  }
  for (int i = 0; i < kLegs; ++i) {
    // mu_i, "leg i scheduled to swing" (errata 11), as the same smooth step as eq. 5.4.
    const T mu = sigmoid(m.shape_sharpness * y2[i]);
    const T w = c.omega_stance * (T(1) - mu) + c.omega_swing * mu;  // eq. 5.4
    const T psi = c.reflex[i] * mu;                                 // eq. 5.2
    const T psi_w = T(1) + m.reflex_frequency_gain * psi;           // Psi_omega
    const T psi_m = T(1) - m.reflex_amplitude_gain * psi;           // Psi_M
    const T r2 = y1[i] * y1[i] + y2[i] * y2[i];
    const T g = m.convergence_rate_per_s * (psi_m * m.amplitude_sq - r2);
    T a1 = g * y1[i] + psi_w * w * y2[i];  // eq. 5.1
    T a2 = g * y2[i] - psi_w * w * y1[i];
    for (int j = 0; j < kLegs; ++j) {
      if (j == i) {
        continue;
      }
      if (c.uniform) {
        const T rx = c.rot_cos[i][j] * y1[j] - c.rot_sin[i][j] * y2[j];
        const T ry = c.rot_sin[i][j] * y1[j] + c.rot_cos[i][j] * y2[j];
        a1 += m.coupling_per_s * (rx - y1[i]);
        a2 += m.coupling_per_s * (ry - y2[i]);
        continue;
      }
      // The point of leg j's circle at time phase tau_j - lag: the unit-circle table at uniform
      // time phases, interpolated and normalised (angle error ~1e-5 rad at 128 cells).
      const T x = wrap01(tau[j] - c.lag[i][j]) * static_cast<T>(kShapeCells);
      int k = static_cast<int>(x);
      k = k < 0 ? 0 : (k >= kShapeCells ? kShapeCells - 1 : k);
      const T t = x - static_cast<T>(k);
      const T ux = c.unit_table[k][0] + t * (c.unit_table[k + 1][0] - c.unit_table[k][0]);
      const T uy = c.unit_table[k][1] + t * (c.unit_table[k + 1][1] - c.unit_table[k][1]);
      const T scale = radius[j] / std::sqrt(ux * ux + uy * uy);
      a1 += m.coupling_per_s * (scale * ux - y1[i]);
      a2 += m.coupling_per_s * (scale * uy - y2[i]);
    }
    d1[i] = a1;
    d2[i] = a2;
  }
}

}  // namespace detail

/// Stride frequency for a commanded speed and turn rate (section 5.2.1's omega_s = a_v v_c, made
/// affine and clamped so the robot still steps when it turns on the spot; errata 9) [Hz].
template <typename T>
T cpg_frequency_hz(const CpgModelT<T>& m, T speed_mps, T turn_rate_radps) {
  const T s = std::fabs(speed_mps) + m.turn_speed_radius_m * std::fabs(turn_rate_radps);
  T f = m.frequency_min_hz + m.frequency_per_speed_hz_per_mps * s;
  if (!(f >= m.frequency_min_hz)) {
    f = m.frequency_min_hz;
  }
  return f > m.frequency_max_hz ? m.frequency_max_hz : f;
}

/// The phase pattern psi (lag behind FL, cycles) and duty factor beta at a blend between the
/// gaits (0 = trot, 1 = walk). Smoothstep in the blend; each offset moves along its shorter way.
template <typename T>
void cpg_pattern(const CpgModelT<T>& m, T blend, T psi[kLegs], T& beta) {
  const T b = blend < T(0) ? T(0) : (blend > T(1) ? T(1) : blend);
  const T s = b * b * (T(3) - T(2) * b);
  for (int i = 0; i < kLegs; ++i) {
    const T from = m.phase_offset[0][i];
    psi[i] = detail::wrap01(from + s * detail::wrap_half(m.phase_offset[1][i] - from));
  }
  beta = m.duty_factor[0] + s * (m.duty_factor[1] - m.duty_factor[0]);
}

/// Phase of one oscillator: atan2(y2, y1) / 2pi in [0, 1).
template <typename T>
T cpg_phase(T y1, T y2) {
  return detail::wrap01(std::atan2(y2, y1) / detail::kTwoPi<T>);
}

/// Phase offsets of the four legs relative to FL, phi_i - phi_FL in [0, 1) (out[0] = 0).
template <typename T>
void cpg_phase_offsets(const CpgStateT<T>& s, T out[kLegs]) {
  const T p0 = cpg_phase(s.y1[0], s.y2[0]);
  for (int i = 0; i < kLegs; ++i) {
    out[i] = detail::wrap01(cpg_phase(s.y1[i], s.y2[i]) - p0);
  }
}

namespace detail {
/// The oscillator states of `gait`'s locked pattern with front-left at phase `phase_fl`, on the
/// limit cycle (no other state is touched: cpg_bound_state restarts with it without copying the
/// state's shaping tables onto the stack).
template <typename T>
void locked_pattern(const CpgModelT<T>& m, Gait gait, T phase_fl, T y1[kLegs], T y2[kLegs]) {
  const int g = static_cast<int>(gait);
  const T r = std::sqrt(m.amplitude_sq);
  for (int i = 0; i < kLegs; ++i) {
    const T th = kTwoPi<T> * (phase_fl + m.phase_offset[g][i]);
    y1[i] = r * std::cos(th);
    y2[i] = r * std::sin(th);
  }
}
}  // namespace detail

/// Puts the oscillators on the limit cycle in the locked pattern of `gait`, FL at phase
/// `phase_fl` [cycles]; clears the counters and caches. Call it on every new state before the
/// first cpg_update() (a state may then be overwritten with any y, e.g. a random start).
template <typename T>
void cpg_reset(const CpgModelT<T>& m, CpgStateT<T>& s, Gait gait, T phase_fl) {
  detail::locked_pattern(m, gait, phase_fl, s.y1, s.y2);
  s.blend = gait == Gait::kWalk ? T(1) : T(0);
  s.time_s = T(0);
  s.shape_beta = T(-1);
  s.shape_beta_eff = T(0.5);
  s.shape_scale = T(1);
  for (int k = 0; k <= kShapeCells; ++k) {
    s.shape_table[k] = static_cast<T>(k) / static_cast<T>(kShapeCells);
    const T a = detail::kTwoPi<T> * s.shape_table[k];
    s.shape_unit[k][0] = std::cos(a);
    s.shape_unit[k][1] = -std::sin(a);
  }
  s.rejected_inputs = 0;
  s.state_resets = 0;
}

/// Smooth support weight of leg `leg` `lead_cycles` ahead: 1 - sig(zeta y2) evaluated on the
/// oscillator state turned forward by lead_cycles (1 = stance, 0 = swing). Lets the trunk
/// controller move toward the next support polygon before a leg lifts.
template <typename T>
T cpg_support_weight(const CpgModelT<T>& m, const CpgStateT<T>& s, int leg, T lead_cycles) {
  // Clockwise turn by 2pi lead: angle theta - 2pi lead.
  const T a = -detail::kTwoPi<T> * lead_cycles;
  const T y2 = std::sin(a) * s.y1[leg] + std::cos(a) * s.y2[leg];
  return T(1) - detail::sigmoid(m.shape_sharpness * y2);
}

/// Eq. 5.2-5.3: the tipping direction eps_theta dot from the trunk rates (REP-103 body frame:
/// the trunk tips toward R_z(-pi/2) (omega - omega_ref), see docs/errata_resolutions.md) and the
/// reflex activation sig(w (T_i - c)) of each leg (without the swing factor mu_i), normalised so
/// that no disturbance gives exactly 0.
template <typename T>
void cpg_reflex(const CpgModelT<T>& m, const CpgInputT<T>& in, T eps_xy[2], T reflex[kLegs]) {
  const T ex = in.trunk_rate_radps[0] - in.trunk_rate_ref_radps[0];
  const T ey = in.trunk_rate_radps[1] - in.trunk_rate_ref_radps[1];
  eps_xy[0] = ey;  // R_z(-pi/2) (ex, ey) = (ey, -ex)
  eps_xy[1] = -ex;
  const T norm = std::sqrt(ex * ex + ey * ey);
  const T base = detail::sigmoid(-m.reflex_slope_s_per_rad * m.reflex_threshold_radps);
  for (int i = 0; i < kLegs; ++i) {
    T ux = in.foot_xy_m[i][0];
    T uy = in.foot_xy_m[i][1];
    T n = std::sqrt(ux * ux + uy * uy);
    if (!(n > T(1e-6))) {
      ux = m.hip_direction_xy[i][0];
      uy = m.hip_direction_xy[i][1];
      n = T(1);
    }
    // eq. 5.3: T_i = |eps| (1 + u_i . eps / |eps|) = |eps| + u_i . eps (no division by |eps|).
    const T t = norm + (ux * eps_xy[0] + uy * eps_xy[1]) / n;
    const T sg = detail::sigmoid(m.reflex_slope_s_per_rad * (t - m.reflex_threshold_radps));
    const T r = (sg - base) / (T(1) - base);
    reflex[i] = in.reflex_enabled ? (r > T(0) ? r : T(0)) : T(0);
  }
}

/// One step of dt seconds (eq. 5.1-5.4): validates the inputs (non-finite ones are counted and
/// replaced by zero), moves the gait blend, integrates with `substeps` RK4 steps, clamps the
/// state to max_radius, and fills `out`. A dt that is not finite and positive is rejected
/// (counted; the state is unchanged, `out` still describes it).
template <typename T>
void cpg_update(const CpgModelT<T>& m, CpgStateT<T>& s, const CpgInputT<T>& in, T dt,
                CpgOutputT<T>& out);

/// `out` for the present state without stepping (same fields as cpg_update fills).
template <typename T>
void cpg_output(const CpgModelT<T>& m, const CpgStateT<T>& s, const CpgInputT<T>& in,
                CpgOutputT<T>& out);

}  // namespace cpg
}  // namespace bluefoot

#include "bluefoot/cpg/cpg_update.h"
