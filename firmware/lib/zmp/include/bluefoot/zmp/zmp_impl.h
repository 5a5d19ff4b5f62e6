// Implementations of the functions declared in zmp.h.
#pragma once

#include <cmath>

#include "bluefoot/zmp/zmp.h"

namespace bluefoot {
namespace zmp {
namespace detail {

template <typename T>
bool finite3(const Vec3T<T>& v) {
  return std::isfinite(v(0)) && std::isfinite(v(1)) && std::isfinite(v(2));
}

template <typename T>
T clamp01(T x) {
  return x < T(0) ? T(0) : (x > T(1) ? T(1) : x);
}

// exp() with its argument capped: the workspace force saturates instead of overflowing.
template <typename T>
T capped_exp(T x) {
  return std::exp(x > T(20) ? T(20) : x);
}

// Distance from p to the segment a-b in the horizontal plane.
template <typename T>
T segment_distance(const Vec3T<T>& a, const Vec3T<T>& b, const Vec3T<T>& p) {
  const T dx = b(0) - a(0), dy = b(1) - a(1);
  const T l2 = dx * dx + dy * dy;
  T t = l2 > T(0) ? ((p(0) - a(0)) * dx + (p(1) - a(1)) * dy) / l2 : T(0);
  t = clamp01(t);
  const T ex = a(0) + t * dx - p(0), ey = a(1) + t * dy - p(1);
  return std::sqrt(ex * ex + ey * ey);
}

}  // namespace detail

template <typename T>
Vec3T<T> zmp_static(const RobotModel& robot, const TrunkPoseT<T>& trunk, const T q_rad[kJointCount],
                    const T support_weight[kLegs], const Vec3T<T>& gravity_dir,
                    const Vec3T<T>& plane_point, const Vec3T<T>& plane_normal, Vec3T<T>* cog_out) {
  LegMassPointsT<T> legs[kLegs];
  T mu[kLegs];
  for (int i = 0; i < kLegs; ++i) {
    leg_mass_points_world<T>(robot, i, trunk, q_rad + kJointsPerLeg * i, legs[i]);
    mu[i] = detail::clamp01(support_weight[i]);
  }
  // eq. 5.11 over the trunk and the supporting part of each leg.
  const T m_b = static_cast<T>(robot.point_masses.trunk_kg);
  Vec3T<T> moment = m_b * trunk_mass_point_world<T>(robot, trunk);
  Vec3T<T> moment_all = moment;
  T m_s = m_b, m_t = m_b;
  for (int i = 0; i < kLegs; ++i) {
    for (int k = 0; k < kLegMassPoints; ++k) {
      moment += mu[i] * legs[i].mass_kg[k] * legs[i].position_m[k];
      moment_all += legs[i].mass_kg[k] * legs[i].position_m[k];
      m_s += mu[i] * legs[i].mass_kg[k];
      m_t += legs[i].mass_kg[k];
    }
  }
  const Vec3T<T> p_s = moment / m_s;
  if (cog_out != nullptr) {
    *cog_out = moment_all / m_t;
  }
  // eq. 5.10: moment of the swinging legs' weights about p_s (|g| cancels in eq. 5.12).
  Vec3T<T> tau = Vec3T<T>::Zero();
  for (int i = 0; i < kLegs; ++i) {
    for (int k = 0; k < kLegMassPoints; ++k) {
      tau += ((T(1) - mu[i]) * legs[i].mass_kg[k]) *
             gravity_dir.cross(Vec3T<T>(legs[i].position_m[k] - p_s));
    }
  }
  // eq. 5.12 (errata 12): offset = -(g^ x tau) / m_T; then along g onto the plane.
  const Vec3T<T> p = p_s - gravity_dir.cross(tau) / m_t;
  const T along = plane_normal.dot(gravity_dir);
  const T t =
      std::fabs(along) > T(1e-6) ? plane_normal.dot(Vec3T<T>(plane_point - p)) / along : T(0);
  return p + t * gravity_dir;
}

template <typename T>
Vec3T<T> zmp_support_center(const Vec3T<T> feet[kLegs], const T support_weight[kLegs]) {
  Vec3T<T> sum = Vec3T<T>::Zero(), all = Vec3T<T>::Zero();
  T w = T(0);
  for (int i = 0; i < kLegs; ++i) {
    const T wi = detail::clamp01(support_weight[i]);
    sum += wi * feet[i];
    all += feet[i];
    w += wi;
  }
  return w > T(1e-3) ? Vec3T<T>(sum / w) : Vec3T<T>(all / T(kLegs));
}

template <typename T>
T zmp_support_margin(const Vec3T<T> feet[kLegs], const T support_weight[kLegs], T threshold,
                     const Vec3T<T>& p, int* feet_used) {
  Vec3T<T> poly[kLegs];
  int n = 0;
  for (int i = 0; i < kLegs; ++i) {
    if (support_weight[i] > threshold) {
      poly[n++] = feet[i];
    }
  }
  if (feet_used != nullptr) {
    *feet_used = n;
  }
  if (n == 0) {
    return -T(1);  // no support at all: a fixed, clearly negative margin [m]
  }
  if (n == 1) {
    return -detail::segment_distance(poly[0], poly[0], p);
  }
  if (n == 2) {
    return -detail::segment_distance(poly[0], poly[1], p);
  }
  // Counter-clockwise polygon: the signed distance is the smallest distance to an edge's line,
  // positive on the left of every edge; outside, the distance to the nearest edge, negative.
  T inside = T(1e9);
  T outside = T(1e9);
  bool is_inside = true;
  for (int k = 0; k < n; ++k) {
    const Vec3T<T>& a = poly[k];
    const Vec3T<T>& b = poly[(k + 1) % n];
    const T dx = b(0) - a(0), dy = b(1) - a(1);
    const T len = std::sqrt(dx * dx + dy * dy);
    const T side = len > T(0) ? (dx * (p(1) - a(1)) - dy * (p(0) - a(0))) / len : T(0);
    if (side < T(0)) {
      is_inside = false;
    }
    inside = side < inside ? side : inside;
    const T d = detail::segment_distance(a, b, p);
    outside = d < outside ? d : outside;
  }
  return is_inside ? inside : -outside;
}

template <typename T>
void zmp_reach_force(const ZmpModelT<T>& m, const RobotModel& robot, const TrunkPoseT<T>& trunk,
                     const Vec3T<T> feet[kLegs], T force_xy[2]) {
  force_xy[0] = force_xy[1] = T(0);
  for (int i = 0; i < kLegs; ++i) {
    const Vec3T<T> hip = hip_transform<T>(robot, i, trunk).position_m;
    const T rx = feet[i](0) - hip(0), ry = feet[i](1) - hip(1);
    const T r = std::sqrt(rx * rx + ry * ry);
    if (!(r > T(1e-6))) {
      continue;  // foot under the hip axis: no direction (and far inside r_min's push anyway)
    }
    const T mag =
        m.reach_gain_mps2 * (detail::capped_exp(m.reach_sharpness_per_m * (r - m.reach_max_m)) -
                             detail::capped_exp(m.reach_sharpness_per_m * (m.reach_min_m - r)));
    force_xy[0] += mag * rx / r;
    force_xy[1] += mag * ry / r;
  }
}

template <typename T>
void zmp_update(const ZmpModelT<T>& m, const RobotModel& robot, ZmpStateT<T>& s,
                const ZmpInputT<T>& in, T dt, ZmpOutputT<T>& out) {
  bool ok = dt > T(0) && std::isfinite(dt) && detail::finite3(in.trunk.position_m) &&
            detail::finite3(in.trunk.rpy_rad) && detail::finite3(in.gravity_dir) &&
            (!in.target_valid || detail::finite3(in.target_m));
  for (int k = 0; k < kJointCount; ++k) {
    ok = ok && std::isfinite(in.q_rad[k]);
  }
  T w[kLegs];
  for (int i = 0; i < kLegs; ++i) {
    ok = ok && detail::finite3(in.foot_m[i]) && std::isfinite(in.support_weight[i]);
    w[i] = std::isfinite(in.support_weight[i]) ? detail::clamp01(in.support_weight[i]) : T(0);
  }
  out.offset_m[0] = s.offset_m[0];
  out.offset_m[1] = s.offset_m[1];
  if (!ok) {
    ++s.rejected_inputs;
    return;
  }
  const T gn = in.gravity_dir.norm();
  const Vec3T<T> g = gn > T(0.5) ? Vec3T<T>(in.gravity_dir / gn) : Vec3T<T>(T(0), T(0), T(-1));

  // Support plane: through the support centre, perpendicular to gravity.
  const Vec3T<T> center = zmp_support_center<T>(in.foot_m, w);
  out.zmp_m = zmp_static<T>(robot, in.trunk, in.q_rad, w, g, center, Vec3T<T>(-g), &out.cog_m);
  out.target_m = in.target_valid ? in.target_m : center;
  out.support_margin_m =
      zmp_support_margin<T>(in.foot_m, w, m.support_threshold, out.zmp_m, &out.support_feet);
  zmp_reach_force<T>(m, robot, in.trunk, in.foot_m, out.reach_force_mps2);

  // eq. 5.13 with damping, implicit in the damping (stable for any dt), bounded offset.
  for (int k = 0; k < 2; ++k) {
    const T f = m.gain_per_s2 * (out.target_m(k) - out.zmp_m(k)) + out.reach_force_mps2[k];
    s.velocity_mps[k] = (s.velocity_mps[k] + dt * f) / (T(1) + dt * m.damping_per_s);
    s.offset_m[k] += dt * s.velocity_mps[k];
  }
  const T r = std::sqrt(s.offset_m[0] * s.offset_m[0] + s.offset_m[1] * s.offset_m[1]);
  if (r > m.max_offset_m) {
    // On the bound: back onto it, and no velocity outward.
    const T ux = s.offset_m[0] / r, uy = s.offset_m[1] / r;
    s.offset_m[0] = ux * m.max_offset_m;
    s.offset_m[1] = uy * m.max_offset_m;
    const T v_out = s.velocity_mps[0] * ux + s.velocity_mps[1] * uy;
    if (v_out > T(0)) {
      s.velocity_mps[0] -= v_out * ux;
      s.velocity_mps[1] -= v_out * uy;
    }
  }
  out.offset_m[0] = s.offset_m[0];
  out.offset_m[1] = s.offset_m[1];
}

}  // namespace zmp
}  // namespace bluefoot
