#include "bluefoot/tm4c123/watchdog_driver.h"

#include "bluefoot/mmio/mmio.h"
#include "bluefoot/tm4c123/nvic.h"
#include "bluefoot/tm4c123/regs/watchdog.h"
#include "bluefoot/tm4c123/sysctl.h"

namespace bluefoot::tm4c123 {

using namespace reg;  // NOLINT: register names as the datasheet spells them

bool Tm4cWatchdog::start(uint32_t clock_hz, uint32_t timeout_us) {
  if (!sysctl_enable(SYSCTL_RCGCWD, SYSCTL_PRWD, 1U << 0)) {
    return false;
  }
  const uint64_t cycles = static_cast<uint64_t>(clock_hz) * timeout_us / 1000000ULL;
  load_ = cycles > 0xFFFFFFFFULL ? 0xFFFFFFFFU : static_cast<uint32_t>(cycles);
  const uint32_t w = WATCHDOG0_BASE;
  BF_MMIO32(w + WDTLOCK) = WDTLOCK_UNLOCK;
  BF_MMIO32(w + WDTLOAD) = load_;
  BF_MMIO32(w + WDTTEST) |= WDTTEST_STALL;
  nvic_enable(INT_WATCHDOG);
  // RESEN before INTEN: once INTEN is set the timer runs and only a reset stops it.
  BF_MMIO32(w + WDTCTL) |= WDTCTL_RESEN;
  BF_MMIO32(w + WDTCTL) |= WDTCTL_INTEN;
  BF_MMIO32(w + WDTLOCK) = 0U;  // any other value locks
  started_ = true;
  return true;
}

void Tm4cWatchdog::feed() {
  if (!started_) {
    return;
  }
  const uint32_t w = WATCHDOG0_BASE;
  BF_MMIO32(w + WDTLOCK) = WDTLOCK_UNLOCK;
  BF_MMIO32(w + WDTICR) = 1U;
  BF_MMIO32(w + WDTLOCK) = 0U;
}

bool Tm4cWatchdog::take_reset_cause() {
  const bool wdt = (BF_MMIO32(SYSCTL_RESC) & SYSCTL_RESC_WDT0) != 0U;
  if (wdt) {
    BF_MMIO32(SYSCTL_RESC) &= ~SYSCTL_RESC_WDT0;
  }
  return wdt;
}

}  // namespace bluefoot::tm4c123
