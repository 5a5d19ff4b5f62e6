// Footholds given by the upper brain (Table 8's foothold_m, docs/gait.md "Given footholds"): their
// conversion from the ODROID's world frame O_0 to the foothold controller's walk frame, and the
// rule by which the foothold controller (eq. 5.7-5.9) adopts one for a leg's next touch-down.
//
// Frames. O_0 is the upper brain's: its trunk position is the RM48's leg odometry of the measured
// trunk (Table 7, in the EKF's axes), its heading the EKF yaw. The packet carries the trunk
// position the ODROID planned from (trunk_position_m); the RM48 takes its own EKF yaw as O_0's
// heading of the trunk and the trunk its joint targets place over the stance feet (the virtual
// body of eq. 5.7 plus the ZMP offset) as the same trunk in the walk frame W. A foothold f is
// then, in W:  p_W = p_trunk,W + R(yaw_W - yaw_O) (f - p_trunk,O)_xy.
// Given footholds are kept in the walk's first frame (W plus its re-centring origin), so that a
// re-centring between arrival and use moves nothing. Heights are not taken: the controller sets
// feet on its ground plane and a foot that meets higher ground stops there (its touch-down reset).
#pragma once

#include <cstdint>

#include "bluefoot/kinematics/types.h"
#include "bluefoot/robot_model/robot_model.h"

namespace bluefoot::apps {

/// One leg's given foothold as the walk controller sees it.
struct GivenFoothold {
  bool valid = false;              ///< one was given and not yet found stale
  Vec3f p_walk_m = Vec3f::Zero();  ///< in the walk's first frame (W + origin) [m]
  float age_s = 0.0f;              ///< since it arrived [s]
};

/// What became of a given foothold at a leg's lift-off.
enum class FootholdVerdict : uint8_t {
  kNone,         ///< nothing given (the controller's own foothold)
  kAdopted,      ///< the swing goes to the given foothold
  kStale,        ///< older than foothold_timeout_s
  kFar,          ///< farther than foothold_max_offset_m from the controller's own
  kUnreachable,  ///< the IK cannot reach it from the trunk pose planned for the touch-down
};

/// Table 8's triple for one leg: "none" (all three exactly 0, what a sender without a plan
/// sends), non-finite (counted by the caller), or a point.
enum class GivenStatus : uint8_t { kNone, kNonFinite, kPoint };

/// Classifies the triple f_o (O_0) and, for a point, converts it to the walk frame W (module
/// comment) with the packet's trunk position trunk_o (O_0), O_0's trunk heading yaw_o_rad, and
/// the same trunk's position body_w and heading yaw_w_rad in W. p_w's z is body_w's (unused).
/// A non-finite trunk position or heading makes every point non-finite.
GivenStatus given_foothold_to_walk(const float f_o[3], const float trunk_o[3], float yaw_o_rad,
                                   const Vec3f& body_w, float yaw_w_rad, Vec3f* p_w);

struct AdoptionLimits {
  float timeout_s;     ///< motion_brain.foothold_timeout_s
  float max_offset_m;  ///< motion_brain.foothold_max_offset_m (horizontal)
  float gamma_rad;     ///< the gait's ankle angle for the reach check
};

/// The adoption rule, at a leg's lift-off: a valid given foothold g (in W) is adopted when it is
/// fresh, within max_offset_m of the controller's own foothold own_w (horizontally) and reachable
/// (leg IK without clamping, kIkOk) from trunk_td, the trunk pose planned for the touch-down. Its
/// height is set to own_w's (the plane). Checked in that order; the first failure is the verdict.
FootholdVerdict judge_given_foothold(const RobotModel& model, int leg, const GivenFoothold& g,
                                     const Vec3f& given_w, const Vec3f& own_w,
                                     const TrunkPose& trunk_td, const AdoptionLimits& lim);

}  // namespace bluefoot::apps
