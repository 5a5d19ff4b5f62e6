// VIM channel enable/disable (see regs/vim.h for what is unconfirmed).
#pragma once

#include <cstdint>

#include "bluefoot/mmio/mmio.h"
#include "bluefoot/rm48/regs/vim.h"

namespace bluefoot::rm48 {

inline void vim_enable(uint32_t channel) {
  BF_MMIO32(reg::VIM_REQENASET0 + 4U * (channel / 32U)) = 1U << (channel % 32U);
}

inline void vim_disable(uint32_t channel) {
  BF_MMIO32(reg::VIM_REQENACLR0 + 4U * (channel / 32U)) = 1U << (channel % 32U);
}

}  // namespace bluefoot::rm48
