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

/// Sleep (WFI) until the next interrupt. Returns true if a SysTick tick (board::kTick_Hz) began
/// since the last call (the ADC is serviced then), false for any other wake-up (a UART). For
/// applications with work on every interrupt (the lower brain's servo bus) and a step per tick.
bool port_wait_event();

/// Watchdog time-out used by the lower brain image: 100 ms per time-out (power off at the first,
/// reset at the second), 100 of its 1 ms steps.
constexpr uint32_t kWatchdogTimeout_us = 100000U;
/// Starts Watchdog Timer 0 (it cannot be stopped but by a reset). False: safe state entered.
bool port_watchdog_start(uint32_t timeout_us);
/// Reloads the watchdog; call after each completed step.
void port_watchdog_feed();
/// True if the last reset was the watchdog's (read once at start-up).
bool port_reset_was_watchdog();

}  // namespace bluefoot::tm4c123
