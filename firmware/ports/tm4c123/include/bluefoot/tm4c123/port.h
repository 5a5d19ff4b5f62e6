// The TM4C123 port's composition root: every driver as a static object, the HAL bundle, the
// control-period wait, the safe state. Applications see only hal::Hal.
#pragma once

#include <cstdint>

#include "bluefoot/hal/hal.h"

namespace bluefoot::tm4c123 {

/// What came up in port_init() (reported by the bring-up application).
struct PortHealth {
  bool clock_80mhz;  ///< PLL locked (else 16 MHz on the bypassed oscillator, and safe state)
  bool uart[3];      ///< UART0, UART1, UART2
  bool gpio;
  bool adc;
  bool tick;
};

/// Clock to 80 MHz, then GPIO (servo power off), UARTs, ADC, SysTick. Any failure enters the
/// safe state; the HAL is returned either way so the application can report it.
const hal::Hal& port_init();
const PortHealth& port_health();

/// Sleep (WFI) until the next control period starts (board::kControlPeriod_us), servicing the ADC
/// on every tick. Returns how many whole periods were missed since the previous call (0 if the
/// application's step fitted its period).
uint32_t port_wait_period();

/// Extra counters for the bring-up application.
uint32_t port_uart_rx_errors(int uart_index);

}  // namespace bluefoot::tm4c123
