// The foothold controller, eq. 5.7-5.9 (errata 11). Header templates (float32 in the firmware,
// double in the host tests); float instantiations in src/foothold_float.cpp.
//
//   eq. 5.7  virtual robot:   theta~_c' = omega_c,  p~_c' = R(theta~_c) v_c,
//            virtual feet:    p~_i = p~_c + R(theta~_c) nominal_i (rigid with the virtual body)
//   eq. 5.8  swing foot i:    p_i'' = P_h (k (p*_i - p_i) + a_eps eps) - b p_i'   (y2_i > 0)
//            stance foot i:   p_i' = 0 (on the ground)
//            p*_i = the virtual foot a lead time t_l = stride_lead T_stance / 2 ahead (a given
//            external foothold replaces it), projected onto the ground plane
//   eq. 5.9  height along h:  z_i = lerp(z_liftoff, z_ground, progress) + H(speed) lift_i,
//            H = clamp(h_min + a_h speed, h_min, h_max)  (the integral of eq. 5.9's
//            ||v_c|| a_v y2' with the stance half clipped at the ground)
// Swing dynamics are integrated with implicit Euler (unconditionally stable at any dt).
#pragma once

#include <cmath>

#include "bluefoot/cpg/cpg_types.h"
#include "bluefoot/foothold/foothold_types.h"
#include "bluefoot/kinematics/leg_fk.h"

namespace bluefoot {
namespace foothold {

/// Standing start: virtual body at the origin of W facing +x, feet at their nominal places,
/// counters cleared.
template <typename T>
void foothold_reset(const FootholdModelT<T>& m, FootholdStateT<T>& s);

/// One step of dt seconds. A dt that is not finite and positive is rejected (counted; the state
/// is unchanged, `out` still describes it).
template <typename T>
void foothold_update(const FootholdModelT<T>& m, FootholdStateT<T>& s, const FootholdInputT<T>& in,
                     T dt, FootholdOutputT<T>& out);

/// True when no foot is in the air (after a stop_stepping request: the gait may stop here).
template <typename T>
bool foothold_all_down(const FootholdStateT<T>& s) {
  for (int i = 0; i < kLegs; ++i) {
    if (s.swing[i] && !s.landed_early[i]) {
      return false;
    }
  }
  return true;
}

/// Copies the CPG's schedule (swing, lift, swing progress, stance time, disturbance) into `in`.
template <typename T>
void foothold_schedule_from_cpg(const cpg::CpgOutputT<T>& cpg, FootholdInputT<T>& in) {
  for (int i = 0; i < kLegs; ++i) {
    in.swing[i] = cpg.swing[i];
    in.lift[i] = cpg.lift[i];
    in.swing_progress[i] = cpg.swing_progress[i];
  }
  in.stance_time_s = cpg.stance_time_s;
  in.disturbance_xy_radps[0] = cpg.disturbance_xy_radps[0];
  in.disturbance_xy_radps[1] = cpg.disturbance_xy_radps[1];
}

/// The trunk pose in W that the feet were planned for: the virtual body moved by
/// offset_xy_m (e.g. the ZMP controller's), raised by height_m along +z, heading yaw_rad, with
/// the given roll and pitch [rad].
template <typename T>
TrunkPoseT<T> foothold_trunk_pose(const FootholdStateT<T>& s, const T offset_xy_m[2], T height_m,
                                  T roll_rad, T pitch_rad) {
  TrunkPoseT<T> p;
  p.position_m =
      Vec3T<T>(s.body_m(0) + offset_xy_m[0], s.body_m(1) + offset_xy_m[1], s.body_m(2) + height_m);
  p.rpy_rad = Vec3T<T>(roll_rad, pitch_rad, s.yaw_rad);
  return p;
}

/// Foot targets in the body frame (for the IK) from targets in W and the trunk pose in W:
/// p_B = R(theta_b)^T (p_W - p_b).
template <typename T>
void foothold_feet_in_body(const TrunkPoseT<T>& trunk_in_w, const Vec3T<T> feet_w[kLegs],
                           Vec3T<T> feet_b[kLegs]) {
  const PoseT<T> h = trunk_transform<T>(trunk_in_w);
  for (int i = 0; i < kLegs; ++i) {
    feet_b[i] = h.apply_inverse(feet_w[i]);
  }
}

/// Step height for a speed and turn rate (eq. 5.9, errata 9) [m].
template <typename T>
T foothold_step_height_m(const FootholdModelT<T>& m, T speed_mps, T turn_rate_radps) {
  const T s = std::fabs(speed_mps) + m.turn_speed_radius_m * std::fabs(turn_rate_radps);
  T h = m.step_height_min_m + m.step_height_per_speed_s * s;
  if (!(h >= m.step_height_min_m)) {
    h = m.step_height_min_m;
  }
  return h > m.step_height_max_m ? m.step_height_max_m : h;
}

}  // namespace foothold
}  // namespace bluefoot

#include "bluefoot/foothold/foothold_update.h"
