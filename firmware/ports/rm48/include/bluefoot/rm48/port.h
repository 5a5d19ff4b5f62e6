// The RM48 port's composition root: static drivers, the HAL bundle, the control-period wait.
#pragma once

#include <cstdint>

#include "bluefoot/hal/hal.h"
#include "bluefoot/rm48/spi_bus.h"

namespace bluefoot::rm48 {

struct PortHealth {
  bool clock_220mhz;
  bool tick;
};

/// Everything after the start-up code: SCI/LIN to the TM4C and the ODROID, the RTI tick.
const hal::Hal& port_init(bool clock_ok);
const PortHealth& port_health();
/// The IMU's SPI bus (initialised by port_init); hal::Imu is rm48/imu12.h on it and MibSPI3.
Rm48SpiBus& port_imu_bus();
/// Sleep (WFI) until the next control period; returns the periods missed before it.
uint32_t port_wait_period();

}  // namespace bluefoot::rm48
