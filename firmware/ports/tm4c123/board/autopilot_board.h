// The AutoPilot board, TM4C123GH6PM side: every pin assignment of this processor, in one place.
//
// Fixed by the thesis (Table 2): UART0 = XBee 57 600 baud, UART1 = RM48 link 223 400 baud,
// UART2 = AX-12A bus 1 Mbps half duplex; six power-switch pins (2.4.1); battery by ADC (3.1.1).
// The pins of UART0 (PA0/PA1), UART1 (PB0/PB1) and UART2 (PD6/PD7) are the only ones these
// peripherals can use at PCTL 1 except UART1's PC4/PC5 alternative (TivaWare pin_map.h) [S].
// EVERY OTHER PIN BELOW IS [U]: the AutoPilot schematic is not available; the choices avoid the
// JTAG pins (PC0-PC3) and the UART pins, and must be checked against the board before use.
#pragma once

#include "bluefoot/robot_model/robot_model.h"
#include "bluefoot/tm4c123/adc_driver.h"
#include "bluefoot/tm4c123/gpio_driver.h"
#include "bluefoot/tm4c123/uart_driver.h"

namespace bluefoot::tm4c123::board {

/// Control period of the lower brain: the thesis's ~50 Hz servo loop (3.1.1), from the model.
constexpr uint32_t kControlPeriod_us = period_us_from_hz(kControlRates.tm4c_hz);
/// SysTick rate: 1 kHz (clock resolution between ticks comes from the SysTick counter).
constexpr uint32_t kTick_Hz = 1000U;

extern const UartConfig kUartGroundStation;  ///< UART0, XBee
extern const UartConfig kUartMotionBrain;    ///< UART1, RM48
extern const UartConfig kUartServoBus;       ///< UART2, AX-12A bus + direction pin
extern const GpioMap kGpio;
extern const AdcMap kAdc;

}  // namespace bluefoot::tm4c123::board
