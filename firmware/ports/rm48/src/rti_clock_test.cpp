#include "bluefoot/rm48/rti_clock.h"

#include <gtest/gtest.h>

#include "bluefoot/mmio/register_file.h"
#include "bluefoot/rm48/regs/rti.h"

using bluefoot::mmio::RegisterFile;
using namespace bluefoot::rm48;       // NOLINT
using namespace bluefoot::rm48::reg;  // NOLINT

namespace {

TEST(Rti, OneMicrosecondCounterAndCompareTickCounterStartedLast) {
  RegisterFile::reset();
  RtiClock clock;
  ASSERT_TRUE(clock.init(110000000, 1000));
  EXPECT_EQ(RegisterFile::peek(RTICPUC0), 109U);
  EXPECT_EQ(RegisterFile::peek(RTICOMP0), 1000U);
  EXPECT_EQ(RegisterFile::peek(RTIUDCP0), 1000U);
  EXPECT_EQ(RegisterFile::peek(RTISETINTENA), RTIINT_COMP0);
  EXPECT_EQ(RegisterFile::write_at(RegisterFile::find_write(RTIGCTRL)).value, 0U);
  EXPECT_GT(RegisterFile::last_write(RTIGCTRL), RegisterFile::last_write(RTICOMP0));
  EXPECT_GT(RegisterFile::last_write(RTIGCTRL), RegisterFile::last_write(RTICPUC0));
  EXPECT_EQ(RegisterFile::peek(RTIGCTRL), RTIGCTRL_CNT0EN);
  EXPECT_FALSE(clock.init(110500000, 1000));  // not a whole number of MHz
}

TEST(Rti, ClockIsMonotonicAcrossTheCounterWrap) {
  RegisterFile::reset();
  RtiClock clock;
  ASSERT_TRUE(clock.init(110000000, 1000));
  RegisterFile::poke(RTIFRC0, 0xFFFFFF00U);
  const uint64_t a = clock.now_us();
  RegisterFile::poke(RTIFRC0, 0x00000010U);
  const uint64_t b = clock.now_us();
  EXPECT_EQ(a, 0xFFFFFF00ULL);
  EXPECT_EQ(b, 0x100000010ULL);
  clock.isr();
  EXPECT_EQ(clock.ticks(), 1U);
  EXPECT_EQ(RegisterFile::peek(RTIINTFLAG), RTIINT_COMP0);
}

}  // namespace
