// The 80 MHz clock sequence (docs/hardware_facts.md 2, RCC2 steps 1-9) against the register file.
#include "bluefoot/tm4c123/sysctl.h"

#include <gtest/gtest.h>

#include "bluefoot/mmio/register_file.h"
#include "bluefoot/tm4c123/regs/sysctl.h"

using bluefoot::mmio::RegisterFile;
using namespace bluefoot::tm4c123;       // NOLINT
using namespace bluefoot::tm4c123::reg;  // NOLINT

namespace {

TEST(Sysctl, ClockSequenceProgramsRcc2For80MHzAndLeavesBypassAfterLock) {
  RegisterFile::reset();
  RegisterFile::poke(SYSCTL_RCC, 0x078E3AD1U);   // datasheet reset value of RCC
  RegisterFile::poke(SYSCTL_RCC2, 0x07C06810U);  // reset value of RCC2
  RegisterFile::poke(SYSCTL_RIS, SYSCTL_RIS_PLLLRIS);
  ASSERT_TRUE(sysctl_clock_80mhz());
  const uint32_t rcc2 = RegisterFile::peek(SYSCTL_RCC2);
  EXPECT_NE(rcc2 & SYSCTL_RCC2_USERCC2, 0U);
  EXPECT_NE(rcc2 & SYSCTL_RCC2_DIV400, 0U);
  EXPECT_EQ(rcc2 & SYSCTL_RCC2_PWRDN2, 0U);
  EXPECT_EQ(rcc2 & SYSCTL_RCC2_OSCSRC2_M, 0U);
  EXPECT_EQ((rcc2 >> 22) & 0x7FU, 4U);  // 400 MHz / (4 + 1)
  EXPECT_EQ(rcc2 & SYSCTL_RCC2_BYPASS2, 0U);
  EXPECT_EQ(RegisterFile::peek(SYSCTL_RCC) & SYSCTL_RCC_XTAL_M, SYSCTL_RCC_XTAL_16MHZ);
  // Bypass set first, cleared last.
  const size_t first = RegisterFile::find_write(SYSCTL_RCC2);
  const size_t second = RegisterFile::find_write(SYSCTL_RCC2, first + 1);
  EXPECT_NE(RegisterFile::write_at(second).value & SYSCTL_RCC2_BYPASS2, 0U);
  EXPECT_EQ(RegisterFile::last_write(SYSCTL_RCC2) + 1, RegisterFile::write_count());
}

TEST(Sysctl, NoLockMeansBoundedWaitAndThePllStaysBypassed) {
  RegisterFile::reset();
  RegisterFile::poke(SYSCTL_RIS, 0);
  EXPECT_FALSE(sysctl_clock_80mhz(500));
  EXPECT_NE(RegisterFile::peek(SYSCTL_RCC2) & SYSCTL_RCC2_BYPASS2, 0U);
  EXPECT_LT(RegisterFile::read_count(), 600U);
}

}  // namespace
