// Cortex-M4F core peripherals the TM4C port uses (ARMv7-M ARM B3; docs/hardware_facts.md 2):
// SysTick, NVIC, SCB (VTOR, CPACR).
#pragma once

#include <cstdint>

namespace bluefoot::tm4c123::reg {

constexpr uint32_t NVIC_ST_CTRL = 0xE000E010U;
constexpr uint32_t NVIC_ST_RELOAD = 0xE000E014U;
constexpr uint32_t NVIC_ST_CURRENT = 0xE000E018U;
constexpr uint32_t NVIC_ST_CTRL_COUNT = 0x00010000U;
constexpr uint32_t NVIC_ST_CTRL_CLK_SRC = 0x4U;  ///< 1 = system clock
constexpr uint32_t NVIC_ST_CTRL_INTEN = 0x2U;
constexpr uint32_t NVIC_ST_CTRL_ENABLE = 0x1U;

constexpr uint32_t NVIC_EN0 = 0xE000E100U;  ///< interrupt set-enable, IRQ 0..31 (+4 per 32)
constexpr uint32_t NVIC_DIS0 = 0xE000E180U;
constexpr uint32_t NVIC_PRI0 = 0xE000E400U;  ///< one byte per IRQ, 3 implemented bits (7:5)
constexpr uint32_t NVIC_VTABLE = 0xE000ED08U;
constexpr uint32_t NVIC_CPAC = 0xE000ED88U;
constexpr uint32_t NVIC_CPAC_CP10_CP11_FULL = 0x00F00000U;

/// Vector numbers (docs/hardware_facts.md 2, TivaWare hw_ints.h); IRQ number = vector - 16.
constexpr uint32_t INT_UART0 = 21U;
constexpr uint32_t INT_UART1 = 22U;
constexpr uint32_t INT_UART2 = 49U;
constexpr uint32_t INT_ADC0SS3 = 33U;
constexpr uint32_t kNumVectors = 155U;

}  // namespace bluefoot::tm4c123::reg
