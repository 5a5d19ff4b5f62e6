// Time. Monotonic microseconds since the processor started (chip: SysTick/RTI count; SIL: the
// simulation clock, never the wall clock, so runs reproduce bit for bit).
#pragma once

#include <cstdint>

namespace bluefoot::hal {

class Clock {
 public:
  virtual uint64_t now_us() const = 0;

 protected:
  ~Clock() = default;
};

}  // namespace bluefoot::hal
