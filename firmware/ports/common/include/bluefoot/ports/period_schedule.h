// The control-period wait of a chip port (port_wait_period()): when the next period begins, in
// ticks of a free-running 32-bit tick counter that wraps, how many periods were missed, and a
// bounded sleep until the period begins (docs/architecture.md: waiting belongs to the port, never
// to the app).
#pragma once

#include <cstdint>

#include "bluefoot/common/check.h"

namespace bluefoot::ports {

/// Start tick of the next control period. Tick differences are taken modulo 2^32, so the
/// schedule keeps working across the counter's wrap.
class PeriodSchedule {
 public:
  /// `ticks_per_period` > 0: control period / tick period.
  explicit constexpr PeriodSchedule(uint32_t ticks_per_period)
      : ticks_per_period_(ticks_per_period) {}

  /// The first period begins one period after `now_ticks`.
  void start(uint32_t now_ticks) {
    BF_CHECK(ticks_per_period_ > 0U);  // a zero period would divide by zero in skip_missed()
    next_ = now_ticks + ticks_per_period_;
  }

  /// Skips every period that has already ended by `now_ticks` (the application's step overran)
  /// and returns how many; 0 when the step fitted its period.
  uint32_t skip_missed(uint32_t now_ticks) {
    const uint32_t late = now_ticks - next_;
    if (static_cast<int32_t>(late) < 0) {
      return 0U;
    }
    const uint32_t missed = late / ticks_per_period_;
    next_ += missed * ticks_per_period_;
    return missed;
  }

  /// True once the next period has begun at `now_ticks`; the one after it is then scheduled.
  bool begun(uint32_t now_ticks) {
    if (static_cast<int32_t>(now_ticks - next_) < 0) {
      return false;
    }
    next_ += ticks_per_period_;
    return true;
  }

  /// Tick at which the next period begins.
  uint32_t next_tick() const { return next_; }

 private:
  uint32_t ticks_per_period_;
  uint32_t next_ = 0;
};

/// port_wait_period() of a chip port: skips the periods already missed, then sleeps until the
/// next one begins. `ticks()` reads the tick counter; `idle(now_ticks)` sleeps until the next
/// interrupt (WFI on the chips) and may do per-wake-up work. After `max_wakeups` wake-ups
/// without the period beginning the tick has stopped: `stuck()` is called (the port's watchdog
/// safe state). Returns the periods missed before this one.
template <typename Ticks, typename Idle, typename Stuck>
uint32_t wait_period(PeriodSchedule& schedule, uint32_t max_wakeups, Ticks&& ticks, Idle&& idle,
                     Stuck&& stuck) {
  const uint32_t missed = schedule.skip_missed(ticks());
  for (uint32_t i = 0; i < max_wakeups; ++i) {
    const uint32_t now = ticks();
    if (schedule.begun(now)) {
      return missed;
    }
    idle(now);
  }
  stuck();
  return missed;
}

}  // namespace bluefoot::ports
