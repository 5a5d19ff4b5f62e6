// Everything a firmware application may touch, in one bundle that the port's composition root
// builds (statically) and hands to the application. An application is a step on a tick: the port
// calls App::step() once per control period; waiting belongs to the port, never to the app.
#pragma once

#include "bluefoot/hal/adc.h"
#include "bluefoot/hal/clock.h"
#include "bluefoot/hal/gpio.h"
#include "bluefoot/hal/imu.h"
#include "bluefoot/hal/safe_state.h"
#include "bluefoot/hal/uart.h"

namespace bluefoot::hal {

struct Hal {
  Uart* uart[static_cast<int>(UartId::kCount)];  ///< nullptr where this processor has no such UART
  Gpio* gpio;                                    ///< nullptr where unused
  Adc* adc;
  Imu* imu;
  Clock* clock;
  SafeState* safe_state;

  Uart* uart_for(UartId id) const { return uart[static_cast<int>(id)]; }
};

}  // namespace bluefoot::hal
