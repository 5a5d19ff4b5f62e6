#include "safe_state.h"

#include "bluefoot/mmio/mmio.h"
#include "bluefoot/tm4c123/regs/gpio.h"
#include "bluefoot/tm4c123/regs/sysctl.h"

namespace bluefoot::tm4c123 {

using namespace reg;  // NOLINT: register names as the datasheet spells them

void safe_state_power_off(const GpioMap& map) {
  constexpr hal::DigitalOut kPower[] = {hal::DigitalOut::kLegPower1, hal::DigitalOut::kLegPower2,
                                        hal::DigitalOut::kLegPower3, hal::DigitalOut::kLegPower4,
                                        hal::DigitalOut::kAuxPower1, hal::DigitalOut::kAuxPower2};
  for (hal::DigitalOut o : kPower) {
    const Pin& p = map.outputs[static_cast<int>(o)];
    // Clock gating is idempotent; no wait for PRGPIO here (a fault handler must not hang): the
    // writes below are repeated by the caller's loop if the port was not ready yet.
    BF_MMIO32(SYSCTL_RCGCGPIO) |= 1U << gpio_port_index(p.port_base);
    gpio_pin_write(p, false);
    gpio_pin_make_output(p);
  }
}

void Tm4cSafeState::enter(hal::PanicReason reason) {
  safe_state_power_off(map_);
  if (!active_) {
    reason_ = reason;
  }
  active_ = true;
}

}  // namespace bluefoot::tm4c123
