#include "bluefoot/apps/motion_brain/gait_pattern.h"

#include <cmath>

namespace bluefoot::apps {

namespace {
constexpr float kTwoPi = 6.28318530718f;
}

float wrap01(float x) {
  if (!std::isfinite(x)) {
    return 0.0f;
  }
  float r = x - std::floor(x);
  return r >= 1.0f ? 0.0f : r;
}

Vec3f body_velocity_at(const BodyTwist& twist, const Vec3f& p_m) {
  return Vec3f(twist.vx_mps - twist.wz_radps * p_m.y(), twist.vy_mps + twist.wz_radps * p_m.x(),
               0.0f);
}

LegPhase split_phase(float phase, float duty) {
  const float p = wrap01(phase);
  const float swing_len = 1.0f - duty;
  if (p < swing_len) {
    return LegPhase{true, p / swing_len};
  }
  return LegPhase{false, (p - swing_len) / duty};
}

Vec3f foot_target(const Vec3f& nominal_m, const BodyTwist& twist, float stance_time_s,
                  float step_height_m, const LegPhase& phase, float reach) {
  // Stride of the stance foot relative to the body: it travels -L from +L/2 to -L/2.
  const Vec3f L = body_velocity_at(twist, nominal_m) * stance_time_s;
  const float s = phase.progress < 0.0f ? 0.0f : (phase.progress > 1.0f ? 1.0f : phase.progress);
  Vec3f p = nominal_m;
  if (phase.swing) {
    // Horizontal: a cycloid, zero velocity relative to the body at lift-off and touch-down.
    // Vertical: a half sine, which lifts the foot off at once (a (1 - cos) / 2 bump lifts it so
    // slowly that the lagging servos drag it forward on the ground for a tenth of the stride:
    // measured, 24 % of the speed lost and the touch-downs 0.1 stride off the trot pattern).
    // The horizontal return ends before the foot comes down (swing_reach_fraction of the swing),
    // so a foot that meets the ground early (an uphill slope, a bump) lands without sliding.
    const float u = s >= reach ? 1.0f : s / reach;
    const float x = u - std::sin(kTwoPi * u) / kTwoPi;
    p += L * (x - 0.5f);
    p.z() += step_height_m * std::sin(0.5f * kTwoPi * s);
  } else {
    p += L * (0.5f - s);
  }
  return p;
}

}  // namespace bluefoot::apps
