// Plain data of the foothold controller (thesis 5.3, eq. 5.7-5.9, errata 11): a virtual robot
// advancing at the commanded velocity and turn rate, each swing foot a point mass attracted to
// its virtual foothold, step height from the CPG's y2 scaled by speed.
//
// Frames (docs/gait.md, "Foothold controller"):
//  - Walk frame W: fixed to the ground (odometry), z up; the plane z = 0 holds the centres of the
//    foot spheres on flat ground (the contact points are foot-radius lower). The virtual body
//    starts at the origin facing +x. The state is re-centred (translation only) when the virtual
//    body is farther than recenter_distance_m from the origin, so float32 stays exact over any
//    run; origin_m says where W's origin has moved to (in the first W).
//  - Body frame B: the trunk (robot_model.h). foothold_feet_in_body() turns W targets into B
//    targets for the IK given the trunk pose in W.
// Legs: FL, RL, RR, FR (0..3). y2 > 0 swing (errata 11).
#pragma once

#include <cstdint>

#include "bluefoot/kinematics/types.h"

namespace bluefoot {
namespace foothold {

inline constexpr int kLegs = 4;

/// Constant parameters (docs/gait.md, parameter table; foothold_default_model()).
template <typename T>
struct FootholdModelT {
  /// Feet of the virtual robot relative to its body, virtual-body frame, z = 0 [m]:
  /// (nu + stance_reach) (cos sigma_i, sin sigma_i, 0).
  Vec3T<T> nominal_foot_m[kLegs];
  T attraction_per_s2;  ///< k_c / m_i of eq. 5.8 [1/s^2]
  T damping_per_s;      ///< b_c / m_i of eq. 5.8 [1/s]
  /// The point eq. 5.8 attracts a swing foot to travels from the lift-off point to the virtual
  /// foothold along a cycloid over this fraction of the swing, and the damping acts on the
  /// foot's velocity relative to that point's; 0: attracted to the foothold itself from
  /// lift-off, damping on the foot's own velocity (eq. 5.8 as printed) [1].
  T guide_fraction;
  /// a_eps / m_i of eq. 5.8: side-step acceleration per unit tipping rate [(m/s^2)/(rad/s)].
  T disturbance_gain;
  /// How far ahead the virtual foothold is placed, as a fraction of the half stance stroke
  /// v T_stance / 2 (1 = Raibert's neutral point: the stance is centred on the nominal foot) [1].
  T stride_lead;
  T step_height_min_m;        ///< step height at zero speed (turning on the spot) [m]
  T step_height_per_speed_s;  ///< eq. 5.9's a_v, renamed (errata 9): d height / d speed [s]
  T step_height_max_m;        ///< upper clamp of the step height [m]
  T turn_speed_radius_m;      ///< turn rate x this counts as speed for the step height [m]
  /// A contact during swing counts as an unexpected touch-down only after this swing progress
  /// (0 lift-off .. 1 touch-down): the foot is still leaving the ground before it [1].
  T early_touchdown_progress;
  T max_speed_mps;        ///< |v_c| is clamped to this [m/s]
  T max_turn_rate_radps;  ///< |omega_c| is clamped to this [rad/s]
  T recenter_distance_m;  ///< re-centre the walk frame beyond this distance [m]
};

/// Everything that changes.
template <typename T>
struct FootholdStateT {
  Vec3T<T> body_m;                    ///< p~_c: virtual body in W (z = 0) [m]
  T yaw_rad;                          ///< theta~_c, wrapped to [-pi, pi] [rad]
  Vec3T<T> foot_m[kLegs];             ///< foot target in W, in the ground plane [m]
  Vec3T<T> foot_velocity_mps[kLegs];  ///< in-plane velocity of the attractor [m/s]
  T height_m[kLegs];                  ///< foot target height above the plane, along h [m]
  T ground_height_m[kLegs];           ///< height of the ground the foot last stood on, along h [m]
  /// Step height of the current swing, fixed at its lift-off (a speed change mid-swing would
  /// otherwise make the foot jump) [m].
  T swing_height_m[kLegs];
  Vec3T<T> liftoff_m[kLegs];       ///< where the current swing left the ground, in W [m]
  Vec3T<T> guide_m[kLegs];         ///< the attracting point of the last update, in W [m]
  bool swing[kLegs];               ///< in swing at the last update
  bool landed_early[kLegs];        ///< touched down before the CPG's touch-down: held until stance
  Vec3T<T> origin_m;               ///< where W's origin is now, in the first W (re-centring) [m]
  std::uint32_t early_touchdowns;  ///< unexpected touch-downs so far
  std::uint32_t rejected_inputs;   ///< non-finite or invalid inputs replaced by safe values
};

/// What the controller needs each step. Non-finite values are counted and replaced.
template <typename T>
struct FootholdInputT {
  T velocity_mps[2] = {T(0), T(0)};  ///< v_c in the virtual body frame (forward, left) [m/s]
  T turn_rate_radps = T(0);          ///< omega_c [rad/s]
  // --- schedule, from the CPG (foothold_schedule_from_cpg) ---
  bool swing[kLegs] = {false, false, false, false};    ///< y2_i > 0
  T lift[kLegs] = {T(0), T(0), T(0), T(0)};            ///< max(0, y2) / sqrt(Gamma) [1]
  T swing_progress[kLegs] = {T(0), T(0), T(0), T(0)};  ///< 0 lift-off .. 1 touch-down [1]
  T stance_time_s = T(0.5);                            ///< duty factor x period [s]
  /// Time left until each swing foot's scheduled touch-down [s]. A swing foot is attracted to
  /// its virtual foothold as it will be then (a point fixed in W at a constant command), so it
  /// lands on it at rest; 0 (the default) attracts it to the foothold of the moment, which a
  /// critically damped attractor trails by 2 v / omega_n (eq. 5.8 as printed).
  T time_to_touchdown_s[kLegs] = {T(0), T(0), T(0), T(0)};
  /// Stop stepping: no new lift-off; feet in the air finish their swing (follow the schedule
  /// until their touch-down). foothold_all_down() then says when the CPG may stop.
  bool stop_stepping = false;
  /// eps_theta dot of eq. 5.2 in the body frame: the direction the trunk tips to [rad/s].
  T disturbance_xy_radps[2] = {T(0), T(0)};
  // --- sensing ---
  bool contacts_valid = false;  ///< contact[] holds measured foot contacts
  bool contact[kLegs] = {false, false, false, false};
  /// h_P: unit normal of the ground plane in W; a zero vector means +z.
  Vec3T<T> ground_normal = Vec3T<T>(T(0), T(0), T(1));
  // --- footholds given from outside (the upper brain's Table 8), in W ---
  bool external_valid[kLegs] = {false, false, false, false};
  Vec3T<T> external_foothold_m[kLegs] = {Vec3T<T>::Zero(), Vec3T<T>::Zero(), Vec3T<T>::Zero(),
                                         Vec3T<T>::Zero()};
};

/// What the controller gives each step.
template <typename T>
struct FootholdOutputT {
  Vec3T<T> foot_m[kLegs];              ///< foot-sphere centre targets in W [m]
  Vec3T<T> virtual_foothold_m[kLegs];  ///< where each swing foot is attracted to, in W [m]
  T step_height_m;                     ///< step height for swings starting now [m]
  Vec3T<T> body_m;                     ///< virtual body position in W [m]
  T yaw_rad;                           ///< virtual body heading [rad]
  Vec3T<T> ground_normal;              ///< h_P in use (unit)
};

using FootholdModel = FootholdModelT<float>;
using FootholdState = FootholdStateT<float>;
using FootholdInput = FootholdInputT<float>;
using FootholdOutput = FootholdOutputT<float>;

}  // namespace foothold
}  // namespace bluefoot
