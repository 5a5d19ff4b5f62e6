// The motion brain's tunable constants. Every field is a named parameter with its unit; the
// values, ranges and reasons are in the parameter table (docs/gait.md, "Parameters").
#pragma once

namespace bluefoot::apps {

struct MotionBrainParams {
  // Joint-space postures (hip frame: foot radius from the hip-yaw axis, height of the trunk
  // origin over the contact plane).
  float sit_height_m;         ///< trunk over the ground, sitting
  float sit_foot_radius_m;    ///< foot from the hip-yaw axis, sitting
  float stand_height_m;       ///< trunk over the ground, standing and walking (default height)
  float stand_foot_radius_m;  ///< foot from the hip-yaw axis, standing and walking
  float sit_hold_s;           ///< least time sitting before standing up
  float stand_up_s;           ///< joint-space motion sit -> stand
  float sit_down_s;           ///< joint-space motion stand -> sit
  float settle_s;             ///< least time standing before a walk starts
  // Gait timing: stride frequency f = f0 + k |v| (+ k_turn |wz| r), clamped.
  float stride_freq_min_hz;
  float stride_freq_gain_hz_per_mps;
  float stride_freq_max_hz;
  float trot_duty;  ///< fraction of the stride a foot is on the ground, trot
  float walk_duty;  ///< same, four-beat walk
  // Swing: step height h = h0 + k |v_foot|, clamped.
  float step_height_min_m;
  float step_height_gain_s;
  float step_height_max_m;
  // Commands.
  float max_speed_mps;
  float max_turn_radps;
  float accel_mps2;         ///< commanded velocity ramps at most this fast
  float turn_accel_radps2;  ///< commanded turn rate ramps at most this fast
  float gait_blend_s;       ///< time to blend the phase offsets of one gait into the other
  float min_height_m;       ///< height command range
  float max_height_m;
  float max_tilt_rad;    ///< |roll|, |pitch| command range
  float max_yaw_rad;     ///< |yaw| command range
  float walk_sway_gain;  ///< four-beat walk: trunk shift toward the support centroid, 0..1
  // Safety.
  float joint_margin_rad;    ///< targets are kept this far inside the joint limits
  float joint_max_step_rad;  ///< largest change of one target per 10 ms step (servo speed)
  float feedback_timeout_s;  ///< no Tm4cToRm48 for this long: fault (link lost)
  float odroid_timeout_s;    ///< OdroidToRm48 commands older than this are ignored
};

inline constexpr MotionBrainParams kMotionBrainDefaults = {
    0.08f, 0.13f, 0.13f, 0.13f, 0.5f,  2.0f,  2.0f,  0.5f,              //
    1.4f,  4.0f,  2.5f,  0.5f,  0.75f,                                  //
    0.02f, 0.1f,  0.04f,                                                //
    0.25f, 1.0f,  0.3f,  1.0f,  1.0f,  0.08f, 0.16f, 0.3f, 0.5f, 0.6f,  //
    0.02f, 0.12f, 0.5f,  0.3f,
};

}  // namespace bluefoot::apps
