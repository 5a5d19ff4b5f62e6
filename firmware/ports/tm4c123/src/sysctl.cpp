#include "bluefoot/tm4c123/sysctl.h"

#include "bluefoot/mmio/mmio.h"
#include "bluefoot/tm4c123/regs/sysctl.h"

namespace bluefoot::tm4c123 {

using namespace reg;  // NOLINT: register names as the datasheet spells them

bool sysctl_clock_80mhz(uint32_t max_polls) {
  // 1) RCC2 overrides RCC; 2) bypass the PLL while it is changed.
  BF_MMIO32(SYSCTL_RCC2) |= SYSCTL_RCC2_USERCC2;
  BF_MMIO32(SYSCTL_RCC2) |= SYSCTL_RCC2_BYPASS2;
  // 3) crystal value (16 MHz) in RCC; 4) main oscillator as source.
  BF_MMIO32(SYSCTL_RCC) = (BF_MMIO32(SYSCTL_RCC) & ~SYSCTL_RCC_XTAL_M) | SYSCTL_RCC_XTAL_16MHZ;
  BF_MMIO32(SYSCTL_RCC2) &= ~SYSCTL_RCC2_OSCSRC2_M;
  // 5) power the PLL; 6) use the 400 MHz output undivided by 2.
  BF_MMIO32(SYSCTL_RCC2) &= ~SYSCTL_RCC2_PWRDN2;
  BF_MMIO32(SYSCTL_RCC2) |= SYSCTL_RCC2_DIV400;
  // 7) SYSDIV2:SYSDIV2LSB = 4: 400 MHz / (4 + 1) = 80 MHz.
  BF_MMIO32(SYSCTL_RCC2) =
      (BF_MMIO32(SYSCTL_RCC2) & ~(SYSCTL_RCC2_SYSDIV2_M | SYSCTL_RCC2_SYSDIV2LSB)) |
      (4U << SYSCTL_RCC2_SYSDIV2_S);
  // 8) wait for lock (bounded); 9) only then leave bypass.
  for (uint32_t i = 0; i < max_polls; ++i) {
    if ((BF_MMIO32(SYSCTL_RIS) & SYSCTL_RIS_PLLLRIS) != 0U) {
      BF_MMIO32(SYSCTL_RCC2) &= ~SYSCTL_RCC2_BYPASS2;
      return true;
    }
  }
  return false;
}

bool sysctl_enable(uint32_t rcgc_addr, uint32_t pr_addr, uint32_t bit, uint32_t max_polls) {
  BF_MMIO32(rcgc_addr) |= bit;
  for (uint32_t i = 0; i < max_polls; ++i) {
    if ((BF_MMIO32(pr_addr) & bit) != 0U) {
      return true;
    }
  }
  return false;
}

}  // namespace bluefoot::tm4c123
