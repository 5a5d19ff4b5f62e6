#include "bluefoot/rm48/system.h"

#include "bluefoot/mmio/mmio.h"
#include "bluefoot/rm48/regs/sys.h"

namespace bluefoot::rm48 {

using namespace reg;  // NOLINT: register names as the datasheet spells them

bool system_clock_220mhz(uint32_t max_polls) {
  // Wait states before the clock rises, never after.
  BF_MMIO32(FLASH_FRDCNTL) = FLASH_FRDCNTL_220MHZ;
  BF_MMIO32(SYS_CSDIS) |= SYS_CSDIS_PLL1;  // PLL1 off while it is programmed
  BF_MMIO32(SYS_PLLCTL1) = SYS_PLLCTL1_VALUE;
  BF_MMIO32(SYS_PLLCTL2) = SYS_PLLCTL2_VALUE;
  BF_MMIO32(SYS_CSDIS) &= ~SYS_CSDIS_PLL1;
  for (uint32_t i = 0; i < max_polls; ++i) {
    if ((BF_MMIO32(SYS_CSVSTAT) & SYS_CSVSTAT_PLL1) != 0U) {
      BF_MMIO32(SYS_CLKCNTL) = (BF_MMIO32(SYS_CLKCNTL) & ~(0xFU << SYS_CLKCNTL_VCLKR_S)) |
                               ((kVclkDivider - 1U) << SYS_CLKCNTL_VCLKR_S) | SYS_CLKCNTL_PENA;
      BF_MMIO32(SYS_GHVSRC) = SYS_GHVSRC_PLL1;
      return true;
    }
  }
  return false;
}

}  // namespace bluefoot::rm48
