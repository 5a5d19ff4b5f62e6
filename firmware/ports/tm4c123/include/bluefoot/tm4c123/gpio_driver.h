// TM4C123 GPIO behind hal::Gpio: pins by their job, mapped by the board description.
#pragma once

#include <cstdint>

#include "bluefoot/hal/gpio.h"
#include "bluefoot/tm4c123/pin.h"

namespace bluefoot::tm4c123 {

constexpr int kNumOutputs = static_cast<int>(hal::DigitalOut::kCount);
constexpr int kNumInputs = static_cast<int>(hal::DigitalIn::kCount);

/// The board's pin map (one table per board, in board/).
struct GpioMap {
  Pin outputs[kNumOutputs];
  Pin inputs[kNumInputs];  ///< inputs get the internal pull-up (switches to ground)
};

class Tm4cGpio final : public hal::Gpio {
 public:
  explicit Tm4cGpio(const GpioMap& map) : map_(map) {}

  /// Port clocks, unlock of PD7/PF0 where used, directions, pull-ups, digital enable; every
  /// output starts inactive (servo power off). False if a port did not report ready.
  bool init();

  void write(hal::DigitalOut pin, bool value) override;
  bool read(hal::DigitalIn pin) const override;
  bool output_state(hal::DigitalOut pin) const override;

 private:
  const GpioMap& map_;
  bool state_[kNumOutputs] = {};
};

/// Drive one pin to its logical level through the address-masked GPIODATA alias (one store, no
/// read-modify-write, so an interrupt cannot tear it).
void gpio_pin_write(const Pin& p, bool value);
bool gpio_pin_read(const Pin& p);
/// PD7 and PF0 come out of reset locked: unlock their commit bit (no-op for other pins).
void gpio_pin_unlock_if_needed(uint32_t port_base, uint8_t pin);
/// Configure one pin as a plain digital output or input (after its port clock is on).
void gpio_pin_make_output(const Pin& p);
void gpio_pin_make_input_pullup(const Pin& p);

}  // namespace bluefoot::tm4c123
