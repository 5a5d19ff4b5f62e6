// Analog inputs. The port returns volts at the pin; the application applies the board's divider.
#pragma once

#include <cstdint>

namespace bluefoot::hal {

enum class AnalogIn : uint8_t {
  kBatteryComputeNet = 0,  ///< net 1 (computers) 3S pack, through the board divider
  kBatteryMotorNet,        ///< net 2 (servos) 3 x 3S packs, through the board divider
  kCount,
};

class Adc {
 public:
  /// Latest conversion of `ch`, in volts at the MCU pin (0 .. reference). Never NaN.
  virtual float read_pin_volts(AnalogIn ch) = 0;

 protected:
  ~Adc() = default;
};

}  // namespace bluefoot::hal
