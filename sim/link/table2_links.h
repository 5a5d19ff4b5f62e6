// The UART pairs of thesis Table 2 as simulated links: who talks to whom, on which logical UART,
// and the LCM channel of each direction. The rates are the firmware's (bluefoot/hal/uart_rates.h),
// so a board file and its simulated line cannot disagree. Look a link up by the UartId of one of
// its ends (table2_link()), never by its position in the table.
#pragma once

#include <array>
#include <cstdint>

#include "bluefoot/hal/uart.h"
#include "bluefoot/hal/uart_rates.h"

namespace bluefoot::sim {

struct Table2Link {
  const char* a;       ///< processor name of end A ("tm4c", "rm48", ...)
  hal::UartId a_uart;  ///< its logical UART
  const char* b;       ///< end B
  hal::UartId b_uart;  ///< its logical UART (kCount: not a HAL processor, e.g. the XBee)
  uint32_t baud_bps;   ///< line rate, bit/s (hal::kUartRates of end A)
  int64_t latency_ns;  ///< extra delay beyond the line (USB-serial, radio)
  const char* a_to_b;  ///< LCM channel A -> B
  const char* b_to_a;  ///< LCM channel B -> A
};

/// Table 2, in its order. The servo bus is half duplex: both directions share one wire, and the
/// TM4C's direction pin (GPIO kServoBusTxEnable) decides who drives it.
inline constexpr std::array<Table2Link, 4> kTable2Links{{
    {"tm4c", hal::UartId::kGroundStation, "ground_station", hal::UartId::kCount,
     hal::uart_baud_bps(hal::UartId::kGroundStation), 0, "UART_TM4C_TO_GS", "UART_GS_TO_TM4C"},
    {"tm4c", hal::UartId::kServoBus, "servos", hal::UartId::kCount,
     hal::uart_baud_bps(hal::UartId::kServoBus), 0, "UART_TM4C_TO_SERVOS", "UART_SERVOS_TO_TM4C"},
    {"tm4c", hal::UartId::kMotionBrain, "rm48", hal::UartId::kLowerBrain,
     hal::uart_baud_bps(hal::UartId::kMotionBrain), 0, "UART_TM4C_TO_RM48", "UART_RM48_TO_TM4C"},
    // FTDI USB-serial: the USB frame adds up to 1 ms (full-speed USB polls once per frame).
    {"rm48", hal::UartId::kUpperBrain, "odroid", hal::UartId::kCount,
     hal::uart_baud_bps(hal::UartId::kUpperBrain), 1000000, "UART_RM48_TO_ODROID",
     "UART_ODROID_TO_RM48"},
}};

/// The link one of whose ends is UART `id` (every logical UART is on exactly one link).
constexpr const Table2Link& table2_link(hal::UartId id) {
  for (const Table2Link& l : kTable2Links) {
    if (l.a_uart == id || l.b_uart == id) {
      return l;
    }
  }
  return kTable2Links[0];  // unreachable for a real id: the test checks every one
}

}  // namespace bluefoot::sim
