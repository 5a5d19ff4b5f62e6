// The UART pairs of thesis Table 2 as simulated links: who talks to whom, on which logical UART,
// at what rate, and the LCM channel of each direction. Applications connect through these names
// (SilHarness::connect), so every link of the robot has one definition.
#pragma once

#include <array>
#include <cstdint>

#include "bluefoot/hal/uart.h"

namespace bluefoot::sim {

struct Table2Link {
  const char* a;       ///< processor name of end A ("tm4c", "rm48", ...)
  hal::UartId a_uart;  ///< its logical UART
  const char* b;       ///< end B
  hal::UartId b_uart;  ///< its logical UART (kCount: not a HAL processor, e.g. the XBee)
  uint32_t baud_bps;   ///< line rate (Table 2; 55.7 kbps measured on a 57 600 baud line)
  int64_t latency_ns;  ///< extra delay beyond the line (USB-serial, radio)
  const char* a_to_b;  ///< LCM channel A -> B
  const char* b_to_a;  ///< LCM channel B -> A
};

/// Table 2, in its order. The servo bus is half duplex: both directions share one wire, and the
/// TM4C's direction pin (GPIO kServoBusTxEnable) decides who drives it.
inline constexpr std::array<Table2Link, 4> kTable2Links{{
    {"tm4c", hal::UartId::kGroundStation, "ground_station", hal::UartId::kCount, 57600, 0,
     "UART_TM4C_TO_GS", "UART_GS_TO_TM4C"},
    {"tm4c", hal::UartId::kServoBus, "servos", hal::UartId::kCount, 1000000, 0,
     "UART_TM4C_TO_SERVOS", "UART_SERVOS_TO_TM4C"},
    {"tm4c", hal::UartId::kMotionBrain, "rm48", hal::UartId::kLowerBrain, 223400, 0,
     "UART_TM4C_TO_RM48", "UART_RM48_TO_TM4C"},
    // FTDI USB-serial: the USB frame adds up to 1 ms (full-speed USB polls once per frame).
    {"rm48", hal::UartId::kUpperBrain, "odroid", hal::UartId::kCount, 223400, 1000000,
     "UART_RM48_TO_ODROID", "UART_ODROID_TO_RM48"},
}};

}  // namespace bluefoot::sim
