// RM48 vectored interrupt manager (TRM SPNU503 "VIM"). Base [S: docs/hardware_facts.md 3]; offsets
// and channel numbers [U: HALCoGen reg_vim.h and the RM48 default channel map, from memory].
#pragma once

#include <cstdint>

namespace bluefoot::rm48::reg {

constexpr uint32_t VIM_BASE = 0xFFFFFE00U;
constexpr uint32_t VIM_IRQINDEX = VIM_BASE + 0x00U;    ///< active IRQ channel + 1, 0 = none [U]
constexpr uint32_t VIM_REQENASET0 = VIM_BASE + 0x30U;  ///< channel enable set, 32 per word [U]
constexpr uint32_t VIM_REQENACLR0 = VIM_BASE + 0x40U;  ///< [U]

constexpr uint32_t VIM_CH_RTI_COMP0 = 2U;  ///< [U]
constexpr uint32_t VIM_CH_LIN_LVL0 = 13U;  ///< [U]
constexpr uint32_t VIM_CH_SCI_LVL0 = 64U;  ///< [U]

}  // namespace bluefoot::rm48::reg
