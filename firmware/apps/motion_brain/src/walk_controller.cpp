#include "bluefoot/apps/motion_brain/walk_controller.h"

#include <cmath>

#include "bluefoot/kinematics/kinematics.h"

namespace bluefoot::apps {

namespace {

float approach(float x, float target, float max_step) {
  const float d = target - x;
  return x + (d > max_step ? max_step : (d < -max_step ? -max_step : d));
}

float clampf(float x, float lo, float hi) {
  return x < lo ? lo : (x > hi ? hi : x);
}

constexpr float kPi = 3.14159265359f;

float smooth01(float u) {
  return u * u * (3.0f - 2.0f * u);
}

}  // namespace

WalkController::WalkController(const RobotModel& model, const ParamSet& params)
    : model_(model),
      params_(params.motion_brain),
      cpg_model_(cpg_model_for(model, params)),
      foothold_model_(foothold::foothold_model_from(params.foothold, model)),
      zmp_model_(zmp::zmp_model_from(params.zmp)) {
  // The side step's gain is the push reflex's; its input is gated below (update_foothold).
  foothold_model_.disturbance_gain = params_.push_step_gain;
}

Vec3f WalkController::nominal_foot(int leg, float height_m) const {
  const float sigma = model_.leg_angle_rad[leg];
  const float r = model_.hip_offset_m + params_.stand_foot_radius_m;
  // The foot sphere's centre is one radius above the contact plane.
  return Vec3f(r * std::cos(sigma), r * std::sin(sigma), -(height_m - model_.foot.radius_m));
}

cpg::CpgModel cpg_model_for(const RobotModel& model, const ParamSet& params) {
  cpg::CpgModel m = cpg::cpg_model_from(params.cpg, model);
  // The stance fractions are the gait's, tuned with the rest of it (docs/gait.md).
  m.duty_factor[static_cast<int>(cpg::Gait::kTrot)] = params.motion_brain.trot_duty;
  m.duty_factor[static_cast<int>(cpg::Gait::kWalk)] = params.motion_brain.walk_duty;
  return m;
}

void WalkController::start(GaitKind gait) {
  phases_.reset(gait, gait == GaitKind::kTrot ? params_.trot_duty : params_.walk_duty);
  // The CPG starts locked in the gait's pattern with front-left at lift-off (phase 0.5 of the
  // oscillator), as the clock does.
  const cpg::Gait g = gait == GaitKind::kTrot ? cpg::Gait::kTrot : cpg::Gait::kWalk;
  cpg::cpg_reset(cpg_model_, cpg_, g, 0.5f);
  cpg_out_ = cpg::CpgOutput{};
  foothold::foothold_reset(foothold_model_, foothold_);
  zmp::zmp_reset(zmp_);
  push_ = PushReflexState{};
  zmp_out_.offset_m[0] = zmp_out_.offset_m[1] = 0.0f;
  for (int i = 0; i < kLegCount; ++i) {
    last_foot_m_[i] = nominal_foot(i, params_.stand_height_m);
    adopt_[i] = false;
  }
  twist_ = BodyTwist{0.0f, 0.0f, 0.0f};
  shift_m_ = Vec3f::Zero();
  zero_twist_s_ = 0.0f;
  stopped_ = false;
}

void WalkController::update(const WalkInput& in, float dt_s, WalkOutput& out) {
  // Twist: ramp toward the command (or zero when stopping) at the acceleration limits.
  const BodyTwist want = in.stop ? BodyTwist{0.0f, 0.0f, 0.0f} : in.command;
  const float dv = params_.accel_mps2 * dt_s;
  twist_.vx_mps = approach(twist_.vx_mps, want.vx_mps, dv);
  twist_.vy_mps = approach(twist_.vy_mps, want.vy_mps, dv);
  twist_.wz_radps = approach(twist_.wz_radps, want.wz_radps, params_.turn_accel_radps2 * dt_s);

  // Stride frequency and step height grow with the fastest foot's speed over the ground.
  const float r_foot = model_.hip_offset_m + params_.stand_foot_radius_m;
  const float speed =
      std::hypot(twist_.vx_mps, twist_.vy_mps) + std::fabs(twist_.wz_radps) * r_foot;
  // The frequency law is the trot's; other duty factors keep the trot's swing time (the swing
  // is what the servos' speed limits), so the walk's stride is (1 - 0.75) / (1 - 0.5) = 1/2 as
  // frequent at the same speed.
  const float trot_freq =
      clampf(params_.stride_freq_min_hz + params_.stride_freq_gain_hz_per_mps * speed,
             params_.stride_freq_min_hz, params_.stride_freq_max_hz);
  freq_hz_ = trot_freq * (1.0f - phases_.duty()) / (1.0f - params_.trot_duty);
  const float duty = in.gait == GaitKind::kTrot ? params_.trot_duty : params_.walk_duty;
  if (params_.use_cpg) {
    // The CPG (eq. 5.1-5.4) with its reflexes (eq. 5.2-5.3). It runs in its own time: the step
    // is scaled so that it turns at this stride frequency rather than at its own law's (a time
    // scaling keeps its limit cycle, its locking and its phase pattern).
    cpg::CpgInput ci;
    ci.gait = in.gait == GaitKind::kTrot ? cpg::Gait::kTrot : cpg::Gait::kWalk;
    ci.speed_mps = std::hypot(twist_.vx_mps, twist_.vy_mps);
    ci.turn_rate_radps = twist_.wz_radps;
    ci.reflex_enabled = params_.reflex_enabled;
    ci.trunk_rate_radps[0] = in.rate_radps[0];
    ci.trunk_rate_radps[1] = in.rate_radps[1];
    for (int i = 0; i < kLegCount; ++i) {
      ci.foot_xy_m[i][0] = last_foot_m_[i].x();
      ci.foot_xy_m[i][1] = last_foot_m_[i].y();
    }
    const float f_own = cpg::cpg_frequency_hz(cpg_model_, ci.speed_mps, ci.turn_rate_radps);
    cpg::cpg_update(cpg_model_, cpg_, ci, dt_s * freq_hz_ / f_own, cpg_out_);
    phases_.set_from_cpg(cpg_out_, in.gait);
    if (params_.use_foothold) {
      update_foothold(in, dt_s, out);
      return;
    }
  } else {
    phases_.update(dt_s, freq_hz_, in.gait, duty, params_.gait_blend_s);
  }
  const float step_h = clampf(params_.step_height_min_m + params_.step_height_gain_s * speed,
                              params_.step_height_min_m, params_.step_height_max_m);
  const float stance_s = phases_.duty() / freq_hz_;

  // Four-beat walk: the trunk moves away from the leg that swings, so that the COG stays on the
  // side of the supporting diagonal where the third supporting foot is. In the walk's sequence
  // (FL, RR, FR, RL) the COG must cross a diagonal at every touch-down, so each leg's weight
  // ramps in before its lift-off and out after its touch-down, and the crossing is smooth.
  // A trot needs none (its support is the diagonal itself).
  Vec3f nominal[kLegCount];
  for (int i = 0; i < kLegCount; ++i) {
    nominal[i] = nominal_foot(i, in.height_m);
  }
  shift_m_ = Vec3f::Zero();
  const float walkness =
      clampf((phases_.duty() - params_.trot_duty) / (params_.walk_duty - params_.trot_duty + 1e-6f),
             0.0f, 1.0f);
  if (walkness > 0.0f && params_.walk_sway_m > 0.0f) {
    const float r = params_.walk_sway_ramp;
    const float sw = 1.0f - phases_.duty();
    for (int i = 0; i < kLegCount; ++i) {
      const float x = wrap01(phases_.phase(i) + r);
      float w = 0.0f;
      if (x < r) {
        w = smooth01(x / r);
      } else if (x < r + sw) {
        w = 1.0f;
      } else if (x < 2.0f * r + sw) {
        w = 1.0f - smooth01((x - r - sw) / r);
      }
      const Vec3f u(nominal[i].x(), nominal[i].y(), 0.0f);
      shift_m_ -= u.normalized() * (w * params_.walk_sway_m * walkness);
    }
  }

  // On a slope the trunk stands parallel to the ground and gravity pulls its COG downhill of
  // the support by H tan(tilt), H the COG's height over the foot centres: the trunk moves that
  // far uphill (x forward against pitch, y left with roll; REP-103 signs).
  const float H = in.height_m - model_.foot.radius_m;
  const float k = params_.slope_shift_gain;
  const float tp = clampf(in.tilt_rad[1], -params_.max_slope_rad, params_.max_slope_rad);
  const float tr = clampf(in.tilt_rad[0], -params_.max_slope_rad, params_.max_slope_rad);
  shift_m_ += Vec3f(-k * H * std::tan(tp), k * H * std::tan(tr), 0.0f);

  // Foot targets in the heading frame, then the IK with the commanded trunk orientation.
  TrunkPose trunk;
  trunk.position_m = shift_m_;
  trunk.rpy_rad = Vec3f(in.rpy_rad[0], in.rpy_rad[1], in.rpy_rad[2]);
  float gamma[kLegCount];
  IkResult res[kLegCount];
  for (int i = 0; i < kLegCount; ++i) {
    // The servos follow their goals about servo_lead_s late (50 Hz goals, the AX-12A's
    // compliance slope and the link): the foot targets are taken that far ahead in the stride.
    const LegPhase ahead =
        split_phase(phases_.phase(i) + params_.servo_lead_s * freq_hz_, phases_.duty());
    out.foot_m[i] =
        foot_target(nominal[i], twist_, stance_s, step_h, ahead, params_.swing_reach_fraction);
    gamma[i] = model_.gait.ankle_gamma_rad;
  }
  out.ik_status = robot_ik_world<float>(model_, trunk, out.foot_m, gamma, out.q_rad, res);
  for (int i = 0; i < kLegCount; ++i) {
    last_foot_m_[i] = out.foot_m[i] - shift_m_;  // relative to the trunk, for the reflexes
  }

  // Stopping: once the twist is zero, every leg steps once more onto its nominal point; at the
  // first touch-down boundary after a whole stride all feet are down (the standing posture then
  // takes the trunk shift back in joint space, on four feet).
  const bool still = twist_.vx_mps == 0.0f && twist_.vy_mps == 0.0f && twist_.wz_radps == 0.0f;
  zero_twist_s_ = (in.stop && still) ? zero_twist_s_ + dt_s : 0.0f;
  stopped_ = in.stop && zero_twist_s_ * freq_hz_ >= 1.0f && phases_.touched_down();
}

// The thesis's chain (docs/gait.md, "Using the libraries"): the foothold controller (eq. 5.7-5.9)
// moves the feet in its ground-fixed walk frame W after the virtual body, on the CPG's schedule;
// the ZMP controller (eq. 5.10-5.13) places the trunk; the IK takes both in W.
void WalkController::update_foothold(const WalkInput& in, float dt_s, WalkOutput& out) {
  foothold::FootholdInput fi;
  fi.velocity_mps[0] = twist_.vx_mps;
  fi.velocity_mps[1] = twist_.vy_mps;
  fi.turn_rate_radps = twist_.wz_radps;
  foothold::foothold_schedule_from_cpg(cpg_out_, fi);
  // Push reflex (docs/gait.md, "Push reflex"): while the trunk's horizontal specific force says
  // it is pushed, eq. 5.8's side step acts and the swing feet are set down (their eq. 5.9 lift
  // scaled by push_lift_scale), so that the trot stands on four feet instead of tipping about its
  // stance diagonal. Ungated, the side step rocks the undisturbed trot through the servos' lag.
  const PushReflexParams pr{params_.push_accel_filter_s, params_.push_accel_threshold_mps2,
                            params_.push_hold_s};
  const bool pushed = push_reflex_update(pr, push_, in.accel_b_mps2, dt_s);
  if (!pushed) {
    fi.disturbance_xy_radps[0] = fi.disturbance_xy_radps[1] = 0.0f;
  }
  fi.stance_time_s = phases_.duty() / freq_hz_;  // the CPG runs time-scaled (above)
  // The servos follow their goals about servo_lead_s late (the AX-12A's time constant behind
  // 50 Hz goals and the links): the foothold controller is given the CPG's schedule that far
  // ahead, so the feet lift and land on the CPG's time rather than servo_lead_s after it. The
  // lift profile stays eq. 5.9's y2 / sqrt(Gamma) (a half sine of the swing's time on the limit
  // cycle), scaled by the oscillator's radius, which the reflex's Psi_M lowers (eq. 5.2).
  const float swing_s = (1.0f - phases_.duty()) / freq_hz_;
  const float amp = cpg_out_.amplitude > 0.0f ? 1.0f / cpg_out_.amplitude : 0.0f;
  for (int i = 0; i < kLegCount; ++i) {
    const LegPhase ahead =
        split_phase(phases_.phase(i) + params_.servo_lead_s * freq_hz_, phases_.duty());
    const float radius = std::hypot(cpg_out_.y1[i], cpg_out_.y2[i]) * amp;
    fi.swing[i] = ahead.swing;
    fi.swing_progress[i] = ahead.swing ? ahead.progress : 0.0f;
    fi.lift[i] = ahead.swing ? radius * std::sin(kPi * ahead.progress) : 0.0f;
    if (pushed)
      fi.lift[i] *= params_.push_lift_scale;
    fi.time_to_touchdown_s[i] = ahead.swing ? (1.0f - ahead.progress) * swing_s : 0.0f;
  }
  fi.contacts_valid = true;
  for (int i = 0; i < kLegCount; ++i)
    fi.contact[i] = ((in.contacts >> i) & 1u) != 0;
  adopt_given(in, fi, swing_s, out);
  foothold::FootholdOutput fo;
  foothold::foothold_update(foothold_model_, foothold_, fi, dt_s, fo);
  // Heights in W are measured from the foot-sphere centres.
  const float h = in.height_m - model_.foot.radius_m;
  const TrunkPose trunk =
      foothold::foothold_trunk_pose(foothold_, zmp_.offset_m, h, in.rpy_rad[0], in.rpy_rad[1]);
  float gamma[kLegCount];
  IkResult res[kLegCount];
  for (int i = 0; i < kLegCount; ++i) {
    out.foot_m[i] = fo.foot_m[i];
    gamma[i] = model_.gait.ankle_gamma_rad;
  }
  out.ik_status = robot_ik_world<float>(model_, trunk, out.foot_m, gamma, out.q_rad, res);
  zmp::ZmpInput zi;
  zi.trunk = trunk;
  for (int k = 0; k < kJointCount; ++k)
    zi.q_rad[k] = in.q_rad != nullptr ? in.q_rad[k] : out.q_rad[k];
  // The trot stands on one diagonal at a time, a line the static ZMP cannot be kept inside; both
  // diagonals cross at the centre of the four feet, so the trot's target is that centre (all
  // weights 1: the whole COG over it). The walk, statically stable, uses the CPG's support with
  // its lead; between them the weights blend with the duty factor.
  const float walkness =
      clampf((phases_.duty() - params_.trot_duty) / (params_.walk_duty - params_.trot_duty + 1e-6f),
             0.0f, 1.0f);
  for (int i = 0; i < kLegCount; ++i) {
    const float mu = cpg::cpg_support_weight(cpg_model_, cpg_, i, params_.zmp_lead_cycles);
    zi.support_weight[i] = walkness * mu + (1.0f - walkness);
    zi.foot_m[i] = fo.foot_m[i];
  }
  // Gravity in W: the trunk frame turned by the trunk's heading (its pitch in W is the commanded
  // one, small). Only its fore-aft part is used (slopes up and down the way it walks): the
  // trunk's own roll after a sideways push reads as a side slope and moved the trunk the wrong
  // way (SIL: a 70 N push tipped it over, 90 N without). The ZMP library replaces a zero
  // direction by -z.
  const float gx = in.gravity_b[0];
  const float cy = std::cos(trunk.rpy_rad[2]), sy = std::sin(trunk.rpy_rad[2]);
  zi.gravity_dir = Vec3f(cy * gx, sy * gx, in.gravity_b[2]);
  zmp::zmp_update(zmp_model_, model_, zmp_, zi, dt_s, zmp_out_);
  shift_m_ = Vec3f(zmp_.offset_m[0], zmp_.offset_m[1], 0.0f);
  foothold::foothold_feet_in_body(trunk, fo.foot_m, last_foot_m_);
  const bool still = twist_.vx_mps == 0.0f && twist_.vy_mps == 0.0f && twist_.wz_radps == 0.0f;
  zero_twist_s_ = (in.stop && still) ? zero_twist_s_ + dt_s : 0.0f;
  stopped_ = in.stop && zero_twist_s_ * freq_hz_ >= 1.0f && phases_.touched_down();
}

// A leg's given foothold is judged once, at its lift-off, against the controller's own foothold
// for that touch-down (eq. 5.7 run forward by the swing and the lead, as foothold_update does)
// and the trunk pose planned for the touch-down (the virtual body there, the ZMP offset of now);
// an adopted one is the swing's target (eq. 5.8's p*_i) until the leg is down again.
void WalkController::adopt_given(const WalkInput& in, foothold::FootholdInput& fi, float swing_s,
                                 WalkOutput& out) {
  const foothold::FootholdState& s = foothold_;
  const Vec3f v_b(fi.velocity_mps[0], fi.velocity_mps[1], 0.0f);
  const float w = fi.turn_rate_radps;
  const float t_lead = foothold_model_.stride_lead * 0.5f * fi.stance_time_s;
  const AdoptionLimits lim{params_.foothold_timeout_s, params_.foothold_max_offset_m,
                           model_.gait.ankle_gamma_rad};
  for (int i = 0; i < kLegCount; ++i) {
    if (!fi.swing[i]) {
      adopt_[i] = false;  // down: the next swing is judged at its lift-off
    } else if (!s.swing[i] && in.given[i].valid) {
      const float ttd = fi.time_to_touchdown_s[i] > 0.0f ? fi.time_to_touchdown_s[i] : swing_s;
      const Vec3f own =
          foothold::foothold_own_foothold(foothold_model_, s, v_b, w, t_lead + ttd, i);
      TrunkPose td;
      const float c = std::cos(s.yaw_rad), sn = std::sin(s.yaw_rad);
      td.position_m = Vec3f(s.body_m.x() + ttd * (c * v_b.x() - sn * v_b.y()) + zmp_.offset_m[0],
                            s.body_m.y() + ttd * (sn * v_b.x() + c * v_b.y()) + zmp_.offset_m[1],
                            s.body_m.z() + in.height_m - model_.foot.radius_m);
      td.rpy_rad = Vec3f(in.rpy_rad[0], in.rpy_rad[1], s.yaw_rad + w * ttd);
      const Vec3f given_w = in.given[i].p_walk_m - s.origin_m;
      out.verdict[i] = judge_given_foothold(model_, i, in.given[i], given_w, own, td, lim);
      adopt_[i] = out.verdict[i] == FootholdVerdict::kAdopted;
      adopt_m_[i] = in.given[i].p_walk_m;
    }
    fi.external_valid[i] = adopt_[i];
    if (adopt_[i]) {
      fi.external_foothold_m[i] = adopt_m_[i] - s.origin_m;
    }
  }
}

}  // namespace bluefoot::apps
