// The lower brain's inputs as plain filters: a debounced binary input (foot switches, the power
// fault flag) and the battery monitor (first-order low-pass, 3S thresholds with hysteresis and a
// trip delay). `update(sample, dt)` style, no HAL.
#pragma once

#include <cstdint>

namespace bluefoot::apps {

/// A binary input that changes state only after the raw level has differed from it for
/// `debounce_us` without interruption.
class Debounced {
 public:
  explicit Debounced(uint32_t debounce_us = 0, bool initial = false)
      : debounce_us_(debounce_us), state_(initial) {}
  /// One sample of the raw level, `dt_us` after the previous one. Returns the debounced state.
  bool update(bool raw, uint32_t dt_us);
  bool state() const { return state_; }

 private:
  uint32_t debounce_us_;
  bool state_;
  uint32_t differing_us_ = 0;
};

/// One 3S battery net: volts from the ADC pin through the divider, filtered; `low` latches after
/// the filtered value stays under low_V for trip_us and clears only above recover_V.
class BatteryMonitor {
 public:
  BatteryMonitor(float tau_s, float low_V, float recover_V, uint32_t trip_us)
      : tau_s_(tau_s), low_V_(low_V), recover_V_(recover_V), trip_us_(trip_us) {}
  /// `pack_V` measured now, `dt_us` after the previous sample. A NaN or negative reading counts
  /// as 0 V (a dead measurement is treated as a flat battery, never ignored).
  void update(float pack_V, uint32_t dt_us);
  float volts() const { return filtered_V_; }
  bool low() const { return low_; }

 private:
  float tau_s_, low_V_, recover_V_;
  uint32_t trip_us_;
  bool started_ = false;
  float filtered_V_ = 0.0f;
  bool low_ = true;  ///< until measured above recover_V, the battery is not trusted
  uint32_t under_us_ = 0;
};

}  // namespace bluefoot::apps
