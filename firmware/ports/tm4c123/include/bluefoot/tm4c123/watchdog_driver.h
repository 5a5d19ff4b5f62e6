// TM4C123 Watchdog Timer 0: started once, fed after every completed control step. It counts the
// timeout twice: the first time-out raises its interrupt (the vector table's fault handler turns
// the servo power off), the second resets the chip, which starts again in the safe state.
#pragma once

#include <cstdint>

namespace bluefoot::tm4c123 {

class Tm4cWatchdog {
 public:
  /// Clock, reload value for `timeout_us` (per time-out, at `clock_hz`), reset enable, debugger
  /// stall, interrupt in the NVIC, start, lock. False if the peripheral did not report ready.
  bool start(uint32_t clock_hz, uint32_t timeout_us);
  /// Reload the counter (unlock, clear, lock). Call once per completed step.
  void feed();
  bool started() const { return started_; }
  /// Reload value programmed by start() (system clock cycles).
  uint32_t load() const { return load_; }

  /// True if the last reset was the watchdog's; clears that bit of the reset cause.
  static bool take_reset_cause();

 private:
  bool started_ = false;
  uint32_t load_ = 0;
};

}  // namespace bluefoot::tm4c123
