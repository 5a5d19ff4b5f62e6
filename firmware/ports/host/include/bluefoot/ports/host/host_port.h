// What the host port adds to the port contract (bluefoot/hal/port.h) for a host program that
// runs one application outside the simulator.
#pragma once

#include <cstdint>

#include "bluefoot/hal/port.h"
#include "bluefoot/ports/host/host_board.h"
#include "bluefoot/robot_model/robot_model.h"

namespace bluefoot::ports::host {

/// The motion brain's period unless set otherwise.
inline constexpr uint32_t kDefaultPortPeriod_us = period_us_from_hz(kControlRates.rm48_hz);

/// The control period port_wait_period() keeps (call before port_init()), microseconds > 0.
void set_port_period_us(uint32_t period_us);
/// The board behind port_init()'s HAL (a test or a host program may drive its far side).
HostBoard& port_board();

}  // namespace bluefoot::ports::host
