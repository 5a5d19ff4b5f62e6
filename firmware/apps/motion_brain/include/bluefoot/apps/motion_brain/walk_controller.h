// Gait control while walking: the commanded twist (ramped), the stride frequency and duty from
// the speed, each leg's phase, the foot targets (gait_pattern.h), the trunk shift of the
// four-beat walk, and the IK of all legs (firmware/lib/kinematics). Plain: update(input, dt).
#pragma once

#include <cstdint>

#include "bluefoot/apps/motion_brain/gait_pattern.h"
#include "bluefoot/apps/motion_brain/gait_phases.h"
#include "bluefoot/apps/motion_brain/given_foothold.h"
#include "bluefoot/apps/motion_brain/motion_params.h"
#include "bluefoot/apps/motion_brain/push_reflex.h"
#include "bluefoot/cpg/cpg.h"
#include "bluefoot/cpg/cpg_model.h"
#include "bluefoot/foothold/foothold.h"
#include "bluefoot/foothold/foothold_model.h"
#include "bluefoot/robot_model/robot_model.h"
#include "bluefoot/zmp/zmp.h"
#include "bluefoot/zmp/zmp_model.h"

namespace bluefoot::apps {

struct WalkInput {
  BodyTwist command;    ///< wanted twist (already within the command limits)
  GaitKind gait;        ///< wanted gait
  float height_m;       ///< trunk over the ground
  float rpy_rad[3];     ///< trunk pose relative to the heading frame
  bool stop;            ///< bring the twist to zero and stop at the next touch-down
  float tilt_rad[2];    ///< estimated trunk roll and pitch against gravity (EKF), for slopes
  float rate_radps[2];  ///< estimated trunk roll and pitch rate, body frame (reflexes, eq. 5.3)
  const float* q_rad;   ///< the last joint targets, leg-major (the ZMP's leg point masses)
  uint8_t contacts;     ///< foot contact bits (bit leg), for the foothold controller's resets
  /// Gravity in the trunk frame (any length; zero: along -z of the walk frame), for the ZMP
  /// controller: on a slope the COG projects downhill of the support [m/s^2].
  float gravity_b[3] = {0.0f, 0.0f, 0.0f};
  /// Horizontal specific force in the trunk frame (x, y), for the push reflex [m/s^2].
  float accel_b_mps2[2] = {0.0f, 0.0f};
  /// Footholds given by the upper brain (given_foothold.h), judged at each leg's lift-off
  /// (use_foothold only).
  GivenFoothold given[kLegCount];
};

struct WalkOutput {
  float q_rad[kJointCount];  ///< IK of the foot targets, leg-major
  uint8_t ik_status;         ///< OR of the legs' IkStatus bits
  Vec3f foot_m[kLegCount];   ///< foot targets, heading frame
  /// Per leg: what became of its given foothold if it lifted off in this step (else kNone).
  FootholdVerdict verdict[kLegCount] = {FootholdVerdict::kNone, FootholdVerdict::kNone,
                                        FootholdVerdict::kNone, FootholdVerdict::kNone};
};

/// The CPG model the walk runs: the table's CPG group with the motion brain's duty factors.
cpg::CpgModel cpg_model_for(const RobotModel& model, const ParamSet& params);

class WalkController {
 public:
  WalkController(const RobotModel& model, const ParamSet& params);
  /// Starts walking from the standing posture (phases reset, twist from zero).
  void start(GaitKind gait);
  void update(const WalkInput& in, float dt_s, WalkOutput& out);
  /// True once a stop was asked for, the twist is zero, every leg has stepped since, and the
  /// feet are all on their nominal points (a touch-down boundary): standing may take over.
  bool stopped() const { return stopped_; }
  const BodyTwist& twist() const { return twist_; }
  float stride_frequency_hz() const { return freq_hz_; }
  const GaitPhases& phases() const { return phases_; }
  const Vec3f& trunk_shift_m() const { return shift_m_; }
  /// The CPG's last output (zero while the phase clock runs: motion_brain.use_cpg off).
  const cpg::CpgOutput& cpg_output() const { return cpg_out_; }
  bool uses_cpg() const { return params_.use_cpg; }
  /// True while the push reflex (eq. 5.8's gated side step) is on (use_foothold only).
  bool push_reflex_active() const { return push_.hold_left_s > 0.0f; }
  /// The ZMP controller's last output (use_foothold only).
  const zmp::ZmpOutput& zmp_output() const { return zmp_out_; }
  /// The foothold controller's state (walk frame W, eq. 5.7's virtual body; use_foothold only).
  const foothold::FootholdState& foothold_state() const { return foothold_; }
  bool uses_foothold() const { return params_.use_cpg && params_.use_foothold; }
  /// True while leg's swing goes to a given foothold (adopted at its lift-off).
  bool adopting(int leg) const { return adopt_[leg]; }
  /// Neutral foot point of `leg` at trunk height `height_m`, heading frame.
  Vec3f nominal_foot(int leg, float height_m) const;

 private:
  void update_foothold(const WalkInput& in, float dt_s, WalkOutput& out);
  /// The adoption rule at lift-offs (given_foothold.h); sets fi's external footholds.
  void adopt_given(const WalkInput& in, foothold::FootholdInput& fi, float swing_s,
                   WalkOutput& out);

  const RobotModel& model_;
  const MotionBrainParams& params_;
  cpg::CpgModel cpg_model_;
  cpg::CpgState cpg_{};
  cpg::CpgOutput cpg_out_{};
  foothold::FootholdModel foothold_model_;
  foothold::FootholdState foothold_{};
  zmp::ZmpModel zmp_model_;
  zmp::ZmpState zmp_{};
  zmp::ZmpOutput zmp_out_{};
  PushReflexState push_{};
  Vec3f last_foot_m_[kLegCount];
  bool adopt_[kLegCount] = {false, false, false, false};  ///< this swing goes to adopt_m_
  Vec3f adopt_m_[kLegCount];  ///< the adopted footholds, in the walk's first frame [m]
  GaitPhases phases_;
  BodyTwist twist_{0.0f, 0.0f, 0.0f};
  float freq_hz_ = 0.0f;
  Vec3f shift_m_ = Vec3f::Zero();
  float zero_twist_s_ = 0.0f;
  bool stopped_ = false;
};

}  // namespace bluefoot::apps
