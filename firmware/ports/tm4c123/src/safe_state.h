// TM4C123 safe state: servo power off (every leg and aux switch inactive), latch the reason.
#pragma once

#include "bluefoot/hal/safe_state.h"
#include "bluefoot/tm4c123/gpio_driver.h"

namespace bluefoot::tm4c123 {

/// Register-level power-off through the board's pin map: safe to call from a fault handler,
/// before any driver object exists (it needs only the port clocks, and enables them itself).
void safe_state_power_off(const GpioMap& map);

class Tm4cSafeState final : public hal::SafeState {
 public:
  explicit Tm4cSafeState(const GpioMap& map) : map_(map) {}
  void enter(hal::PanicReason reason) override;
  bool active() const override { return active_; }
  hal::PanicReason reason() const { return reason_; }

 private:
  const GpioMap& map_;
  volatile bool active_ = false;
  hal::PanicReason reason_ = hal::PanicReason::kCheckFailed;
};

}  // namespace bluefoot::tm4c123
