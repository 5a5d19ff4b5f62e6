// The TM4C123 port's composition root: every driver as a static object, the HAL bundle, the
// control-period wait, the safe state. Applications see only hal::Hal.
#pragma once

#include <cstdint>

#include "bluefoot/hal/hal.h"
#include "bluefoot/hal/port.h"

namespace bluefoot::tm4c123 {

/// What came up in port_init() (reported by the bring-up application).
struct PortHealth {
  bool clock_80mhz;  ///< PLL locked (else 16 MHz on the bypassed oscillator, and safe state)
  bool uart[3];      ///< UART0, UART1, UART2
  bool gpio;
  bool adc;
  bool tick;
};

// port::port_init() (bluefoot/hal/port.h) here: clock to 80 MHz, then GPIO (servo power off),
// UARTs, ADC, SysTick. port::port_wait_period(): sleep (WFI) until the next control period
// (board::kControlPeriod_us), servicing the ADC on every tick. UART receive errors are
// hal::Uart::rx_errors().

/// What port_init() found.
const PortHealth& port_health();

}  // namespace bluefoot::tm4c123
