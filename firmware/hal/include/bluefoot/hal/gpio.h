// Digital inputs and outputs by their job on the robot, not by port and pin: the board file maps
// each one to a physical pin (and its polarity), so applications never see a pin number.
#pragma once

#include <cstdint>

namespace bluefoot::hal {

enum class DigitalOut : uint8_t {
  kLegPower1 = 0,  ///< servo power of leg 1 (front-left), thesis 2.4.1 power-switching ICs
  kLegPower2,      ///< leg 2 (rear-left)
  kLegPower3,      ///< leg 3 (rear-right)
  kLegPower4,      ///< leg 4 (front-right)
  kAuxPower1,  ///< the remaining two switch channels (thesis: six I/O pins, three 2-channel ICs)
  kAuxPower2,
  kServoBusTxEnable,  ///< tristate buffer direction of the AX-12 bus: true = transmit
  kStatusLed,
  kCount,
};

enum class DigitalIn : uint8_t {
  kFootContact1 = 0,  ///< true = foot touches ground (the switch is active-low; the port inverts)
  kFootContact2,
  kFootContact3,
  kFootContact4,
  kPowerFault,  ///< power-switch fault flag, true = fault
  kCount,
};

class Gpio {
 public:
  virtual void write(DigitalOut pin, bool value) = 0;
  virtual bool read(DigitalIn pin) const = 0;
  /// The last value written to an output (for status reporting).
  virtual bool output_state(DigitalOut pin) const = 0;

 protected:
  ~Gpio() = default;
};

}  // namespace bluefoot::hal
