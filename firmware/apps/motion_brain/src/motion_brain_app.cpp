#include "bluefoot/apps/motion_brain/motion_brain_app.h"

#include <cmath>

#include "bluefoot/attitude/attitude_model.h"
#include "bluefoot/attitude/hal_input.h"
#include "bluefoot/exi/packets.h"
#include "bluefoot/kinematics/kinematics.h"

namespace bluefoot::apps {

namespace {

constexpr size_t kReadChunk = 64;
constexpr int kMaxReadsPerStep = 16;  // bounded: at most 1 KiB per UART per step
constexpr float kFeedbackSlackRad = 0.2f;
constexpr uint8_t kSenderRm48 = 3;

// Master toggles state field (protocol.md): what the TM4C is to do with the targets.
constexpr uint8_t kMasterStandby = 1;    // off: do not drive the servos
constexpr uint8_t kMasterOnline = 2;     // drive the servos to the targets
constexpr uint8_t kMasterSuspended = 3;  // fault: hold the last safe pose

float smoothstep(float u) {
  const float x = u < 0.0f ? 0.0f : (u > 1.0f ? 1.0f : u);
  return x * x * (3.0f - 2.0f * x);
}

bool finite_all(const float* v, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i]))
      return false;
  }
  return true;
}

int16_t to_100urad(float q) {
  const float c = std::round(q * 1e4f);
  return static_cast<int16_t>(c > 32767.0f ? 32767.0f : (c < -32767.0f ? -32767.0f : c));
}

script::ScriptLimits limits_from(const MotionBrainParams& p) {
  return script::ScriptLimits{p.max_speed_mps, p.max_turn_radps, p.min_height_m,
                              p.max_height_m,  p.max_tilt_rad,   p.max_yaw_rad};
}

}  // namespace

MotionBrainApp::MotionBrainApp(const hal::Hal& hal, const RobotModel& model, const ParamSet& params)
    : hal_(hal),
      model_(model),
      params_(params.motion_brain),
      dt_s_(1.0f / model.rates.rm48_hz),
      tm4c_(hal.uart_for(hal::UartId::kLowerBrain)),
      odroid_(hal.uart_for(hal::UartId::kUpperBrain)),
      dec_tm4c_(&MotionBrainApp::on_tm4c_frame, this),
      dec_odroid_(&MotionBrainApp::on_odroid_frame, this),
      interp_(limits_from(params.motion_brain), &MotionBrainApp::on_script, this),
      att_model_(attitude::attitude_model_from<float>(params.attitude, model)),
      walk_(model, params),
      guard_(model, params.motion_brain.joint_margin_rad, params.motion_brain.joint_max_step_rad) {
  cmd_.height_m = params_.stand_height_m;
  for (int k = 0; k < kJointCount; ++k) {
    q_sent_[k] = guard_.last_safe()[k];
  }
}

void MotionBrainApp::on_tm4c_frame(void* ctx, const exi::Frame& f) {
  static_cast<MotionBrainApp*>(ctx)->handle_tm4c(f);
}
void MotionBrainApp::on_odroid_frame(void* ctx, const exi::Frame& f) {
  static_cast<MotionBrainApp*>(ctx)->handle_odroid(f);
}
void MotionBrainApp::on_script(void* ctx, const script::ScriptCommand& c) {
  static_cast<MotionBrainApp*>(ctx)->apply_script(c);
}

void MotionBrainApp::handle_tm4c(const exi::Frame& f) {
  if (f.type_id == static_cast<uint8_t>(exi::PacketType::kTm4cToRm48)) {
    exi::Tm4cToRm48 p{};
    if (!exi::decode(f, &p)) {
      ++counters_.wrong_type;
      return;
    }
    ++counters_.feedback_packets;
    // The servos cannot be far outside their joint limits: a reading that is, is a bad packet
    // (counted) and leaves the last good feedback in place.
    float q[kJointCount];
    for (int k = 0; k < kJointCount; ++k) {
      q[k] = static_cast<float>(p.joint_position_100urad[k]) * 1e-4f;
      const JointLimit& l = model_.joint_limit[k % kJointsPerLeg];
      if (q[k] < l.min_rad - kFeedbackSlackRad || q[k] > l.max_rad + kFeedbackSlackRad) {
        ++counters_.bad_feedback;
        return;
      }
    }
    for (int k = 0; k < kJointCount; ++k) {
      q_fb_[k] = q[k];
    }
    contacts_ = static_cast<uint8_t>(p.status.feedback_toggles &
                                     exi::status_bits::kFeedbackTogglesContactMask);
    battery_dV_ = p.status.battery_voltage_dV;
    legs_powered_ = (p.status.power_toggles & 0x0Fu) != 0;
    feedback_us_ = now_us_;
    have_feedback_ = true;
    fresh_feedback_ = true;
  } else if (f.type_id == static_cast<uint8_t>(exi::PacketType::kTm4cToRm48Script)) {
    exi::Tm4cToRm48Script p{};
    if (!exi::decode(f, &p)) {
      ++counters_.wrong_type;
      return;
    }
    ++counters_.script_packets;
    interp_.run(p.script, p.script_len);
  } else {
    ++counters_.wrong_type;
  }
}

void MotionBrainApp::handle_odroid(const exi::Frame& f) {
  exi::OdroidToRm48 p{};
  if (f.type_id != static_cast<uint8_t>(exi::PacketType::kOdroidToRm48) || !exi::decode(f, &p)) {
    ++counters_.wrong_type;
    return;
  }
  ++counters_.odroid_packets;
  const float v = p.forward_velocity_mps, w = p.turning_rate_radps;
  const float* r = p.trunk_pose_rad;
  const bool ok = std::isfinite(v) && std::isfinite(w) && finite_all(r, 3) &&
                  std::fabs(v) <= params_.max_speed_mps && std::fabs(w) <= params_.max_turn_radps &&
                  std::fabs(r[0]) <= params_.max_tilt_rad &&
                  std::fabs(r[1]) <= params_.max_tilt_rad && std::fabs(r[2]) <= params_.max_yaw_rad;
  if (!ok) {
    ++counters_.odroid_rejected;
    return;
  }
  odroid_twist_ = BodyTwist{v, 0.0f, w};
  for (int i = 0; i < 3; ++i)
    odroid_rpy_[i] = r[i];
  odroid_us_ = now_us_;
  have_odroid_ = true;
  take_footholds(p);
}

// Table 8's footholds, in O_0, taken into the walk frame with the trunk pose of now (the packet's
// time, to one 10 ms step); only while walking with the foothold controller, whose frame that is.
// "None" (0, 0, 0) leaves a leg's last given foothold to its timeout.
void MotionBrainApp::take_footholds(const exi::OdroidToRm48& p) {
  if (state_ != MotionState::kWalk || !walk_.uses_foothold()) {
    return;
  }
  const foothold::FootholdState& fs = walk_.foothold_state();
  // The trunk the joint targets put over the stance feet: the virtual body and the ZMP offset.
  const Vec3f trunk_w = fs.body_m + walk_.trunk_shift_m();
  for (int i = 0; i < kLegCount; ++i) {
    Vec3f p_w;
    const GivenStatus st = given_foothold_to_walk(&p.foothold_m[3 * i], p.trunk_position_m,
                                                  attitude_[2], trunk_w, fs.yaw_rad, &p_w);
    if (st == GivenStatus::kNonFinite) {
      ++counters_.footholds_nonfinite;
    } else if (st == GivenStatus::kPoint) {
      ++counters_.footholds_given;
      given_[i].valid = true;
      given_[i].p_walk_m = p_w + fs.origin_m;
      given_us_[i] = now_us_;
    }
  }
}

void MotionBrainApp::count(const FootholdVerdict verdict[kLegCount]) {
  for (int i = 0; i < kLegCount; ++i) {
    switch (verdict[i]) {
      case FootholdVerdict::kAdopted:
        ++counters_.footholds_adopted;
        break;
      case FootholdVerdict::kStale:
        ++counters_.footholds_stale;
        given_[i].valid = false;  // counted once; the next one given is judged afresh
        break;
      case FootholdVerdict::kFar:
        ++counters_.footholds_far;
        break;
      case FootholdVerdict::kUnreachable:
        ++counters_.footholds_unreachable;
        break;
      case FootholdVerdict::kNone:
        break;
    }
  }
}

void MotionBrainApp::apply_script(const script::ScriptCommand& c) {
  using script::ScriptVerb;
  switch (c.verb) {
    case ScriptVerb::kSit:
      cmd_.goal = MotionGoal::kSit;
      break;
    case ScriptVerb::kStand:
      cmd_.goal = MotionGoal::kStand;
      break;
    case ScriptVerb::kOff:
      cmd_.goal = MotionGoal::kOff;
      break;
    case ScriptVerb::kWalk:
      cmd_.goal = MotionGoal::kWalk;
      if (c.has_vx)
        cmd_.twist.vx_mps = c.vx_mps;
      if (c.has_vy)
        cmd_.twist.vy_mps = c.vy_mps;
      if (c.has_wz)
        cmd_.twist.wz_radps = c.wz_radps;
      if (c.has_gait)
        cmd_.gait = c.gait == script::ScriptGait::kTrot ? GaitKind::kTrot : GaitKind::kWalk;
      break;
    case ScriptVerb::kGait:
      cmd_.gait = c.gait == script::ScriptGait::kTrot ? GaitKind::kTrot : GaitKind::kWalk;
      break;
    case ScriptVerb::kHeight:
      cmd_.height_m = c.height_m;
      break;
    case ScriptVerb::kPose:
      for (int i = 0; i < 3; ++i)
        cmd_.rpy_rad[i] = c.pose_rad[i];
      break;
    case ScriptVerb::kNone:
      break;
  }
}

void MotionBrainApp::poll(hal::Uart* uart, exi::StreamDecoder& dec) {
  if (uart == nullptr)
    return;
  uint8_t chunk[kReadChunk];
  for (int i = 0; i < kMaxReadsPerStep; ++i) {
    const size_t n = uart->read(chunk, sizeof(chunk));
    if (n == 0)
      break;
    dec.push(chunk, n);
  }
}

void MotionBrainApp::enter(MotionState s) {
  for (int k = 0; k < kJointCount; ++k) {
    // A motion starts where the servos were last told to go (or, from off, where they are).
    q_from_[k] = (state_ == MotionState::kOff || !sending_) ? q_fb_[k] : q_sent_[k];
  }
  if (s == MotionState::kWalk) {
    walk_.start(cmd_.gait);
    for (int i = 0; i < kLegCount; ++i)
      given_[i].valid = false;  // the walk frame starts anew
  }
  state_ = s;
  state_us_ = now_us_;
}

void MotionBrainApp::enter_fault(FaultReason r) {
  if (state_ == MotionState::kFault)
    return;
  fault_ = r;
  ++counters_.faults;
  state_ = MotionState::kFault;
  state_us_ = now_us_;
}

void MotionBrainApp::posture(float height_m, float foot_radius_m, const float rpy[3],
                             float q[kJointCount], uint8_t* ik_status) const {
  TrunkPose trunk;
  trunk.rpy_rad = Vec3f(rpy[0], rpy[1], rpy[2]);
  Vec3f feet[kLegCount];
  float gamma[kLegCount];
  IkResult res[kLegCount];
  const float r = model_.hip_offset_m + foot_radius_m;
  for (int i = 0; i < kLegCount; ++i) {
    const float s = model_.leg_angle_rad[i];
    feet[i] = Vec3f(r * std::cos(s), r * std::sin(s), -(height_m - model_.foot.radius_m));
    gamma[i] = model_.gait.ankle_gamma_rad;
  }
  *ik_status = robot_ik_world<float>(model_, trunk, feet, gamma, q, res);
}

void MotionBrainApp::targets(float q[kJointCount]) {
  const float t = static_cast<float>(now_us_ - state_us_) * 1e-6f;
  const float level[3] = {0.0f, 0.0f, 0.0f};
  uint8_t ik = 0;
  const bool odroid_fresh =
      have_odroid_ && static_cast<float>(now_us_ - odroid_us_) * 1e-6f <= params_.odroid_timeout_s;
  const float* rpy = odroid_fresh ? odroid_rpy_ : cmd_.rpy_rad;
  switch (state_) {
    case MotionState::kOff:
    case MotionState::kFault:
      for (int k = 0; k < kJointCount; ++k)
        q[k] = guard_.last_safe()[k];
      return;
    case MotionState::kSit:
    case MotionState::kSitDown:
    case MotionState::kStandUp: {
      // Joint-space motions: smoothstep from where the motion began to the end posture.
      const bool up = state_ == MotionState::kStandUp;
      float q_end[kJointCount];
      if (up) {
        posture(params_.stand_height_m, params_.stand_foot_radius_m, level, q_end, &ik);
      } else {
        posture(params_.sit_height_m, params_.sit_foot_radius_m, level, q_end, &ik);
      }
      const float T = up ? params_.stand_up_s : params_.sit_down_s;
      const float s = smoothstep(t / T);
      for (int k = 0; k < kJointCount; ++k)
        q[k] = q_from_[k] + s * (q_end[k] - q_from_[k]);
      break;
    }
    case MotionState::kStand: {
      // The standing posture at the commanded height and pose, reached from the last targets
      // in joint space (after a walk: the trunk shift and the last steps are taken back here).
      float q_end[kJointCount];
      posture(cmd_.height_m, params_.stand_foot_radius_m, rpy, q_end, &ik);
      const float s = smoothstep(t / params_.settle_s);
      for (int k = 0; k < kJointCount; ++k)
        q[k] = q_from_[k] + s * (q_end[k] - q_from_[k]);
      break;
    }
    case MotionState::kWalk: {
      WalkInput in;
      in.command = odroid_fresh ? odroid_twist_ : cmd_.twist;
      in.gait = cmd_.gait;
      in.height_m = cmd_.height_m;
      for (int i = 0; i < 3; ++i)
        in.rpy_rad[i] = rpy[i];
      in.stop = cmd_.goal != MotionGoal::kWalk;
      in.tilt_rad[0] = attitude_[0];
      in.tilt_rad[1] = attitude_[1];
      in.rate_radps[0] = gyro_radps_[0];
      in.rate_radps[1] = gyro_radps_[1];
      in.q_rad = q_sent_;
      in.contacts = contacts_;
      for (int i = 0; i < 3; ++i)
        in.gravity_b[i] = params_.gravity_filter_s > 0.0f ? -accel_lp_mps2_[i] : 0.0f;
      in.accel_b_mps2[0] = accel_mps2_[0];
      in.accel_b_mps2[1] = accel_mps2_[1];
      for (int i = 0; i < kLegCount; ++i) {
        in.given[i] = given_[i];
        in.given[i].age_s = static_cast<float>(now_us_ - given_us_[i]) * 1e-6f;
      }
      WalkOutput out;
      walk_.update(in, dt_s_, out);
      count(out.verdict);
      for (int k = 0; k < kJointCount; ++k)
        q[k] = out.q_rad[k];
      ik = out.ik_status;
      break;
    }
  }
  if (ik & kIkInvalidInput) {
    enter_fault(FaultReason::kIkInvalid);
  } else if (ik != kIkOk) {
    ++counters_.ik_limited_steps;
  }
}

void MotionBrainApp::step() {
  ++counters_.steps;
  now_us_ = hal_.clock != nullptr ? hal_.clock->now_us() : now_us_ + 10000u;
  poll(tm4c_, dec_tm4c_);
  poll(odroid_, dec_odroid_);
  hal::ImuSample imu{};
  if (hal_.imu != nullptr) {
    if (hal_.imu->read_sample(imu)) {
      // The gravity direction for the ZMP controller (slopes): a low-pass of the specific force,
      // over which a gait's accelerations average out. Non-finite samples are left out.
      const bool finite_accel = std::isfinite(imu.accel1_mps2[0]) &&
                                std::isfinite(imu.accel1_mps2[1]) &&
                                std::isfinite(imu.accel1_mps2[2]);
      // Samples far from |g| carry the trunk's own acceleration (a push, an impact): left out.
      const float a_norm = finite_accel ? std::sqrt(imu.accel1_mps2[0] * imu.accel1_mps2[0] +
                                                    imu.accel1_mps2[1] * imu.accel1_mps2[1] +
                                                    imu.accel1_mps2[2] * imu.accel1_mps2[2])
                                        : 0.0f;
      const bool near_g = std::fabs(a_norm - model_.gravity_mps2) < params_.gravity_gate_mps2;
      if (imu.valid && finite_accel) {
        for (int i = 0; i < 3; ++i)
          accel_mps2_[i] = imu.accel1_mps2[i];
      }
      if (imu.valid && finite_accel && near_g && params_.gravity_filter_s > 0.0f) {
        // The first sample seeds the filter (no 2 s settling from a made-up value).
        const bool first =
            accel_lp_mps2_[0] == 0.0f && accel_lp_mps2_[1] == 0.0f && accel_lp_mps2_[2] == 0.0f;
        const float a = first ? 1.0f : dt_s_ / (params_.gravity_filter_s + dt_s_);
        for (int i = 0; i < 3; ++i)
          accel_lp_mps2_[i] += a * (imu.accel1_mps2[i] - accel_lp_mps2_[i]);
      }
      // The EKF checks the sample (NaN, time) and counts what it refuses.
      if (attitude::attitude_update(att_model_, att_, attitude::attitude_input_from(imu))) {
        const Vec3f rpy = attitude::attitude_rpy(att_);
        for (int i = 0; i < 3; ++i) {
          attitude_[i] = rpy[i];
          gyro_radps_[i] = att_.rate_radps[i];  // bias-corrected
        }
      }
    }
    hal_.imu->request_sample();
  }

  // The link to the TM4C is the servos' only path: without fresh feedback nothing moves.
  if (have_feedback_ && state_ != MotionState::kOff && state_ != MotionState::kFault &&
      static_cast<float>(now_us_ - feedback_us_) * 1e-6f > params_.feedback_timeout_s) {
    enter_fault(FaultReason::kFeedbackLost);
  }
  if (state_ == MotionState::kOff && !have_feedback_) {
    send();
    return;
  }
  // No leg powered (the TM4C's switches, off until the operator enables and after every safety
  // stop): nothing moves, so the motion waits in off and starts again from the measured pose.
  if (!legs_powered_ && state_ != MotionState::kFault) {
    if (state_ != MotionState::kOff)
      enter(MotionState::kOff);
    guard_.seed(q_fb_);
    sending_ = false;
    send();
    return;
  }
  const StateTiming timing{params_.sit_hold_s, params_.stand_up_s, params_.sit_down_s,
                           params_.settle_s};
  const float in_state_s = static_cast<float>(now_us_ - state_us_) * 1e-6f;
  const MotionState next = next_state(state_, in_state_s, cmd_.goal, timing, walk_.stopped());
  if (next != state_) {
    if (next == MotionState::kOff)
      fault_ = FaultReason::kNone;
    enter(next);
  }

  float q[kJointCount];
  targets(q);
  if (state_ == MotionState::kOff) {
    // Nothing is driven: the guard follows the measured pose so that a later start is smooth.
    guard_.seed(q_fb_);
    sending_ = false;
  } else {
    float safe[kJointCount];
    if (!guard_.apply(q, safe)) {
      enter_fault(FaultReason::kNonFiniteTarget);
    }
    for (int k = 0; k < kJointCount; ++k)
      q_sent_[k] = safe[k];
    sending_ = true;
  }
  update_odometry();
  send();
}

void MotionBrainApp::update_odometry() {
  odo_dt_s_ += dt_s_;
  float att[3];
  for (int i = 0; i < 3; ++i) {
    att[i] = attitude_prev_[i];
    attitude_prev_[i] = attitude_[i];
  }
  // Once per joint feedback: the angles and the contacts of one instant (the attitude is this
  // step's, a few ms newer; docs/upper_brain.md "Accuracy in SIL" gives what that costs).
  if (!fresh_feedback_ || !legs_powered_)
    return;  // (attitude_prev_ still follows)
  fresh_feedback_ = false;
  // Legs on the ground: the TM4C's contact switches, and while walking only those the gait
  // also has in stance (a foot dragged at lift-off is not a fixed point), each for at least
  // odometry_settle_s (the joint feedback still shows the foot coming down after touch-down).
  uint8_t stance = 0;
  for (int i = 0; i < kLegCount; ++i) {
    const bool down = ((contacts_ >> i) & 1u) != 0 &&
                      !(state_ == MotionState::kWalk && walk_.phases().leg(i).swing);
    stance_s_[i] = down ? stance_s_[i] + odo_dt_s_ : 0.0f;
    if (down && stance_s_[i] >= params_.odometry_settle_s)
      stance = static_cast<uint8_t>(stance | (1u << i));
  }
  if (!odo_.started || (state_ != MotionState::kWalk && state_ != MotionState::kStand)) {
    // Sitting, standing up, sitting down (the feet slide, the trunk may rest on the ground):
    // no fixed point; x, y are held and z is the trunk over its feet on the ground they stand
    // on (the origin's at first).
    const float ground = odo_.started ? odo_ground_m_ : 0.0f;
    const Vec3f held = odo_.position_m;
    leg_odometry_start(model_, odo_, q_fb_, att, contacts_, ground, cmd_.height_m);
    odo_.position_m.x() = held.x();
    odo_.position_m.y() = held.y();
  } else {
    // Without a known stance leg: the commanded twist, turned by the estimated heading.
    Vec3f v = Vec3f::Zero();
    if (state_ == MotionState::kWalk) {
      const BodyTwist& tw = walk_.twist();
      const float c = std::cos(attitude_[2]), s = std::sin(attitude_[2]);
      v = Vec3f(c * tw.vx_mps - s * tw.vy_mps, s * tw.vx_mps + c * tw.vy_mps, 0.0f);
    }
    leg_odometry_update(model_, odo_, q_fb_, att, stance, v, odo_dt_s_);
    // The ground the stance feet stand on, for when the robot next sits down.
    float z = 0.0f;
    int n = 0;
    for (int i = 0; i < kLegCount; ++i) {
      if ((stance >> i) & 1u) {
        z += odo_.position_m.z() + odo_.foot_m[i].z() - model_.foot.radius_m;
        ++n;
      }
    }
    if (n > 0)
      odo_ground_m_ = z / static_cast<float>(n);
  }
  odo_dt_s_ = 0.0f;
}

void MotionBrainApp::send() {
  const bool tm4c_up = have_feedback_ && static_cast<float>(now_us_ - feedback_us_) * 1e-6f <=
                                             params_.feedback_timeout_s;
  const bool odroid_up =
      have_odroid_ && static_cast<float>(now_us_ - odroid_us_) * 1e-6f <= params_.odroid_timeout_s;
  exi::StatusVector st{};
  st.master_toggles = state_ == MotionState::kFault ? kMasterSuspended
                      : sending_                    ? kMasterOnline
                                                    : kMasterStandby;
  st.feedback_toggles = contacts_;
  st.network_info =
      static_cast<uint16_t>(kSenderRm48 | ((tm4c_up ? 2u : 0u) | (odroid_up ? 4u : 0u))
                                              << exi::status_bits::kNetworkInfoLinksUpShift);
  uint8_t buf[exi::kMaxFrame];
  if (tm4c_ != nullptr) {
    exi::Rm48ToTm4c p{};
    p.status = st;
    p.status.feedback_toggles = 0;  // not the RM48's field on this link
    for (int k = 0; k < kJointCount; ++k)
      p.joint_command_100urad[k] = to_100urad(q_sent_[k]);
    const size_t n = exi::encode(p, seq_tm4c_, buf, sizeof(buf));
    if (n > 0) {
      const size_t w = tm4c_->write(buf, n);
      counters_.bytes_refused += static_cast<uint32_t>(n - w);
      ++counters_.frames_sent;
      seq_tm4c_ = static_cast<uint8_t>(seq_tm4c_ + 1);
    }
  }
  if (odroid_ != nullptr) {
    exi::Rm48ToOdroid p{};
    p.status = st;
    for (int i = 0; i < 3; ++i) {
      p.orientation_rad[i] = attitude_[i];
      p.angular_rate_radps[i] = gyro_radps_[i];
    }
    // Measured, not commanded: the stance legs' odometry in the EKF's axes (its yaw is the
    // orientation's), z the trunk over the ground it was put down on. Before the first joint
    // feedback with the legs powered: the origin at the commanded height.
    for (int i = 0; i < 3; ++i)
      p.trunk_position_m[i] = odo_.position_m[i];
    if (!odo_.started)
      p.trunk_position_m[2] = cmd_.height_m;
    // Feet from the forward kinematics of the joint feedback, body frame.
    const TrunkPose body;
    for (int i = 0; i < kLegCount; ++i) {
      LegPoints pts;
      leg_fk_world<float>(model_, i, body, &q_fb_[kJointsPerLeg * i], pts);
      for (int a = 0; a < 3; ++a)
        p.foot_position_m[3 * i + a] = pts.foot_m[a];
    }
    const size_t n = exi::encode(p, seq_odroid_, buf, sizeof(buf));
    if (n > 0) {
      const size_t w = odroid_->write(buf, n);
      counters_.bytes_refused += static_cast<uint32_t>(n - w);
      ++counters_.frames_sent;
      seq_odroid_ = static_cast<uint8_t>(seq_odroid_ + 1);
    }
  }
}

}  // namespace bluefoot::apps
