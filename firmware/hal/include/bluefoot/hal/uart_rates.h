// The line rates of thesis Table 2, one per logical UART: the only place they are written. Both
// board files (firmware/ports/*/board) configure their peripherals from it, and the simulator's
// links (sim/link/table2_links.h) take their rates from it, always looked up by UartId.
#pragma once

#include <cstdint>

#include "bluefoot/hal/uart.h"

namespace bluefoot::hal {

struct UartRate {
  UartId id;
  uint32_t baud_bps;  ///< nominal line rate, bit/s
};

/// Thesis Table 2. The XBee line runs at 57 600 baud (Table 2 says 55.7 kbps, which is no UART
/// rate: docs/errata_resolutions.md 24 and 62);
/// both ends of the TM4C <-> RM48 pair and the FTDI USB-serial to the ODROID run at 223 400 baud;
/// the AX-12A bus at 1 Mbps.
inline constexpr UartRate kUartRates[] = {
    {UartId::kGroundStation, 57600U}, {UartId::kMotionBrain, 223400U},
    {UartId::kServoBus, 1000000U},    {UartId::kLowerBrain, 223400U},
    {UartId::kUpperBrain, 223400U},
};

/// The Table 2 rate of UART `id`, bit/s (0 for kCount, which names no line).
constexpr uint32_t uart_baud_bps(UartId id) {
  for (const UartRate& r : kUartRates) {
    if (r.id == id) {
      return r.baud_bps;
    }
  }
  return 0U;
}

static_assert(sizeof(kUartRates) / sizeof(kUartRates[0]) == static_cast<size_t>(UartId::kCount),
              "one rate per logical UART");
static_assert(uart_baud_bps(UartId::kMotionBrain) == uart_baud_bps(UartId::kLowerBrain),
              "the two ends of the TM4C <-> RM48 link run at one rate");

}  // namespace bluefoot::hal
