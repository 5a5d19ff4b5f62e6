// cpg_update() and cpg_output() (declared in cpg.h): input checks, gait blend, RK4, bounds.
#pragma once

#include <cmath>

#include "bluefoot/cpg/cpg.h"

namespace bluefoot {
namespace cpg {
namespace detail {

// A non-finite input counts as a rejection and becomes `fallback`.
template <typename T>
T sanitize(T x, T fallback, std::uint32_t& rejected) {
  if (finite(x)) {
    return x;
  }
  ++rejected;
  return fallback;
}

template <typename T>
CpgInputT<T> sanitize_input(const CpgInputT<T>& in, std::uint32_t& rejected) {
  CpgInputT<T> c = in;
  c.speed_mps = sanitize(in.speed_mps, T(0), rejected);
  c.turn_rate_radps = sanitize(in.turn_rate_radps, T(0), rejected);
  if (in.gait != Gait::kTrot && in.gait != Gait::kWalk) {
    ++rejected;
    c.gait = Gait::kTrot;
  }
  for (int k = 0; k < 2; ++k) {
    c.trunk_rate_radps[k] = sanitize(in.trunk_rate_radps[k], T(0), rejected);
    c.trunk_rate_ref_radps[k] = sanitize(in.trunk_rate_ref_radps[k], T(0), rejected);
  }
  for (int i = 0; i < kLegs; ++i) {
    for (int k = 0; k < 2; ++k) {
      c.foot_xy_m[i][k] = sanitize(in.foot_xy_m[i][k], T(0), rejected);
    }
  }
  return c;
}

/// The uncoupled eq. 5.4 oscillator on its limit cycle (radius sqrt(Gamma)) with
/// w_st = pi f / beta_e, w_sw = pi f / (1 - beta_e): f times the time of each of the kShapeCells
/// cells of forward angle (midpoint rule), their total, and the part with y2 <= 0.
template <typename T>
void cycle_times(const CpgModelT<T>& m, T beta_e, T* cell, T& total, T& stance) {
  const T r = std::sqrt(m.amplitude_sq);
  const T pi = T(0.5) * kTwoPi<T>;
  const T da = kTwoPi<T> / static_cast<T>(kShapeCells);
  total = T(0);
  stance = T(0);
  for (int k = 0; k < kShapeCells; ++k) {
    const T alpha = (static_cast<T>(k) + T(0.5)) * da;
    const T mu = sigmoid(-m.shape_sharpness * r * std::sin(alpha));  // y2 = -r sin(alpha)
    // w / f = pi ((1 - mu) / beta_e + mu / (1 - beta_e)); time += da / w.
    cell[k] = da / (pi * ((T(1) - mu) / beta_e + mu / (T(1) - beta_e)));
    total += cell[k];
    stance += k < kShapeCells / 2 ? cell[k] : T(0);  // alpha in (0, pi): y2 < 0
  }
}

/// The smooth switch of eq. 5.4 lets each half's speed leak into the other: the cycle gets
/// shorter and the stance fraction moves toward 0.5. Finds the beta_e whose stance fraction is
/// beta (fixed-point iteration, 4 rounds), the scale that makes the cycle last 1/f, and the
/// time-phase table of that cycle.
template <typename T>
void duty_shaping(const CpgModelT<T>& m, T beta, T& beta_e, T& scale, T table[kShapeCells + 1],
                  T unit[kShapeCells + 1][2]) {
  T cell[kShapeCells];
  beta_e = beta;
  T total = T(1), stance = beta;
  for (int it = 0; it < 4; ++it) {
    cycle_times(m, beta_e, cell, total, stance);
    beta_e += beta - stance / total;
    beta_e = beta_e < T(0.02) ? T(0.02) : (beta_e > T(0.98) ? T(0.98) : beta_e);
  }
  cycle_times(m, beta_e, cell, total, stance);
  scale = total;
  table[0] = T(0);
  for (int k = 0; k < kShapeCells; ++k) {
    table[k + 1] = table[k] + cell[k] / total;
  }
  table[kShapeCells] = T(1);
  for (int k = 0; k <= kShapeCells; ++k) {
    const T a = k == kShapeCells
                    ? kTwoPi<T>
                    : forward_angle(static_cast<T>(k) / static_cast<T>(kShapeCells), table);
    unit[k][0] = std::cos(a);
    unit[k][1] = -std::sin(a);
  }
}

template <typename T>
void fill_coefficients(const CpgModelT<T>& m, const CpgInputT<T>& in, T blend, T beta_e, T scale,
                       const T* table, const T (*unit)[2], StepCoefficients<T>& c, T& frequency_hz,
                       T& beta, T eps_xy[2]) {
  T psi[kLegs];
  cpg_pattern(m, blend, psi, beta);
  frequency_hz = cpg_frequency_hz(m, in.speed_mps, in.turn_rate_radps);
  // eq. 5.4 with the stance and swing halves timed so that the cycle lasts 1/f and the stance
  // half beta/f (the printed alpha omega_s / (1-alpha) omega_s give duty factor 1 - alpha and
  // period 4pi/omega_s at alpha = 0.5; docs/errata_resolutions.md).
  // beta_e and scale (duty_shaping) correct for the smooth switch: stance fraction beta, cycle 1/f.
  const T pi_f = T(0.5) * kTwoPi<T> * frequency_hz * scale;
  c.omega_stance = pi_f / beta_e;
  c.omega_swing = pi_f / (T(1) - beta_e);
  c.time_table = table;
  c.unit_table = unit;
  cpg_reflex(m, in, eps_xy, c.reflex);
  c.uniform = std::fabs(beta_e - T(0.5)) < T(1e-6);  // the shaping in use is the identity map
  for (int i = 0; i < kLegs; ++i) {
    for (int j = 0; j < kLegs; ++j) {
      c.lag[i][j] = psi[i] - psi[j];
      c.rot_cos[i][j] = std::cos(kTwoPi<T> * c.lag[i][j]);
      c.rot_sin[i][j] = std::sin(kTwoPi<T> * c.lag[i][j]);
    }
  }
}

template <typename T>
void rk4_step(const CpgModelT<T>& m, const StepCoefficients<T>& c, T y1[kLegs], T y2[kLegs], T h) {
  T k1a[kLegs], k1b[kLegs], k2a[kLegs], k2b[kLegs], k3a[kLegs], k3b[kLegs], k4a[kLegs], k4b[kLegs],
      ta[kLegs], tb[kLegs];
  derivative(m, c, y1, y2, k1a, k1b);
  for (int i = 0; i < kLegs; ++i) {
    ta[i] = y1[i] + T(0.5) * h * k1a[i];
    tb[i] = y2[i] + T(0.5) * h * k1b[i];
  }
  derivative(m, c, ta, tb, k2a, k2b);
  for (int i = 0; i < kLegs; ++i) {
    ta[i] = y1[i] + T(0.5) * h * k2a[i];
    tb[i] = y2[i] + T(0.5) * h * k2b[i];
  }
  derivative(m, c, ta, tb, k3a, k3b);
  for (int i = 0; i < kLegs; ++i) {
    ta[i] = y1[i] + h * k3a[i];
    tb[i] = y2[i] + h * k3b[i];
  }
  derivative(m, c, ta, tb, k4a, k4b);
  for (int i = 0; i < kLegs; ++i) {
    y1[i] += h / T(6) * (k1a[i] + T(2) * k2a[i] + T(2) * k3a[i] + k4a[i]);
    y2[i] += h / T(6) * (k1b[i] + T(2) * k2b[i] + T(2) * k3b[i] + k4b[i]);
  }
}

template <typename T>
void fill_output(const CpgModelT<T>& m, const CpgStateT<T>& s, const StepCoefficients<T>& c,
                 T frequency_hz, T beta, const T eps_xy[2], CpgOutputT<T>& out) {
  const T amp = std::sqrt(m.amplitude_sq);
  for (int i = 0; i < kLegs; ++i) {
    out.y1[i] = s.y1[i];
    out.y2[i] = s.y2[i];
    out.phase[i] = cpg_phase(s.y1[i], s.y2[i]);
    out.swing[i] = s.y2[i] > T(0);
    out.lift[i] = out.swing[i] ? s.y2[i] / amp : T(0);
    out.swing_progress[i] =
        out.swing[i] ? T(0.5) * (T(1) + std::cos(kTwoPi<T> * out.phase[i])) : T(0);
    out.reflex[i] = out.swing[i] ? c.reflex[i] : T(0);
  }
  out.disturbance_xy_radps[0] = eps_xy[0];
  out.disturbance_xy_radps[1] = eps_xy[1];
  out.frequency_hz = frequency_hz;
  out.period_s = T(1) / frequency_hz;
  out.duty_factor = beta;
  out.stance_time_s = beta * out.period_s;
  out.amplitude = amp;
  out.blend = s.blend;
}

}  // namespace detail

/// Bounds of the state: a non-finite state (impossible with finite inputs, kept as a guard) or
/// one with every radius below min_radius (the origin, the network's only equilibrium besides
/// the gait) restarts the locked pattern of `gait` (counted in state_resets); a radius above
/// max_radius is scaled back.
template <typename T>
void cpg_bound_state(const CpgModelT<T>& m, Gait gait, CpgStateT<T>& s) {
  bool ok = true;
  bool near_origin = true;
  for (int i = 0; i < kLegs; ++i) {
    ok = ok && detail::finite(s.y1[i]) && detail::finite(s.y2[i]);
    near_origin =
        near_origin && s.y1[i] * s.y1[i] + s.y2[i] * s.y2[i] < m.min_radius * m.min_radius;
  }
  if (!ok || near_origin) {
    detail::locked_pattern(m, gait, T(0), s.y1, s.y2);
    ++s.state_resets;
  }
  for (int i = 0; i < kLegs; ++i) {
    const T r = std::sqrt(s.y1[i] * s.y1[i] + s.y2[i] * s.y2[i]);
    if (r > m.max_radius) {
      s.y1[i] *= m.max_radius / r;
      s.y2[i] *= m.max_radius / r;
    }
  }
}

template <typename T>
void cpg_output(const CpgModelT<T>& m, const CpgStateT<T>& s, const CpgInputT<T>& in,
                CpgOutputT<T>& out) {
  std::uint32_t ignored = 0;
  const CpgInputT<T> c_in = detail::sanitize_input(in, ignored);
  // The output needs the frequency, the duty factor and the reflexes, not the shaping (which
  // only times the integration): the state's cached shaping is passed as it is, so no table is
  // built on the stack (the RM48 image's stack path runs through here).
  detail::StepCoefficients<T> c;
  T f, beta, eps[2];
  detail::fill_coefficients(m, c_in, s.blend, s.shape_beta_eff, s.shape_scale, s.shape_table,
                            s.shape_unit, c, f, beta, eps);
  detail::fill_output(m, s, c, f, beta, eps, out);
}

template <typename T>
void cpg_update(const CpgModelT<T>& m, CpgStateT<T>& s, const CpgInputT<T>& in, T dt,
                CpgOutputT<T>& out) {
  const CpgInputT<T> c_in = detail::sanitize_input(in, s.rejected_inputs);
  if (!(dt > T(0)) || !detail::finite(dt)) {
    ++s.rejected_inputs;
    cpg_output(m, s, c_in, out);
    return;
  }
  // Gait change: the blend runs toward 0 (trot) or 1 (walk) in gait_blend_time_s.
  const T goal = c_in.gait == Gait::kWalk ? T(1) : T(0);
  const T rate = m.gait_blend_time_s > T(0) ? dt / m.gait_blend_time_s : T(1);
  if (s.blend < goal) {
    s.blend = s.blend + rate > goal ? goal : s.blend + rate;
  } else if (s.blend > goal) {
    s.blend = s.blend - rate < goal ? goal : s.blend - rate;
  }

  // The duty-factor shaping is recomputed only when beta changes: during a gait change in steps
  // of kShapeBetaStep (the shaping of the nearest step is used), and exactly at its end.
  T psi[kLegs], beta;
  cpg_pattern(m, s.blend, psi, beta);
  const bool settled = s.blend == T(0) || s.blend == T(1);
  if (!(beta == s.shape_beta) &&
      (settled || !(std::fabs(beta - s.shape_beta) < T(kShapeBetaStep)))) {
    detail::duty_shaping(m, beta, s.shape_beta_eff, s.shape_scale, s.shape_table, s.shape_unit);
    s.shape_beta = beta;
  }
  detail::StepCoefficients<T> c;
  T f, eps[2];
  detail::fill_coefficients(m, c_in, s.blend, s.shape_beta_eff, s.shape_scale, s.shape_table,
                            s.shape_unit, c, f, beta, eps);

  // A state beyond max_radius (or not finite) is brought back before it is integrated.
  cpg_bound_state(m, c_in.gait, s);

  // Fixed-step RK4; the substep count is bounded so one update costs a known time.
  const int n = m.substeps < 1 ? 1 : (m.substeps > 64 ? 64 : m.substeps);
  const T h = dt / static_cast<T>(n);
  for (int k = 0; k < n; ++k) {
    detail::rk4_step(m, c, s.y1, s.y2, h);
  }
  s.time_s += dt;

  cpg_bound_state(m, c_in.gait, s);
  detail::fill_output(m, s, c, f, beta, eps, out);
}

}  // namespace cpg
}  // namespace bluefoot
