#include "bluefoot/ports/host/host_gpio.h"

namespace bluefoot::ports::host {

void HostGpio::write(hal::DigitalOut pin, bool value) {
  const int i = static_cast<int>(pin);
  if (i < 0 || i >= kOut) {
    return;  // not a pin of this board: ignored, as a write to an unmapped pin on the chip
  }
  if (out_[i] != value) {
    ++toggles_[i];
  }
  out_[i] = value;
}

bool HostGpio::read(hal::DigitalIn pin) const {
  const int i = static_cast<int>(pin);
  return i >= 0 && i < kIn && in_[i];
}

bool HostGpio::output_state(hal::DigitalOut pin) const {
  const int i = static_cast<int>(pin);
  return i >= 0 && i < kOut && out_[i];
}

void HostGpio::set_input(hal::DigitalIn pin, bool value) {
  const int i = static_cast<int>(pin);
  if (i >= 0 && i < kIn) {
    in_[i] = value;
  }
}

uint32_t HostGpio::toggles(hal::DigitalOut pin) const {
  const int i = static_cast<int>(pin);
  return (i >= 0 && i < kOut) ? toggles_[i] : 0;
}

}  // namespace bluefoot::ports::host
