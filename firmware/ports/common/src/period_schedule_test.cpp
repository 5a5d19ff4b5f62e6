// PeriodSchedule and wait_period: the control-period wait of both chip ports, with a fake tick.
#include "bluefoot/ports/period_schedule.h"

#include <gtest/gtest.h>

using bluefoot::ports::PeriodSchedule;
using bluefoot::ports::wait_period;

namespace {

// A zero period is a programming error of the port: BF_CHECK stops it (the host port aborts).
TEST(PeriodScheduleDeathTest, AZeroPeriodFailsItsCheck) {
  PeriodSchedule s(0U);
  EXPECT_DEATH(s.start(0U), "BF_CHECK failed: .*ticks_per_period_ > 0U");
}

TEST(PeriodSchedule, BeginsOncePerPeriod) {
  PeriodSchedule s(20);
  s.start(100);
  EXPECT_EQ(s.next_tick(), 120U);
  EXPECT_FALSE(s.begun(119));
  EXPECT_TRUE(s.begun(120));
  EXPECT_EQ(s.next_tick(), 140U);
  EXPECT_FALSE(s.begun(121));
  EXPECT_EQ(s.skip_missed(139), 0U);
}

TEST(PeriodSchedule, CountsWholeMissedPeriodsAndKeepsThePhase) {
  PeriodSchedule s(20);
  s.start(0);  // next 20
  // At 75 the periods starting at 20 and 40 are over; the one at 60 has begun (late).
  EXPECT_EQ(s.skip_missed(75), 2U);
  EXPECT_EQ(s.next_tick(), 60U);
  EXPECT_TRUE(s.begun(75));
  EXPECT_EQ(s.next_tick(), 80U);
}

TEST(PeriodSchedule, WorksAcrossTheTickCounterWrap) {
  PeriodSchedule s(20);
  s.start(0xFFFFFFF0U);  // next period at 4, after the wrap
  EXPECT_EQ(s.next_tick(), 4U);
  EXPECT_FALSE(s.begun(0xFFFFFFFFU));
  EXPECT_FALSE(s.begun(3U));
  EXPECT_TRUE(s.begun(4U));
  s.start(0xFFFFFFE0U);  // next 0xFFFFFFF4
  // At 32 (after the wrap) the periods at 0xFFFFFFF4 and 8 are over, the one at 28 has begun.
  EXPECT_EQ(s.skip_missed(32U), 2U);
  EXPECT_EQ(s.next_tick(), 28U);
}

TEST(WaitPeriod, SleepsUntilThePeriodBegins) {
  PeriodSchedule s(10);
  s.start(0);  // next 10
  uint32_t now = 5;
  int idles = 0;
  bool stuck = false;
  const uint32_t missed = wait_period(
      s, 100, [&now] { return now; },
      [&](uint32_t seen) {
        EXPECT_EQ(seen, now);
        ++idles;
        ++now;  // one tick interrupt per wake-up
      },
      [&stuck] { stuck = true; });
  EXPECT_EQ(missed, 0U);
  EXPECT_EQ(now, 10U);
  EXPECT_EQ(idles, 5);
  EXPECT_FALSE(stuck);
  EXPECT_EQ(s.next_tick(), 20U);
}

TEST(WaitPeriod, ALateStepReturnsAtOnceWithTheMissedPeriods) {
  PeriodSchedule s(10);
  s.start(0);  // next 10
  int idles = 0;
  const uint32_t missed = wait_period(
      s, 100, [] { return 35U; }, [&idles](uint32_t) { ++idles; }, [] { FAIL(); });
  EXPECT_EQ(missed, 2U);  // 10 and 20; the period at 30 is the one that begins now
  EXPECT_EQ(idles, 0);
  EXPECT_EQ(s.next_tick(), 40U);
}

TEST(WaitPeriod, AStoppedTickEndsInTheStuckHandlerAfterTheBound) {
  PeriodSchedule s(10);
  s.start(0);
  int idles = 0;
  bool stuck = false;
  wait_period(
      s, 1000, [] { return 5U; }, [&idles](uint32_t) { ++idles; }, [&stuck] { stuck = true; });
  EXPECT_EQ(idles, 1000);
  EXPECT_TRUE(stuck);
}

}  // namespace
