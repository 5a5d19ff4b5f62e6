// NVIC enable/disable by vector number (ARMv7-M B3.4; IRQ = vector - 16).
#pragma once

#include <cstdint>

#include "bluefoot/mmio/mmio.h"
#include "bluefoot/tm4c123/regs/core.h"

namespace bluefoot::tm4c123 {

inline void nvic_enable(uint32_t vector) {
  const uint32_t irq = vector - 16U;
  BF_MMIO32(reg::NVIC_EN0 + 4U * (irq / 32U)) = 1U << (irq % 32U);
}

inline void nvic_disable(uint32_t vector) {
  const uint32_t irq = vector - 16U;
  BF_MMIO32(reg::NVIC_DIS0 + 4U * (irq / 32U)) = 1U << (irq % 32U);
}

}  // namespace bluefoot::tm4c123
