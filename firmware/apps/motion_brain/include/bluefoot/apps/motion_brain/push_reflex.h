#pragma once
// Push reflex gate (docs/gait.md, "Push reflex"): on while the trunk's low-passed horizontal
// specific force says it is being pushed, and for a hold time after.
//
// The accelerometer sees a push at once (60 N on 2 kg: 30 m/s^2) and does not see the gait's own
// rocking much; the estimated tipping rate (eq. 5.2's eps) lags it by 30-50 ms, and the side step
// it drives feeds back into it through the AX-12A's lag, which keeps a rate gate on.

#include <cmath>

namespace bluefoot::apps {

struct PushReflexParams {
  float filter_s;   ///< time constant of the low-pass of |a_xy| [s]; 0: none
  float threshold;  ///< filtered |a_xy| that switches the reflex on [m/s^2]
  float hold_s;     ///< on for this long after the last excess [s]
};

struct PushReflexState {
  float a_lp[2] = {0.0f, 0.0f};  ///< low-passed a_xy, trunk frame [m/s^2]
  float hold_left_s = 0.0f;      ///< time the reflex stays on [s]
};

/// One step with the trunk's horizontal specific force `a_xy` (trunk frame, m/s^2); true while
/// the reflex is on. A non-finite sample counts as zero (it must not switch the reflex on or
/// stick the filter).
inline bool push_reflex_update(const PushReflexParams& p, PushReflexState& s, const float a_xy[2],
                               float dt_s) {
  // The components are filtered, not the magnitude: a push keeps its direction for its whole
  // duration, the gait's impacts change theirs from sample to sample and cancel.
  const float a = p.filter_s > 0.0f ? std::fmin(1.0f, dt_s / p.filter_s) : 1.0f;
  for (int k = 0; k < 2; ++k) {
    const float x = std::isfinite(a_xy[k]) ? a_xy[k] : 0.0f;
    s.a_lp[k] += a * (x - s.a_lp[k]);
  }
  if (std::hypot(s.a_lp[0], s.a_lp[1]) > p.threshold) {
    s.hold_left_s = p.hold_s;
  } else {
    s.hold_left_s = std::fmax(0.0f, s.hold_left_s - dt_s);
  }
  return s.hold_left_s > 0.0f;
}

}  // namespace bluefoot::apps
