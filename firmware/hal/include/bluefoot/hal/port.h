// The contract every port implements (firmware/ports/{tm4c123,rm48,host}): the two calls an
// application's main() makes, with the same signature on every port, so one main() reads
//
//   const bluefoot::hal::Hal& hal = bluefoot::port::port_init();
//   for (;;) app.step(bluefoot::port::port_wait_period());
//
// Port-specific extras (health flags, the RM48's IMU bus) stay in the port's own header.
#pragma once

#include <cstdint>

#include "bluefoot/hal/hal.h"

namespace bluefoot::port {

/// Brings the processor up (clocks, drivers, the control-period tick) and returns the HAL bundle.
/// Any failure enters the safe state; the HAL is returned either way so the application can
/// report what failed.
const hal::Hal& port_init();

/// Sleeps until the next control period begins (the port's period, derived from the robot
/// model's rates). Returns how many whole periods were missed since the previous call (0 if the
/// application's step fitted its period).
uint32_t port_wait_period();

}  // namespace bluefoot::port
