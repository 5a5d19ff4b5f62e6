// Trunk position from the legs (kinematic odometry): a foot in stance does not move on the
// ground, so between two updates the trunk moved by minus what that foot moved relative to the
// trunk, both seen in the world's axes (the trunk attitude R = Rz Ry Rx of the EKF):
//   dp = R_{k-1} f_{k-1} - R_k f_k,  f = FK(q) of the leg in the trunk frame (eq. 4.1-4.9),
// averaged over the legs in stance at both updates (Bloesch et al., "State estimation for legged
// robots", RSS 2012: the kinematic part of their filter). It measures what the trunk did, not
// what was commanded: the trunk's bob and sag while trotting, slip of the gait against its
// commanded speed, climbing a step. Attitude errors cancel within one stance (the sum of the
// differences telescopes) and enter only as R's error times the foot's lever per stance.
// Plain data and functions, float32, no heap.
#pragma once

#include <cstdint>

#include "bluefoot/kinematics/types.h"

namespace bluefoot {

struct LegOdometryState {
  Vec3f position_m = Vec3f::Zero();  ///< trunk origin in the odometry frame O_0 [m]
  Vec3f foot_m[kLegCount];           ///< R f of each leg at the last update [m]
  uint8_t stance = 0;                ///< legs in stance at the last update (bit leg)
  bool started = false;
  uint32_t leg_updates = 0;       ///< updates with a leg in stance at both ends (kinematic)
  uint32_t fallback_updates = 0;  ///< updates without: the fallback velocity was integrated
  uint32_t rejected = 0;          ///< non-finite joint angles or attitude: update skipped
};

/// Starts at (x, y) = (0, 0) and the trunk's height over the ground the stance feet stand on,
/// `ground_z_m` in O_0: z = ground + foot radius - mean (R f).z. No stance leg: z = ground +
/// `fallback_height_m`. False (state unchanged) for non-finite input.
bool leg_odometry_start(const RobotModel& model, LegOdometryState& s,
                        const float q_rad[kJointCount], const float rpy_rad[3], uint8_t stance,
                        float ground_z_m, float fallback_height_m);

/// One update. `q_rad` the joint angles (measured), `rpy_rad` the trunk attitude at the same
/// instant, `stance` the legs on the ground. With no leg in stance at both this and the last
/// update, `fallback_velocity_mps` (O_0; e.g. the commanded twist) is integrated over dt_s.
/// False (state unchanged, counted) for non-finite input or before leg_odometry_start.
bool leg_odometry_update(const RobotModel& model, LegOdometryState& s,
                         const float q_rad[kJointCount], const float rpy_rad[3], uint8_t stance,
                         const Vec3f& fallback_velocity_mps, float dt_s);

}  // namespace bluefoot
