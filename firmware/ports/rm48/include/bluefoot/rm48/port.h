// The RM48 port's composition root: static drivers, the HAL bundle, the control-period wait.
#pragma once

#include <cstdint>

#include "bluefoot/hal/hal.h"

namespace bluefoot::rm48 {

struct PortHealth {
  bool clock_220mhz;
  bool tick;
};

/// Everything after the start-up code: SCI/LIN to the TM4C and the ODROID, the RTI tick.
const hal::Hal& port_init(bool clock_ok);
const PortHealth& port_health();
/// Sleep (WFI) until the next control period; returns the periods missed before it.
uint32_t port_wait_period();

}  // namespace bluefoot::rm48
