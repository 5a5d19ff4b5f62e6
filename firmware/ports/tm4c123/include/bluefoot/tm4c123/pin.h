// A GPIO pin of the TM4C123 as the board description names it.
#pragma once

#include <cstdint>

namespace bluefoot::tm4c123 {

struct Pin {
  uint32_t port_base;  ///< GPIO_PORTx_BASE (APB aperture)
  uint8_t pin;         ///< 0..7
  bool active_low;     ///< logical true = electrical low
};

}  // namespace bluefoot::tm4c123
