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

/// f times the cycle time of the uncoupled eq. 5.4 oscillator on its limit cycle (radius
/// sqrt(Gamma)) with w_st = pi f / beta, w_sw = pi f / (1 - beta): 1 for a sharp switch.
/// Fixed 64-point midpoint rule over the forward angle (bounded loop).
template <typename T>
T cycle_time_scale(const CpgModelT<T>& m, T beta) {
  constexpr int kN = 64;
  const T r = std::sqrt(m.amplitude_sq);
  const T pi = T(0.5) * kTwoPi<T>;
  const T da = kTwoPi<T> / static_cast<T>(kN);
  T cycles = T(0);
  for (int k = 0; k < kN; ++k) {
    const T alpha = (static_cast<T>(k) + T(0.5)) * da;
    const T mu = sigmoid(-m.shape_sharpness * r * std::sin(alpha));  // y2 = -r sin(alpha)
    // w / f = pi ((1 - mu) / beta + mu / (1 - beta)); cycles += da / (w / f).
    cycles += da / (pi * ((T(1) - mu) / beta + mu / (T(1) - beta)));
  }
  return cycles;
}

template <typename T>
void fill_coefficients(const CpgModelT<T>& m, const CpgInputT<T>& in, T blend,
                       StepCoefficients<T>& c, T& frequency_hz, T& beta, T eps_xy[2]) {
  T psi[kLegs];
  cpg_pattern(m, blend, psi, beta);
  frequency_hz = cpg_frequency_hz(m, in.speed_mps, in.turn_rate_radps);
  // eq. 5.4 with the stance and swing halves timed so that the cycle lasts 1/f and the stance
  // half beta/f (the printed alpha omega_s / (1-alpha) omega_s give duty factor 1 - alpha and
  // period 4pi/omega_s at alpha = 0.5; docs/errata_resolutions.md).
  const T pi_f = T(0.5) * kTwoPi<T> * frequency_hz;
  c.omega_stance = pi_f / beta;
  c.omega_swing = pi_f / (T(1) - beta);
  // The smooth switch of eq. 5.4 shortens the cycle a little (the faster half leaks into the
  // slower one); scale both so the limit cycle lasts exactly 1/f.
  const T scale = cycle_time_scale(m, beta);
  c.omega_stance *= scale;
  c.omega_swing *= scale;
  cpg_reflex(m, in, eps_xy, c.reflex);
  c.beta = beta;
  for (int i = 0; i < kLegs; ++i) {
    for (int j = 0; j < kLegs; ++j) {
      c.lag[i][j] = psi[i] - psi[j];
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

template <typename T>
void cpg_output(const CpgModelT<T>& m, const CpgStateT<T>& s, const CpgInputT<T>& in,
                CpgOutputT<T>& out) {
  std::uint32_t ignored = 0;
  const CpgInputT<T> c_in = detail::sanitize_input(in, ignored);
  detail::StepCoefficients<T> c;
  T f, beta, eps[2];
  detail::fill_coefficients(m, c_in, s.blend, c, f, beta, eps);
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

  detail::StepCoefficients<T> c;
  T f, beta, eps[2];
  detail::fill_coefficients(m, c_in, s.blend, c, f, beta, eps);

  // Fixed-step RK4; the substep count is bounded so one update costs a known time.
  const int n = m.substeps < 1 ? 1 : (m.substeps > 64 ? 64 : m.substeps);
  const T h = dt / static_cast<T>(n);
  for (int k = 0; k < n; ++k) {
    detail::rk4_step(m, c, s.y1, s.y2, h);
  }
  s.time_s += dt;

  // Bounds: a non-finite state (impossible with finite inputs, kept as a guard) restarts the
  // locked pattern; a radius above max_radius is scaled back onto it.
  bool ok = true;
  for (int i = 0; i < kLegs; ++i) {
    ok = ok && detail::finite(s.y1[i]) && detail::finite(s.y2[i]);
  }
  if (!ok) {
    const std::uint32_t rejected = s.rejected_inputs;
    const std::uint32_t resets = s.state_resets + 1;
    const T t = s.time_s;
    const T blend = s.blend;
    cpg_reset(m, s, c_in.gait, T(0));
    s.rejected_inputs = rejected;
    s.state_resets = resets;
    s.time_s = t;
    s.blend = blend;
  }
  for (int i = 0; i < kLegs; ++i) {
    const T r = std::sqrt(s.y1[i] * s.y1[i] + s.y2[i] * s.y2[i]);
    if (r > m.max_radius) {
      s.y1[i] *= m.max_radius / r;
      s.y2[i] *= m.max_radius / r;
    }
  }
  detail::fill_output(m, s, c, f, beta, eps, out);
}

}  // namespace cpg
}  // namespace bluefoot
