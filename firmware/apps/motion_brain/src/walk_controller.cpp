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

}  // namespace

WalkController::WalkController(const RobotModel& model, const MotionBrainParams& params)
    : model_(model), params_(params) {}

Vec3f WalkController::nominal_foot(int leg, float height_m) const {
  const float sigma = model_.leg_angle_rad[leg];
  const float r = model_.hip_offset_m + params_.stand_foot_radius_m;
  // The foot sphere's centre is one radius above the contact plane.
  return Vec3f(r * std::cos(sigma), r * std::sin(sigma), -(height_m - model_.foot.radius_m));
}

void WalkController::start(GaitKind gait) {
  phases_.reset(gait, gait == GaitKind::kTrot ? params_.trot_duty : params_.walk_duty);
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
  freq_hz_ = clampf(params_.stride_freq_min_hz + params_.stride_freq_gain_hz_per_mps * speed,
                    params_.stride_freq_min_hz, params_.stride_freq_max_hz);
  const float duty = in.gait == GaitKind::kTrot ? params_.trot_duty : params_.walk_duty;
  phases_.update(dt_s, freq_hz_, in.gait, duty, params_.gait_blend_s);
  const float step_h = clampf(params_.step_height_min_m + params_.step_height_gain_s * speed,
                              params_.step_height_min_m, params_.step_height_max_m);
  const float stance_s = phases_.duty() / freq_hz_;

  // Four-beat walk: shift the trunk toward the centroid of the three legs that carry it while
  // the fourth swings or is about to (the leg nearest its lift-off), so that the COG stays
  // inside the support triangle. A trot needs none (its support is a diagonal line).
  Vec3f nominal[kLegCount];
  for (int i = 0; i < kLegCount; ++i) {
    nominal[i] = nominal_foot(i, in.height_m);
  }
  Vec3f shift_target = Vec3f::Zero();
  const float walkness =
      clampf((phases_.duty() - params_.trot_duty) / (params_.walk_duty - params_.trot_duty + 1e-6f),
             0.0f, 1.0f);
  if (walkness > 0.0f && params_.walk_sway_gain > 0.0f) {
    int lifted = 0;
    float best = 2.0f;
    for (int i = 0; i < kLegCount; ++i) {
      const float p = phases_.phase(i);
      const float to_lift = phases_.leg(i).swing ? 0.0f : 1.0f - p;  // strides to lift-off
      if (to_lift < best) {
        best = to_lift;
        lifted = i;
      }
    }
    Vec3f c = Vec3f::Zero();
    for (int i = 0; i < kLegCount; ++i) {
      if (i != lifted)
        c += nominal[i];
    }
    c /= 3.0f;
    shift_target = Vec3f(c.x(), c.y(), 0.0f) * (params_.walk_sway_gain * walkness);
  }
  // First-order approach with a time constant of an eighth of a stride.
  const float tau = 0.125f / freq_hz_;
  shift_m_ += (shift_target - shift_m_) * clampf(dt_s / tau, 0.0f, 1.0f);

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
    out.foot_m[i] = foot_target(nominal[i], twist_, stance_s, step_h, ahead);
    gamma[i] = model_.gait.ankle_gamma_rad;
  }
  out.ik_status = robot_ik_world<float>(model_, trunk, out.foot_m, gamma, out.q_rad, res);

  // Stopping: once the twist is zero, every leg steps once more onto its nominal point; at the
  // first touch-down boundary after a whole stride all feet are down (the standing posture then
  // takes the trunk shift back in joint space, on four feet).
  const bool still = twist_.vx_mps == 0.0f && twist_.vy_mps == 0.0f && twist_.wz_radps == 0.0f;
  zero_twist_s_ = (in.stop && still) ? zero_twist_s_ + dt_s : 0.0f;
  stopped_ = in.stop && zero_twist_s_ * freq_hz_ >= 1.0f && phases_.touched_down();
}

}  // namespace bluefoot::apps
