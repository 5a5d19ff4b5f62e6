// Debounce and battery monitor.
#include "bluefoot/apps/lower_brain/inputs.h"

#include <gtest/gtest.h>

#include <cmath>

namespace bluefoot::apps {
namespace {

TEST(Debounced, ChangesOnlyAfterTheLevelHeldForTheDebounceTime) {
  Debounced d(5000, false);
  for (int i = 0; i < 4; ++i) {
    EXPECT_FALSE(d.update(true, 1000)) << i;
  }
  EXPECT_TRUE(d.update(true, 1000));  // 5 ms held
  // A 3 ms bounce back to open is ignored and restarts nothing once the level returns.
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(d.update(false, 1000));
  }
  EXPECT_TRUE(d.update(true, 1000));
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(d.update(false, 1000));
  }
  EXPECT_FALSE(d.update(false, 1000));
}

TEST(BatteryMonitor, LowOnlyAfterTheTripTimeAndRecoversAboveTheHysteresis) {
  BatteryMonitor b(0.5f, 10.5f, 11.1f, 1000000);
  b.update(12.0f, 1000);
  EXPECT_FALSE(b.low());
  EXPECT_FLOAT_EQ(b.volts(), 12.0f);
  // A 0.2 s dip to 9 V (servo current spike): filtered it stays above 10.5 V or is too short.
  for (int i = 0; i < 200; ++i) {
    b.update(9.0f, 1000);
  }
  EXPECT_FALSE(b.low());
  // Sagging to 10.0 V for good: low after the filter settles below 10.5 V and 1 s more.
  int ms = 0;
  while (!b.low() && ms < 5000) {
    b.update(10.0f, 1000);
    ++ms;
  }
  EXPECT_TRUE(b.low());
  EXPECT_GT(ms, 1000);
  EXPECT_LT(ms, 2500);
  // Back to 10.8 V (between the thresholds): still low. Above 11.1 V: recovered.
  for (int i = 0; i < 5000; ++i) {
    b.update(10.8f, 1000);
  }
  EXPECT_TRUE(b.low());
  for (int i = 0; i < 5000; ++i) {
    b.update(11.5f, 1000);
  }
  EXPECT_FALSE(b.low());
}

TEST(BatteryMonitor, NanAndNegativeReadingsCountAsAFlatBattery) {
  BatteryMonitor b(0.0f, 10.5f, 11.1f, 0);
  b.update(12.0f, 1000);
  EXPECT_FALSE(b.low());
  b.update(std::nanf(""), 1000);
  EXPECT_TRUE(b.low());
  EXPECT_TRUE(std::isfinite(b.volts()));
  b.update(12.0f, 1000);
  b.update(-3.0f, 1000);
  EXPECT_TRUE(b.low());
}

TEST(BatteryMonitor, NotTrustedBeforeItHasBeenAboveTheRecoverLevel) {
  BatteryMonitor b(0.5f, 10.5f, 11.1f, 1000000);
  b.update(10.8f, 1000);
  EXPECT_TRUE(b.low());
}

}  // namespace
}  // namespace bluefoot::apps
