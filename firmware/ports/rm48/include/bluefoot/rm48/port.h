// The RM48 port's composition root: static drivers, the HAL bundle, the control-period wait.
#pragma once

#include <cstdint>

#include "bluefoot/hal/hal.h"
#include "bluefoot/hal/port.h"
#include "bluefoot/rm48/spi_bus.h"

namespace bluefoot::rm48 {

struct PortHealth {
  bool clock_220mhz;
  bool tick;
};

// port::port_init() (bluefoot/hal/port.h) here: everything after the start-up code (which set
// the clock, bluefoot_rm48_clock_ok): SCI/LIN to the TM4C and the ODROID, the IMU bus, the RTI
// tick. port::port_wait_period(): sleep (WFI) until the next control period.

/// What port_init() found.
const PortHealth& port_health();
/// The IMU's SPI bus (initialised by port_init); hal::Imu is rm48/imu12.h on it and MibSPI3.
Rm48SpiBus& port_imu_bus();

}  // namespace bluefoot::rm48
