// The watchdog driver against the register file: start order, reload value, lock, feed, and the
// reset cause.
#include "bluefoot/tm4c123/watchdog_driver.h"

#include <gtest/gtest.h>

#include "bluefoot/mmio/register_file.h"
#include "bluefoot/tm4c123/regs/core.h"
#include "bluefoot/tm4c123/regs/watchdog.h"

using bluefoot::mmio::RegisterFile;
using namespace bluefoot::tm4c123;       // NOLINT
using namespace bluefoot::tm4c123::reg;  // NOLINT

namespace {

constexpr uint32_t kW = WATCHDOG0_BASE;

TEST(Watchdog, StartProgramsTheReloadEnablesResetThenStartsAndLocks) {
  RegisterFile::reset();
  RegisterFile::poke(SYSCTL_PRWD, 1U);
  Tm4cWatchdog wd;
  ASSERT_TRUE(wd.start(80000000U, 100000U));  // 100 ms per time-out at 80 MHz
  EXPECT_EQ(RegisterFile::peek(kW + WDTLOAD), 8000000U);
  EXPECT_EQ(wd.load(), 8000000U);
  const uint32_t ctl = RegisterFile::peek(kW + WDTCTL);
  EXPECT_EQ(ctl & (WDTCTL_RESEN | WDTCTL_INTEN), WDTCTL_RESEN | WDTCTL_INTEN);
  EXPECT_NE(RegisterFile::peek(kW + WDTTEST) & WDTTEST_STALL, 0U);
  // Unlocked before the first write, RESEN before INTEN, locked after the last.
  const size_t unlock = RegisterFile::find_write(kW + WDTLOCK);
  ASSERT_LT(unlock, RegisterFile::write_count());
  EXPECT_EQ(RegisterFile::write_at(unlock).value, WDTLOCK_UNLOCK);
  EXPECT_LT(unlock, RegisterFile::find_write(kW + WDTLOAD));
  const size_t first_ctl = RegisterFile::find_write(kW + WDTCTL);
  EXPECT_EQ(RegisterFile::write_at(first_ctl).value & WDTCTL_INTEN, 0U);
  EXPECT_NE(RegisterFile::write_at(first_ctl).value & WDTCTL_RESEN, 0U);
  const size_t lock = RegisterFile::last_write(kW + WDTLOCK);
  EXPECT_NE(RegisterFile::write_at(lock).value, WDTLOCK_UNLOCK);
  EXPECT_GT(lock, RegisterFile::last_write(kW + WDTCTL));
  // The interrupt (first time-out -> fault handler -> power off) is enabled in the NVIC.
  EXPECT_NE(RegisterFile::peek(NVIC_EN0) & (1U << (INT_WATCHDOG - 16U)), 0U);
}

TEST(Watchdog, FeedUnlocksClearsAndLocks) {
  RegisterFile::reset();
  RegisterFile::poke(SYSCTL_PRWD, 1U);
  Tm4cWatchdog wd;
  wd.feed();  // not started: touches nothing
  EXPECT_EQ(RegisterFile::write_count(), 0U);
  ASSERT_TRUE(wd.start(80000000U, 50000U));
  const size_t before = RegisterFile::write_count();
  wd.feed();
  ASSERT_EQ(RegisterFile::write_count(), before + 3);
  EXPECT_EQ(RegisterFile::write_at(before).addr, kW + WDTLOCK);
  EXPECT_EQ(RegisterFile::write_at(before).value, WDTLOCK_UNLOCK);
  EXPECT_EQ(RegisterFile::write_at(before + 1).addr, kW + WDTICR);
  EXPECT_EQ(RegisterFile::write_at(before + 2).addr, kW + WDTLOCK);
  EXPECT_NE(RegisterFile::write_at(before + 2).value, WDTLOCK_UNLOCK);
}

TEST(Watchdog, NoReadyPeripheralNoStart) {
  RegisterFile::reset();
  Tm4cWatchdog wd;
  EXPECT_FALSE(wd.start(80000000U, 50000U));
  EXPECT_FALSE(wd.started());
  EXPECT_EQ(RegisterFile::find_write(kW + WDTCTL), RegisterFile::write_count());
}

TEST(Watchdog, ResetCauseIsReportedOnceAndCleared) {
  RegisterFile::reset();
  RegisterFile::poke(SYSCTL_RESC, SYSCTL_RESC_WDT0 | 0x1U);  // watchdog + external reset bits
  EXPECT_TRUE(Tm4cWatchdog::take_reset_cause());
  EXPECT_EQ(RegisterFile::peek(SYSCTL_RESC), 0x1U);
  EXPECT_FALSE(Tm4cWatchdog::take_reset_cause());
}

}  // namespace
