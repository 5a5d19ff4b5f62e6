// Foot trajectories from the gait phase of each leg: the stance foot moves against the body's
// velocity at that foot (so it stays put on the ground), the swing foot returns over a cycloid
// and lifts on a cosine bump. Plain functions over plain data; the phases come from the CPG
// (atan2(y2, y1) / 2 pi, y2 > 0 = swing, errata 11) or, until it is in, from a phase clock.
#pragma once

#include "bluefoot/kinematics/types.h"

namespace bluefoot::apps {

/// Where one leg is in its stride.
struct LegPhase {
  bool swing;      ///< scheduled to swing
  float progress;  ///< 0..1 through the current swing or stance
};

/// The commanded body twist in the heading frame (level, x forward).
struct BodyTwist {
  float vx_mps, vy_mps, wz_radps;
};

/// Horizontal velocity of the ground under foot point `p_m` as the body moves with `twist`:
/// v + wz x p (heading frame).
Vec3f body_velocity_at(const BodyTwist& twist, const Vec3f& p_m);

/// The foot target of one leg: `nominal_m` its neutral point (heading frame), the stride of
/// the stance foot `stance_time_s` long, the swing lifting `step_height_m` and finishing its
/// horizontal return at `reach` (0..1] of the swing.
Vec3f foot_target(const Vec3f& nominal_m, const BodyTwist& twist, float stance_time_s,
                  float step_height_m, const LegPhase& phase, float reach = 1.0f);

/// A leg's phase in [0, 1) (0 = lift-off) split into swing and stance, with `duty` the stance
/// fraction (swing is [0, 1 - duty)).
LegPhase split_phase(float phase, float duty);

/// Wraps x into [0, 1).
float wrap01(float x);

}  // namespace bluefoot::apps
