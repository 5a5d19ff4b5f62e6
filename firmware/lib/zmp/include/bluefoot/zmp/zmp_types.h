// Plain data of the ZMP trunk-placement controller (thesis 5.4, eq. 5.10-5.13, errata 12-13).
// Frame: the walk frame W of the foothold controller (ground-fixed, z up); legs FL, RL, RR, FR.
#pragma once

#include <cstdint>

#include "bluefoot/kinematics/types.h"

namespace bluefoot {
namespace zmp {

inline constexpr int kLegs = 4;

/// Constant parameters (docs/gait.md, parameter table; zmp_default_model()).
template <typename T>
struct ZmpModelT {
  T gain_per_s2;            ///< K_ZMP / m_P of eq. 5.13 [1/s^2]
  T damping_per_s;          ///< viscous damping of the trunk reference (absent in eq. 5.13) [1/s]
  T max_offset_m;           ///< bound of the trunk reference's offset from the virtual body [m]
  T reach_min_m;            ///< r_min: horizontal foot distance from the hip-yaw axis [m]
  T reach_max_m;            ///< r_max [m]
  T reach_sharpness_per_m;  ///< k_l of eq. 5.13 [1/m]
  T reach_gain_mps2;        ///< F_r / m_P at the boundary (one exp term = 1) [m/s^2]
  T support_threshold;      ///< support weight above which a foot is in the support polygon [1]
  /// Lead [cycles] of the support weights the caller computes (cpg_support_weight): the trunk
  /// moves toward the next support before a leg lifts. Not used by zmp_update itself.
  T support_lead_cycles;
};

/// Everything that changes.
template <typename T>
struct ZmpStateT {
  T offset_m[2];                  ///< p_b^r - virtual body, horizontal, in W [m]
  T velocity_mps[2];              ///< p_b^r dot [m/s]
  std::uint32_t rejected_inputs;  ///< non-finite inputs (the step is skipped and counted)
};

/// What the controller needs each step.
template <typename T>
struct ZmpInputT {
  TrunkPoseT<T> trunk;  ///< trunk pose in W used for the joints below (offset included) [m, rad]
  T q_rad[kJointCount] = {};  ///< joint angles, leg-major (measured, or the last commanded) [rad]
  /// mu_i: 1 = leg i supports the robot, 0 = it swings (continuous weights are allowed; e.g.
  /// cpg_support_weight() with a lead, so the trunk moves before a leg lifts) [1].
  T support_weight[kLegs] = {T(1), T(1), T(1), T(1)};
  Vec3T<T> foot_m[kLegs] = {Vec3T<T>::Zero(), Vec3T<T>::Zero(), Vec3T<T>::Zero(),
                            Vec3T<T>::Zero()};  ///< foot-sphere centres in W [m]
  /// Unit direction of gravity in W; a zero vector means -z.
  Vec3T<T> gravity_dir = Vec3T<T>(T(0), T(0), T(-1));
  bool target_valid = false;             ///< use target_m instead of the support-polygon centre
  Vec3T<T> target_m = Vec3T<T>::Zero();  ///< ZMP target in W [m]
};

/// What the controller gives each step.
template <typename T>
struct ZmpOutputT {
  Vec3T<T> cog_m;         ///< whole-robot COG (eq. 5.11) in W [m]
  Vec3T<T> zmp_m;         ///< static ZMP (eq. 5.12, errata 12) on the support plane, W [m]
  Vec3T<T> target_m;      ///< where the ZMP is pulled to (support centre or given), W [m]
  T offset_m[2];          ///< trunk reference offset to add to the virtual body, W [m]
  T reach_force_mps2[2];  ///< the eq. 5.13 workspace term F_r / m_P (errata 13) [m/s^2]
  /// Signed distance of the ZMP from the edge of the support polygon (feet above
  /// support_threshold): > 0 inside; with two feet or fewer, minus the distance to them [m].
  T support_margin_m;
  int support_feet;  ///< feet in the support polygon
};

using ZmpModel = ZmpModelT<float>;
using ZmpState = ZmpStateT<float>;
using ZmpInput = ZmpInputT<float>;
using ZmpOutput = ZmpOutputT<float>;

}  // namespace zmp
}  // namespace bluefoot
