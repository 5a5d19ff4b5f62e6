// The host port's GPIO: outputs the application writes and the simulator reads (power switches,
// the half-duplex direction pin), inputs the simulator sets (foot contacts, power fault).
#pragma once

#include <array>

#include "bluefoot/hal/gpio.h"

namespace bluefoot::ports::host {

class HostGpio final : public hal::Gpio {
 public:
  // hal::Gpio
  void write(hal::DigitalOut pin, bool value) override;
  bool read(hal::DigitalIn pin) const override;
  bool output_state(hal::DigitalOut pin) const override;

  // Simulator side.
  /// Sets an input as the application will read it (already in logical sense: true = contact).
  void set_input(hal::DigitalIn pin, bool value);
  /// How many times the application changed `pin` (edges written).
  uint32_t toggles(hal::DigitalOut pin) const;

 private:
  static constexpr int kOut = static_cast<int>(hal::DigitalOut::kCount);
  static constexpr int kIn = static_cast<int>(hal::DigitalIn::kCount);
  std::array<bool, kOut> out_{};
  std::array<uint32_t, kOut> toggles_{};
  std::array<bool, kIn> in_{};
};

}  // namespace bluefoot::ports::host
