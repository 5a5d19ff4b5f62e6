// RTI counter 0 as the monotonic clock (FRC0 at 1 MHz = microseconds) and compare 0 as the
// periodic tick (hal::Clock).
#pragma once

#include <cstdint>

#include "bluefoot/hal/clock.h"

namespace bluefoot::rm48 {

class RtiClock final : public hal::Clock {
 public:
  /// Prescale CPUC0 = RTICLK / 1 MHz - 1, compare 0 every `tick_us`, interrupt on, counter
  /// enabled last. False if RTICLK is not a whole number of MHz or tick_us is 0.
  bool init(uint32_t rticlk_hz, uint32_t tick_us);
  /// The compare-0 interrupt handler.
  void isr();
  uint32_t ticks() const { return ticks_; }
  uint64_t now_us() const override;

 private:
  volatile uint32_t ticks_ = 0;
  mutable uint32_t last_frc_ = 0;
  mutable uint64_t high_ = 0;  ///< wraps of the 32-bit FRC0, times 2^32
};

}  // namespace bluefoot::rm48
