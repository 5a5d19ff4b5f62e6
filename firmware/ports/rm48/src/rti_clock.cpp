#include "bluefoot/rm48/rti_clock.h"

#include "bluefoot/mmio/mmio.h"
#include "bluefoot/rm48/regs/rti.h"
#include "bluefoot/rm48/regs/vim.h"
#include "bluefoot/rm48/vim.h"

namespace bluefoot::rm48 {

using namespace reg;  // NOLINT: register names as the datasheet spells them

bool RtiClock::init(uint32_t rticlk_hz, uint32_t tick_us) {
  if (tick_us == 0U || rticlk_hz % 1000000U != 0U || rticlk_hz == 0U) {
    return false;
  }
  BF_MMIO32(RTIGCTRL) = 0U;   // counters stopped
  BF_MMIO32(RTITBCTRL) = 0U;  // UC0 counts RTICLK
  BF_MMIO32(RTICAPCTRL) = 0U;
  BF_MMIO32(RTICOMPCTRL) = 0U;  // compare 0 against counter 0
  BF_MMIO32(RTIUC0) = 0U;
  BF_MMIO32(RTIFRC0) = 0U;
  BF_MMIO32(RTICPUC0) = rticlk_hz / 1000000U - 1U;  // FRC0 += 1 per microsecond [U formula]
  BF_MMIO32(RTICOMP0) = tick_us;
  BF_MMIO32(RTIUDCP0) = tick_us;  // next compare = this one + period, in hardware
  BF_MMIO32(RTIINTFLAG) = RTIINTFLAG_ALL;
  BF_MMIO32(RTISETINTENA) = RTIINT_COMP0;
  vim_enable(VIM_CH_RTI_COMP0);
  BF_MMIO32(RTIGCTRL) = RTIGCTRL_CNT0EN;  // start last
  return true;
}

void RtiClock::isr() {
  BF_MMIO32(RTIINTFLAG) = RTIINT_COMP0;  // write 1 to clear
  ticks_ = ticks_ + 1U;
}

uint64_t RtiClock::now_us() const {
  // Extended to 64 bits by counting wraps; exact if called at least once per 71 minutes, which
  // the control loop does every period.
  const uint32_t frc = BF_MMIO32(RTIFRC0);
  if (frc < last_frc_) {
    high_ += 0x100000000ULL;
  }
  last_frc_ = frc;
  return high_ + frc;
}

}  // namespace bluefoot::rm48
