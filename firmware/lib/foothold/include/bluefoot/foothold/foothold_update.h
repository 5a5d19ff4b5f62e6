// foothold_reset() and foothold_update() (declared in foothold.h).
#pragma once

#include <cmath>

#include "bluefoot/foothold/foothold.h"

namespace bluefoot {
namespace foothold {
namespace detail {

template <typename T>
T sanitize(T x, T fallback, std::uint32_t& rejected) {
  if (std::isfinite(x)) {
    return x;
  }
  ++rejected;
  return fallback;
}

template <typename T>
T clamp_abs(T x, T limit) {
  return x > limit ? limit : (x < -limit ? -limit : x);
}

template <typename T>
T clamp01(T x) {
  return x < T(0) ? T(0) : (x > T(1) ? T(1) : x);
}

template <typename T>
bool finite3(const Vec3T<T>& v) {
  return std::isfinite(v(0)) && std::isfinite(v(1)) && std::isfinite(v(2));
}

/// Rotation of a horizontal vector by yaw.
template <typename T>
Vec3T<T> yaw_rotate(T yaw, const Vec3T<T>& v) {
  const T c = std::cos(yaw), s = std::sin(yaw);
  return Vec3T<T>(c * v(0) - s * v(1), s * v(0) + c * v(1), v(2));
}

/// The inputs with every non-finite or invalid value replaced (and counted), speeds clamped.
template <typename T>
FootholdInputT<T> sanitize_input(const FootholdModelT<T>& m, const FootholdInputT<T>& in,
                                 std::uint32_t& rejected) {
  FootholdInputT<T> c = in;
  c.velocity_mps[0] = sanitize(in.velocity_mps[0], T(0), rejected);
  c.velocity_mps[1] = sanitize(in.velocity_mps[1], T(0), rejected);
  const T v =
      std::sqrt(c.velocity_mps[0] * c.velocity_mps[0] + c.velocity_mps[1] * c.velocity_mps[1]);
  if (v > m.max_speed_mps) {
    c.velocity_mps[0] *= m.max_speed_mps / v;
    c.velocity_mps[1] *= m.max_speed_mps / v;
  }
  c.turn_rate_radps =
      clamp_abs(sanitize(in.turn_rate_radps, T(0), rejected), m.max_turn_rate_radps);
  for (int i = 0; i < kLegs; ++i) {
    c.lift[i] = clamp01(sanitize(in.lift[i], T(0), rejected));
    c.swing_progress[i] = clamp01(sanitize(in.swing_progress[i], T(0), rejected));
    // At most a whole stride ahead; negative or non-finite: the foothold of the moment.
    const T ttd = sanitize(in.time_to_touchdown_s[i], T(0), rejected);
    c.time_to_touchdown_s[i] = ttd < T(0) ? T(0) : (ttd > T(2) ? T(2) : ttd);
    if (c.external_valid[i] && !finite3(in.external_foothold_m[i])) {
      ++rejected;
      c.external_valid[i] = false;
    }
  }
  c.stance_time_s = sanitize(in.stance_time_s, T(0), rejected);
  if (c.stance_time_s < T(0)) {
    ++rejected;
    c.stance_time_s = T(0);
  }
  c.disturbance_xy_radps[0] = sanitize(in.disturbance_xy_radps[0], T(0), rejected);
  c.disturbance_xy_radps[1] = sanitize(in.disturbance_xy_radps[1], T(0), rejected);
  // h_P: unit, pointing up; anything else (zero, NaN, more than ~84 deg from vertical) is +z.
  const T n = finite3(in.ground_normal) ? in.ground_normal.norm() : T(0);
  if (n > T(0) && in.ground_normal(2) / n > T(0.1)) {
    c.ground_normal = in.ground_normal / n;
  } else {
    if (!(in.ground_normal.squaredNorm() == T(0))) {
      ++rejected;
    }
    c.ground_normal = Vec3T<T>(T(0), T(0), T(1));
  }
  return c;
}

/// Orthogonal projection of x onto the plane through p with unit normal n.
template <typename T>
Vec3T<T> project_point(const Vec3T<T>& x, const Vec3T<T>& p, const Vec3T<T>& n) {
  return x - n.dot(x - p) * n;
}

template <typename T>
void fill_output(const FootholdStateT<T>& s, const Vec3T<T> target[kLegs], T step_height,
                 const Vec3T<T>& n, FootholdOutputT<T>& out) {
  for (int i = 0; i < kLegs; ++i) {
    out.foot_m[i] = s.foot_m[i] + s.height_m[i] * n;
    out.virtual_foothold_m[i] = target[i];
  }
  out.step_height_m = step_height;
  out.body_m = s.body_m;
  out.yaw_rad = s.yaw_rad;
  out.ground_normal = n;
}

}  // namespace detail

/// The controller's own virtual foothold of `leg` t seconds ahead (eq. 5.7 run forward by t from
/// state `s` at body velocity v_b and turn rate w), before the projection onto the ground plane.
template <typename T>
Vec3T<T> foothold_own_foothold(const FootholdModelT<T>& m, const FootholdStateT<T>& s,
                               const Vec3T<T>& v_b, T w, T t, int leg) {
  // Along the arc of eq. 5.7: midpoint heading of the interval, as for the body.
  const Vec3T<T> ahead = s.body_m + t * detail::yaw_rotate(s.yaw_rad + T(0.5) * w * t, v_b);
  return ahead + detail::yaw_rotate(s.yaw_rad + w * t, m.nominal_foot_m[leg]);
}

template <typename T>
void foothold_reset(const FootholdModelT<T>& m, FootholdStateT<T>& s) {
  s.body_m = Vec3T<T>::Zero();
  s.yaw_rad = T(0);
  for (int i = 0; i < kLegs; ++i) {
    s.foot_m[i] = m.nominal_foot_m[i];
    s.foot_velocity_mps[i] = Vec3T<T>::Zero();
    s.height_m[i] = T(0);
    s.ground_height_m[i] = T(0);
    s.swing_height_m[i] = foothold_step_height_m(m, T(0), T(0));
    s.liftoff_m[i] = s.foot_m[i];
    s.guide_m[i] = s.foot_m[i];
    s.swing[i] = false;
    s.landed_early[i] = false;
  }
  s.origin_m = Vec3T<T>::Zero();
  s.early_touchdowns = 0;
  s.rejected_inputs = 0;
}

template <typename T>
void foothold_update(const FootholdModelT<T>& m, FootholdStateT<T>& s, const FootholdInputT<T>& raw,
                     T dt, FootholdOutputT<T>& out) {
  const FootholdInputT<T> in = detail::sanitize_input(m, raw, s.rejected_inputs);
  const Vec3T<T>& n = in.ground_normal;
  const Vec3T<T> v_b(in.velocity_mps[0], in.velocity_mps[1], T(0));
  const T speed = std::sqrt(v_b(0) * v_b(0) + v_b(1) * v_b(1));
  const T height = foothold_step_height_m(m, speed, in.turn_rate_radps);
  const bool dt_ok = dt > T(0) && std::isfinite(dt);
  if (!dt_ok) {
    ++s.rejected_inputs;
  }
  const T h = dt_ok ? dt : T(0);

  // eq. 5.7: the virtual body advances at R(yaw) v_c (midpoint heading), climbing along the
  // ground plane, and turns at omega_c.
  const T w = in.turn_rate_radps;
  Vec3T<T> v_w = detail::yaw_rotate(s.yaw_rad + T(0.5) * w * h, v_b);
  v_w(2) = -(n(0) * v_w(0) + n(1) * v_w(1)) / n(2);
  s.body_m += h * v_w;
  s.yaw_rad = std::remainder(s.yaw_rad + w * h, static_cast<T>(6.283185307179586));

  // The virtual foothold: the virtual foot t_l ahead (eq. 5.7 run forward by t_l), on the plane,
  // as it will be at the foot's touch-down (t_r from now): eq. 5.7 run forward by t_r + t_l.
  const T t_lead = m.stride_lead * T(0.5) * in.stance_time_s;
  Vec3T<T> target[kLegs];
  for (int i = 0; i < kLegs; ++i) {
    const T t = t_lead + (in.swing[i] ? in.time_to_touchdown_s[i] : T(0));
    // Along the arc of eq. 5.7: midpoint heading of the interval, as for the body above. (The
    // formula of foothold_own_foothold, kept inline: called, it changed the float32 results on
    // the Cortex-R4F, qemu.motion_brain.vs_host.)
    const Vec3T<T> ahead = s.body_m + t * detail::yaw_rotate(s.yaw_rad + T(0.5) * w * t, v_b);
    const Vec3T<T> p =
        in.external_valid[i]
            ? in.external_foothold_m[i]
            : Vec3T<T>(ahead + detail::yaw_rotate(s.yaw_rad + w * t, m.nominal_foot_m[i]));
    target[i] = detail::project_point(p, s.body_m, n);
  }

  // eq. 5.8 in the disturbance direction: eps in W (body frame turned by the heading).
  const Vec3T<T> eps_w = detail::yaw_rotate(
      s.yaw_rad, Vec3T<T>(in.disturbance_xy_radps[0], in.disturbance_xy_radps[1], T(0)));
  const T k = m.attraction_per_s2;
  const T b = m.damping_per_s;
  for (int i = 0; i < kLegs && dt_ok; ++i) {
    // Stopping: a foot on the ground stays there; a foot in the air finishes its swing.
    const bool swing = in.swing[i] && !(in.stop_stepping && !s.swing[i]);
    if (swing && !s.swing[i]) {
      // Lift-off: the swing starts from rest at the height the foot stood at.
      s.ground_height_m[i] = s.height_m[i];
      s.swing_height_m[i] = height;
      s.foot_velocity_mps[i] = Vec3T<T>::Zero();
      s.landed_early[i] = false;
      s.liftoff_m[i] = s.foot_m[i];
      s.guide_m[i] = s.foot_m[i];
    }
    if (!swing) {
      // Stance: the foot is on the ground and does not move. At the scheduled touch-down it is
      // put on the plane (the last swing sample is a few mm above it), unless it already
      // stands on something it touched early.
      if (s.swing[i] && !s.landed_early[i]) {
        s.height_m[i] = T(0);
      }
      s.foot_velocity_mps[i] = Vec3T<T>::Zero();
      s.landed_early[i] = false;
    } else if (!s.landed_early[i] && in.contacts_valid && in.contact[i] &&
               in.swing_progress[i] >= m.early_touchdown_progress) {
      // Unexpected touch-down: the foot stays where it touched; this is its foothold now.
      s.landed_early[i] = true;
      ++s.early_touchdowns;
      s.foot_velocity_mps[i] = Vec3T<T>::Zero();
    } else if (!s.landed_early[i]) {
      // The attracting point: the foothold itself (eq. 5.8 as printed), or a guide point that
      // travels there from the lift-off point along a cycloid (zero speed at both ends), the
      // damping acting on the velocity relative to it. Pulled at full gain from lift-off, a
      // foot still near the ground is dragged forward: measured in SIL, docs/gait.md.
      Vec3T<T> guide = target[i];
      Vec3T<T> guide_v = Vec3T<T>::Zero();
      if (m.guide_fraction > T(0)) {
        const T u = detail::clamp01(in.swing_progress[i] / m.guide_fraction);
        const T x = u - std::sin(T(6.283185307179586) * u) / T(6.283185307179586);
        guide = s.liftoff_m[i] + x * (target[i] - s.liftoff_m[i]);
        guide_v = (guide - s.guide_m[i]) / h;
      }
      s.guide_m[i] = guide;
      // Implicit Euler of p'' = P(k (g - p) + b (g' - p') + a_eps eps): stable for any dt.
      const Vec3T<T> f = k * (guide - s.foot_m[i]) + b * guide_v + m.disturbance_gain * eps_w;
      const Vec3T<T> f_p = f - n.dot(f) * n;
      Vec3T<T> v = (s.foot_velocity_mps[i] + h * f_p) / (T(1) + h * b + h * h * k);
      v -= n.dot(v) * n;
      s.foot_velocity_mps[i] = v;
      s.foot_m[i] = detail::project_point(Vec3T<T>(s.foot_m[i] + h * v), s.body_m, n);
      // eq. 5.9, integrated: from the lift-off height down to the plane, plus the step.
      const T p = in.swing_progress[i];
      s.height_m[i] = (T(1) - p) * s.ground_height_m[i] + s.swing_height_m[i] * in.lift[i];
    }
    if (s.landed_early[i]) {
      target[i] = s.foot_m[i] + s.height_m[i] * n;  // the virtual foothold resets to the contact
    }
    s.swing[i] = swing;
  }

  // Re-centre W on the virtual body (translation only): bounded coordinates for float32.
  if (s.body_m.norm() > m.recenter_distance_m) {
    const Vec3T<T> shift = s.body_m;
    s.body_m -= shift;
    for (int i = 0; i < kLegs; ++i) {
      s.foot_m[i] -= shift;
      s.liftoff_m[i] -= shift;
      s.guide_m[i] -= shift;
      target[i] -= shift;
    }
    s.origin_m += shift;
  }
  detail::fill_output(s, target, height, n, out);
}

}  // namespace foothold
}  // namespace bluefoot
