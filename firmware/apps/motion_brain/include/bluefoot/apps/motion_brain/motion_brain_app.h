// The motion brain (RM48) application: the composition root of the gait, the same source in the
// RM48 image and in SIL. step() runs one 10 ms period (thesis 3.1.1: 100 Hz):
//   1. bytes from the TM4C (Tm4cToRm48 joint feedback and foot contacts, Tm4cToRm48Script) and
//      the ODROID (OdroidToRm48) through the EXI stream decoders; scripts through the interpreter;
//   2. the IMU sample;
//   3. the state machine (motion_state.h) and the joint targets of the state: joint-space motions
//      for sit and stand, gait control while walking (walk_controller.h);
//   4. the joint guard (joint_guard.h): nothing non-finite or outside the limits leaves;
//   5. Rm48ToTm4c with the 16 targets to the TM4C, Rm48ToOdroid (Table 7) to the ODROID.
// No heap, no waiting; everything is sized at compile time.
#pragma once

#include <cstdint>

#include "bluefoot/apps/motion_brain/joint_guard.h"
#include "bluefoot/apps/motion_brain/motion_params.h"
#include "bluefoot/apps/motion_brain/motion_state.h"
#include "bluefoot/apps/motion_brain/walk_controller.h"
#include "bluefoot/attitude/attitude_filter.h"
#include "bluefoot/exi/packets.h"
#include "bluefoot/exi/stream_decoder.h"
#include "bluefoot/hal/hal.h"
#include "bluefoot/kinematics/leg_odometry.h"
#include "bluefoot/robot_model/robot_model.h"
#include "bluefoot/script/script.h"

namespace bluefoot::apps {

struct MotionCounters {
  uint32_t steps;
  uint32_t feedback_packets;  ///< Tm4cToRm48 decoded
  uint32_t script_packets;    ///< Tm4cToRm48Script decoded
  uint32_t odroid_packets;    ///< OdroidToRm48 decoded
  uint32_t odroid_rejected;   ///< OdroidToRm48 with a non-finite or out-of-range field
  uint32_t wrong_type;        ///< valid frames of a type this side does not take
  uint32_t bad_feedback;      ///< feedback with a joint outside its limits by more than 0.2 rad
  uint32_t frames_sent;
  uint32_t bytes_refused;     ///< a UART ring was full
  uint32_t faults;            ///< entries into the fault state
  uint32_t ik_limited_steps;  ///< steps in which the IK clamped a target (reach or limit)
  // Table 8's footholds (given_foothold.h, docs/gait.md "Given footholds"), per leg:
  uint32_t footholds_given;        ///< points taken in while walking
  uint32_t footholds_nonfinite;    ///< NaN or infinite (or a non-finite trunk position): dropped
  uint32_t footholds_adopted;      ///< swings sent to a given foothold
  uint32_t footholds_stale;        ///< older than foothold_timeout_s at the lift-off
  uint32_t footholds_far;          ///< farther than foothold_max_offset_m from the own foothold
  uint32_t footholds_unreachable;  ///< out of the leg's IK reach for the touch-down
};

/// What the operator and the upper brain ask for (after the command limits).
struct MotionCommand {
  MotionGoal goal = MotionGoal::kOff;
  GaitKind gait = GaitKind::kTrot;
  BodyTwist twist{0.0f, 0.0f, 0.0f};
  float height_m = 0.0f;
  float rpy_rad[3] = {0.0f, 0.0f, 0.0f};
};

class MotionBrainApp {
 public:
  /// `hal` must hold the kLowerBrain UART (TM4C link); kUpperBrain (ODROID) and the IMU are used
  /// when present. `model` and `params` must outlive the application.
  MotionBrainApp(const hal::Hal& hal, const RobotModel& model, const ParamSet& params);
  void step();

  MotionState state() const { return state_; }
  FaultReason fault_reason() const { return fault_; }
  const MotionCommand& command() const { return cmd_; }
  const MotionCounters& counters() const { return counters_; }
  const script::ScriptCounters& script_counters() const { return interp_.counters(); }
  const JointGuardCounters& guard_counters() const { return guard_.counters(); }
  const exi::DecoderCounters& tm4c_decoder() const { return dec_tm4c_.counters(); }
  const exi::DecoderCounters& odroid_decoder() const { return dec_odroid_.counters(); }
  const WalkController& walk() const { return walk_; }
  /// The targets sent last, leg-major [rad].
  const float* joint_targets() const { return q_sent_; }
  /// The newest joint feedback [rad] and foot contact bits (bit leg).
  const float* joint_feedback() const { return q_fb_; }
  uint8_t contacts() const { return contacts_; }
  const attitude::AttitudeState& attitude_state() const { return att_; }
  /// Trunk orientation in use (roll, pitch, yaw) [rad].
  const float* attitude() const { return attitude_; }
  /// Table 7's trunk position: kinematic odometry of the stance legs (leg_odometry.h).
  const LegOdometryState& odometry() const { return odo_; }

 private:
  static void on_tm4c_frame(void* ctx, const exi::Frame& f);
  static void on_odroid_frame(void* ctx, const exi::Frame& f);
  static void on_script(void* ctx, const script::ScriptCommand& c);
  void handle_tm4c(const exi::Frame& f);
  void handle_odroid(const exi::Frame& f);
  void take_footholds(const exi::OdroidToRm48& p);
  void count(const FootholdVerdict verdict[kLegCount]);
  void apply_script(const script::ScriptCommand& c);
  void poll(hal::Uart* uart, exi::StreamDecoder& dec);
  void enter(MotionState s);
  void enter_fault(FaultReason r);
  void posture(float height_m, float foot_radius_m, const float rpy[3], float q[kJointCount],
               uint8_t* ik_status) const;
  void targets(float q[kJointCount]);
  void update_odometry();
  void send();

  hal::Hal hal_;
  const RobotModel& model_;
  const MotionBrainParams& params_;
  float dt_s_;
  hal::Uart* tm4c_;
  hal::Uart* odroid_;
  exi::StreamDecoder dec_tm4c_;
  exi::StreamDecoder dec_odroid_;
  script::ScriptInterpreter interp_;
  MotionCommand cmd_;
  // From the ODROID (Table 8), used while fresh.
  BodyTwist odroid_twist_{0.0f, 0.0f, 0.0f};
  float odroid_rpy_[3] = {0.0f, 0.0f, 0.0f};
  uint64_t odroid_us_ = 0;
  bool have_odroid_ = false;
  GivenFoothold given_[kLegCount];               ///< Table 8's footholds in the walk's first frame
  uint64_t given_us_[kLegCount] = {0, 0, 0, 0};  ///< when each arrived
  // From the TM4C.
  float q_fb_[kJointCount] = {};
  uint8_t contacts_ = 0;
  uint8_t battery_dV_ = 0;
  uint64_t feedback_us_ = 0;
  bool have_feedback_ = false;
  bool legs_powered_ = false;  ///< Tm4cToRm48 power_toggles: a leg's servo power is on
  // IMU and attitude (firmware/lib/attitude, the EKF of docs/attitude.md).
  attitude::AttitudeModel att_model_;
  attitude::AttitudeState att_;
  float gyro_radps_[3] = {0.0f, 0.0f, 0.0f};
  float attitude_[3] = {0.0f, 0.0f, 0.0f};
  /// Low-passed specific force, trunk frame (gravity_filter_s): the gravity direction for the
  /// ZMP controller on slopes, independent of the attitude estimate [m/s^2].
  float accel_lp_mps2_[3] = {0.0f, 0.0f, 0.0f};  // zero until the first sample: -z
  float accel_mps2_[3] = {0.0f, 0.0f, 0.0f};     // last finite specific force (push reflex)
  // Table 7's trunk position: odometry of the stance legs from the joint feedback and the
  // attitude; the commanded twist where no leg is known to stand.
  LegOdometryState odo_;
  bool fresh_feedback_ = false;  ///< a Tm4cToRm48 arrived since the last odometry update
  float odo_dt_s_ = 0.0f;        ///< time since the last odometry update
  float stance_s_[kLegCount] = {};
  float odo_ground_m_ = 0.0f;  ///< z of the ground under the stance feet (odometry frame)
  float attitude_prev_[3] = {0.0f, 0.0f,
                             0.0f};  ///< one period ago: the feedback's instant  ///< how long each
                                     ///< leg has been down (switch and gait)
  // State machine and motions.
  MotionState state_ = MotionState::kOff;
  FaultReason fault_ = FaultReason::kNone;
  uint64_t now_us_ = 0;
  uint64_t state_us_ = 0;
  float q_from_[kJointCount] = {};
  WalkController walk_;
  JointGuard guard_;
  float q_sent_[kJointCount] = {};
  bool sending_ = false;
  uint8_t seq_tm4c_ = 0;
  uint8_t seq_odroid_ = 0;
  MotionCounters counters_{};
};

}  // namespace bluefoot::apps
