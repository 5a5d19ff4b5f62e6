#include "bluefoot/apps/lower_brain/inputs.h"

#include <cmath>

namespace bluefoot::apps {

bool Debounced::update(bool raw, uint32_t dt_us) {
  if (raw == state_) {
    differing_us_ = 0;
    return state_;
  }
  differing_us_ += dt_us;
  if (differing_us_ >= debounce_us_) {
    state_ = raw;
    differing_us_ = 0;
  }
  return state_;
}

void BatteryMonitor::update(float pack_V, uint32_t dt_us) {
  const float v = (std::isnan(pack_V) || pack_V < 0.0f) ? 0.0f : pack_V;
  const float dt_s = static_cast<float>(dt_us) * 1e-6f;
  if (!started_) {
    filtered_V_ = v;  // start at the first reading, not at 0 V
    started_ = true;
  } else {
    // First-order low-pass, exact for a constant input over the step.
    const float a = tau_s_ > 0.0f ? 1.0f - std::exp(-dt_s / tau_s_) : 1.0f;
    filtered_V_ += a * (v - filtered_V_);
  }
  if (filtered_V_ < low_V_) {
    under_us_ = under_us_ + dt_us < trip_us_ ? under_us_ + dt_us : trip_us_;
    if (under_us_ >= trip_us_) {
      low_ = true;
    }
  } else {
    under_us_ = 0;
    if (filtered_V_ > recover_V_) {
      low_ = false;
    }
  }
}

}  // namespace bluefoot::apps
