#include "bluefoot/apps/motion_brain/gait_phases.h"

#include <cmath>

namespace bluefoot::apps {

void gait_offsets(GaitKind g, float out[kLegCount]) {
  static constexpr float kTrot[kLegCount] = {0.0f, 0.5f, 0.0f, 0.5f};
  static constexpr float kWalk[kLegCount] = {0.0f, 0.75f, 0.25f, 0.5f};
  const float* src = g == GaitKind::kTrot ? kTrot : kWalk;
  for (int i = 0; i < kLegCount; ++i) {
    out[i] = src[i];
  }
}

void GaitPhases::reset(GaitKind g, float duty) {
  master_ = 0.0f;
  gait_offsets(g, offset_);
  duty_ = duty;
  target_ = g;
  for (int i = 0; i < kLegCount; ++i) {
    was_swing_[i] = leg(i).swing;
  }
  from_cpg_ = false;
  touched_down_ = false;
  touch_downs_ = 0;
}

void GaitPhases::update(float dt_s, float freq_hz, GaitKind g, float duty_target, float blend_s) {
  target_ = g;
  master_ = wrap01(master_ + freq_hz * dt_s);
  // Offsets and duty move toward the target at a constant rate: the largest offset change (half
  // a stride) and the duty change take blend_s each; the shortest way round the circle.
  float want[kLegCount];
  gait_offsets(g, want);
  const float rate = blend_s > 0.0f ? dt_s / blend_s : 1.0f;
  for (int i = 0; i < kLegCount; ++i) {
    float d = want[i] - offset_[i];
    d -= std::floor(d + 0.5f);  // into [-0.5, 0.5)
    const float step = 0.5f * rate;
    offset_[i] = wrap01(offset_[i] + (d > step ? step : (d < -step ? -step : d)));
  }
  const float dd = duty_target - duty_;
  const float dstep = 0.25f * rate;
  duty_ += dd > dstep ? dstep : (dd < -dstep ? -dstep : dd);
  from_cpg_ = false;
  count_touch_downs();
}

void GaitPhases::set_from_cpg(const cpg::CpgOutput& out, GaitKind g) {
  constexpr float kPi = 3.14159265359f;
  target_ = g;
  duty_ = out.duty_factor;
  for (int i = 0; i < kLegCount; ++i) {
    float alpha = -std::atan2(out.y2[i], out.y1[i]);
    if (alpha < 0.0f)
      alpha += 2.0f * kPi;
    const float since_touch_down =
        alpha < kPi ? duty_ * alpha / kPi : duty_ + (1.0f - duty_) * (alpha - kPi) / kPi;
    cpg_phase_[i] = wrap01(since_touch_down - duty_);
  }
  from_cpg_ = true;
  count_touch_downs();
}

void GaitPhases::count_touch_downs() {
  touched_down_ = false;
  for (int i = 0; i < kLegCount; ++i) {
    const bool swing = leg(i).swing;
    if (was_swing_[i] && !swing) {
      touched_down_ = true;
      ++touch_downs_;
    }
    was_swing_[i] = swing;
  }
}

// Leg i runs offset_i of a stride behind leg 1: its touch-down phase relative to leg 1.
float GaitPhases::phase(int leg) const {
  if (from_cpg_)
    return cpg_phase_[leg];
  return wrap01(master_ - offset_[leg]);
}

}  // namespace bluefoot::apps
