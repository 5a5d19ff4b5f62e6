// Plain data of the CPG (thesis 5.2, eq. 5.1-5.4): model, state, inputs and outputs of four
// coupled Hopf oscillators, one per leg, in the leg order FL, RL, RR, FR (index 0..3).
// Templated on the scalar so the host tests can run the float32 code against double; the
// firmware uses the float aliases at the bottom.
//
// Conventions (docs/gait.md, "CPG"):
//  - Oscillator i has the state y_i = (y1_i, y2_i). It turns clockwise in the (y1, y2) plane
//    (eq. 5.1: y1' = +w y2, y2' = -w y1), so its phase phi_i = atan2(y2_i, y1_i) / 2pi (mod 1,
//    in [0, 1)) decreases with time and the phase offset phi_i - phi_FL (mod 1) is the time by
//    which leg i lags FL, in cycles: the same number as the touch-down phase relative to FL.
//  - y2_i > 0 is swing, y2_i <= 0 stance (errata 11). Lift-off is at y1 = -r (phi = 0.5),
//    the top of the step at y2 = +r (phi = 0.25), touch-down at y1 = +r (phi = 0).
#pragma once

#include <cstdint>

namespace bluefoot {
namespace cpg {

inline constexpr int kLegs = 4;  ///< FL, RL, RR, FR

/// The gaits the CPG knows. Their phase patterns are in kGaitPhaseOffsets.
enum class Gait : std::uint8_t {
  kTrot = 0,  ///< diagonal pairs (FL+RR, FR+RL) in phase, the pairs half a cycle apart
  kWalk = 1,  ///< lateral-sequence four-beat walk: FL, RR, FR, RL, a quarter cycle apart
};
inline constexpr int kGaitCount = 2;

/// Cells of the quadrature of the shaped cycle (duty-factor correction and time-phase table).
inline constexpr int kShapeCells = 128;
/// During a gait change the shaping is recomputed when the duty factor has moved this much.
inline constexpr float kShapeBetaStep = 0.005f;

/// Desired lag of each leg behind FL [cycles], order FL, RL, RR, FR. These define the gaits (they
/// are not tuning constants). The walk is the lateral-sequence walk (left hind, left fore, right
/// hind, right fore: after FL comes RR, then FR, then RL), the creeping gait of largest static
/// stability margin (McGhee & Frank 1968), and the one that keeps each diagonal pair a quarter
/// cycle apart, so a trot <-> walk change moves RL and RR by a quarter cycle and nothing else.
inline constexpr float kGaitPhaseOffsets[kGaitCount][kLegs] = {
    {0.0f, 0.5f, 0.0f, 0.5f},    // trot
    {0.0f, 0.75f, 0.25f, 0.5f},  // walk
};

/// Constant parameters of the CPG (docs/gait.md, parameter table; cpg_default_model()).
template <typename T>
struct CpgModelT {
  // --- Hopf oscillator, eq. 5.1 ---
  T convergence_rate_per_s;  ///< A1 = A2 = a: pull toward the limit cycle [1/s]
  T amplitude_sq;            ///< Gamma: squared limit-cycle radius [1]; amplitude = sqrt(Gamma)
  T max_radius;              ///< |y_i| is clamped to this (a bound, never reached in use) [1]
  /// All |y_i| below this: the locked pattern is restarted (the origin is the one state from
  /// which the network does not reach the gait) [1].
  T min_radius;
  /// k of the diffusive rotation coupling y_i' += k sum_j (R(2pi(psi_i - psi_j)) y_j - y_i)
  /// (replaces the printed K y2 of eq. 5.1, errata 10) [1/s]. Locks from any state when
  /// 4 k > a Gamma (docs/gait.md, "Lock proof").
  T coupling_per_s;
  // --- duty-factor shaping, eq. 5.4 ---
  T shape_sharpness;                  ///< zeta: slope of the stance/swing sigmoid in y2 [1]
  T duty_factor[kGaitCount];          ///< beta: stance fraction of the cycle, per gait [1]
  T phase_offset[kGaitCount][kLegs];  ///< psi: lag of each leg behind FL per gait [cycles]
  T gait_blend_time_s;                ///< time of a gait change (smooth blend of psi and beta) [s]
  // --- stride frequency from the commanded speed (section 5.2.1, errata 9: "a_v") ---
  T frequency_min_hz;                ///< stride frequency at zero commanded speed [Hz]
  T frequency_per_speed_hz_per_mps;  ///< d f / d speed [Hz/(m/s)]
  T frequency_max_hz;                ///< upper clamp of the stride frequency [Hz]
  T turn_speed_radius_m;  ///< turn rate x this counts as speed (stepping on the spot) [m]
  // --- reflexes, eq. 5.2-5.3 ---
  T reflex_slope_s_per_rad;  ///< w_i of eq. 5.2 [s/rad]
  T reflex_threshold_radps;  ///< c_i of eq. 5.2 [rad/s]
  T reflex_frequency_gain;   ///< A_omega (diagonal, same for all legs) [1]
  T reflex_amplitude_gain;   ///< A_mu (diagonal, same for all legs) [1]
  // --- derived from the robot model ---
  T hip_direction_xy[kLegs][2];  ///< unit horizontal direction of hip i, (cos, sin) sigma_i [1]
  // --- integration ---
  std::int32_t substeps;  ///< RK4 substeps per update() (fixed, bounded loop) [1]
};

/// Everything that changes. Plain data; copy it freely.
template <typename T>
struct CpgStateT {
  T y1[kLegs];  ///< y_{1,i} [1]
  T y2[kLegs];  ///< y_{2,i} [1]
  /// Where the phase pattern and duty factor are between the gaits: 0 = trot, 1 = walk. Moves
  /// toward the commanded gait at 1 / gait_blend_time_s.
  T blend;
  T time_s;  ///< integrated time [s]
  // Cache of the duty-factor shaping (recomputed when the duty factor in use changes).
  T shape_beta;      ///< duty factor the two below were computed for (-1: none yet)
  T shape_beta_eff;  ///< beta_e used in eq. 5.4 so that the stance fraction is shape_beta
  T shape_scale;     ///< frequency scale that makes the cycle last 1/f
  /// Time phase [cycles] at forward angle 2pi k / kShapeCells of the shaped cycle (the coupling
  /// pulls toward lags in time, not in angle).
  T shape_table[kShapeCells + 1];
  /// The point of the unit circle at time phase k / kShapeCells of the shaped cycle,
  /// (cos a, -sin a) with a its forward angle: the coupling targets, interpolated.
  T shape_unit[kShapeCells + 1][2];
  std::uint32_t rejected_inputs;  ///< non-finite or out-of-range inputs replaced by safe values
  std::uint32_t state_resets;  ///< non-finite states replaced by the locked pattern (never, in use)
};

/// What the CPG needs each step. Non-finite values are counted in rejected_inputs and replaced.
template <typename T>
struct CpgInputT {
  Gait gait = Gait::kTrot;   ///< commanded gait
  T speed_mps = T(0);        ///< |v_c|: commanded ground speed, forward and lateral [m/s]
  T turn_rate_radps = T(0);  ///< omega_c [rad/s]
  // --- reflex input (eq. 5.2-5.3) ---
  bool reflex_enabled = false;
  /// Estimated trunk angular rate about body x and y (roll rate, pitch rate) [rad/s].
  T trunk_rate_radps[2] = {T(0), T(0)};
  /// Reference trunk angular rate about body x and y (theta_b^r dot) [rad/s].
  T trunk_rate_ref_radps[2] = {T(0), T(0)};
  /// Horizontal foot positions relative to the trunk origin, body frame [m] (Delta x_i of
  /// eq. 5.3). A zero vector means "unknown": the hip direction sigma_i is used.
  T foot_xy_m[kLegs][2] = {{T(0), T(0)}, {T(0), T(0)}, {T(0), T(0)}, {T(0), T(0)}};
};

/// What the CPG gives each step.
template <typename T>
struct CpgOutputT {
  T y1[kLegs];        ///< oscillator states after the step [1]
  T y2[kLegs];        ///< [1]
  T phase[kLegs];     ///< atan2(y2, y1) / 2pi in [0, 1)
  bool swing[kLegs];  ///< y2 > 0 (errata 11)
  /// max(0, y2) / sqrt(Gamma): the step-height profile, 0 in stance, ~1 at the top [1].
  T lift[kLegs];
  /// (1 + cos(2pi phase)) / 2 in swing: 0 at lift-off, 1 at touch-down; 0 in stance [1].
  T swing_progress[kLegs];
  T reflex[kLegs];            ///< psi_i of eq. 5.2 [1], 0 without disturbance
  T disturbance_xy_radps[2];  ///< eps_theta dot of eq. 5.2: direction the trunk tips to [rad/s]
  T frequency_hz;             ///< stride frequency in use [Hz]
  T period_s;                 ///< 1 / frequency_hz [s]
  T duty_factor;              ///< beta in use (blended between the gaits) [1]
  T stance_time_s;            ///< duty_factor * period_s [s]
  T amplitude;                ///< sqrt(Gamma) [1]
  T blend;                    ///< 0 = trot pattern, 1 = walk pattern
};

using CpgModel = CpgModelT<float>;
using CpgState = CpgStateT<float>;
using CpgInput = CpgInputT<float>;
using CpgOutput = CpgOutputT<float>;

}  // namespace cpg
}  // namespace bluefoot
