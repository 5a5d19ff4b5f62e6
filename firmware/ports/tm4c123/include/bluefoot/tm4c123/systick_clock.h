// SysTick as the monotonic clock and the periodic tick of the TM4C port (hal::Clock).
#pragma once

#include <cstdint>

#include "bluefoot/hal/clock.h"

namespace bluefoot::tm4c123 {

class SysTickClock final : public hal::Clock {
 public:
  /// RELOAD = clock_hz / tick_hz - 1 (80 MHz, 1 kHz: 79 999; docs/hardware_facts.md 2), system
  /// clock source, interrupt on, enable last. False if the reload does not fit 24 bits.
  bool init(uint32_t clock_hz, uint32_t tick_hz);
  /// SysTick_Handler calls this.
  void isr() { ticks_ = ticks_ + 1U; }
  uint32_t ticks() const { return ticks_; }
  /// Microseconds since init(): whole ticks plus the elapsed part of the current one.
  uint64_t now_us() const override;

 private:
  volatile uint32_t ticks_ = 0;
  uint32_t us_per_tick_ = 1000;
  uint32_t counts_per_us_ = 80;
  uint32_t reload_ = 79999;
  mutable uint64_t last_us_ = 0;
};

}  // namespace bluefoot::tm4c123
