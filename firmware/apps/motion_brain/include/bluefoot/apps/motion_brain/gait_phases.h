// The phase of each leg. Until the CPG library (firmware/lib/cpg) is in, a phase clock: one
// phase advancing at the stride frequency and each leg offset from it by the gait's offsets,
// blended from one gait to the other over a blend time. The CPG replaces it behind the same
// interface (phase of leg i = atan2(y2_i, y1_i) / 2 pi, swing while y2_i > 0).
#pragma once

#include <cstdint>

#include "bluefoot/apps/motion_brain/gait_pattern.h"
#include "bluefoot/cpg/cpg_types.h"
#include "bluefoot/robot_model/robot_model.h"

namespace bluefoot::apps {

enum class GaitKind : uint8_t { kTrot = 0, kWalk = 1 };

/// How far (in strides) each leg runs behind leg 1 (front-left), in the order FL, RL, RR, FR. Trot:
/// the diagonal pairs together, the pairs half a stride apart (0, 0.5, 0, 0.5). Walk: the four-beat
/// sequence FL, RR, FR, RL, each leg a quarter stride after the one before (0, 0.75, 0.25, 0.5):
/// a hind foot lands before the front foot of its side lifts (the lateral-sequence walk).
void gait_offsets(GaitKind g, float out[kLegCount]);

class GaitPhases {
 public:
  void reset(GaitKind g, float duty);
  /// Advances by dt at `freq_hz`; the offsets and duty move toward `g`'s over `blend_s`.
  void update(float dt_s, float freq_hz, GaitKind g, float duty_target, float blend_s);
  /// Takes the phases from the CPG instead of the clock: each oscillator's forward angle
  /// alpha = -atan2(y2, y1) (0 at touch-down, stance while alpha < pi) turned into time since
  /// lift-off with the CPG's duty factor (eq. 5.4 runs each half at its own constant rate).
  void set_from_cpg(const cpg::CpgOutput& out, GaitKind g);
  float phase(int leg) const;  ///< [0, 1), 0 = lift-off
  LegPhase leg(int leg) const { return split_phase(phase(leg), duty_); }
  float duty() const { return duty_; }
  GaitKind gait() const { return target_; }
  /// True on the update in which some leg went from swing to stance.
  bool touched_down() const { return touched_down_; }
  /// Number of touch-downs since reset (all legs).
  uint32_t touch_downs() const { return touch_downs_; }

 private:
  void count_touch_downs();

  float master_ = 0.0f;
  bool from_cpg_ = false;
  float cpg_phase_[kLegCount] = {};
  float offset_[kLegCount] = {};
  float duty_ = 0.5f;
  GaitKind target_ = GaitKind::kTrot;
  bool was_swing_[kLegCount] = {};
  bool touched_down_ = false;
  uint32_t touch_downs_ = 0;
};

}  // namespace bluefoot::apps
