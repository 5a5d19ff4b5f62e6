#include "drivers/time_sync.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace bluefoot::upper {
namespace {

TEST(CounterUnwrapper, Wraps24Bits) {
  CounterUnwrapper u(24);
  EXPECT_EQ(u.unwrap(0xFFFFF0), 0xFFFFF0u);
  EXPECT_EQ(u.unwrap(0x000010), 0x1000010u);
  EXPECT_EQ(u.unwrap(0x000020), 0x1000020u);
}

TEST(TimeSync, RecoversOffsetAndDriftThroughJitter) {
  // Sensor clock 150 ppm fast and 1234.5 s ahead; the delay is 2 ms plus exponential jitter.
  std::mt19937_64 rng(7);
  std::exponential_distribution<double> jitter(1.0 / 0.004);
  TimeSyncConfig c;
  c.min_latency_s = 0.002;
  TimeSync s(c);
  const double drift = 150e-6;
  double worst = 0.0;
  for (int k = 0; k < 6000; ++k) {  // 10 minutes at 10 Hz
    const double t = 0.1 * k;       // robot time of the stamp
    const double sensor = 1234.5 + t * (1.0 + drift);
    s.add(sensor, t + 0.002 + jitter(rng));
    if (k > 300) {
      worst = std::max(worst, std::abs(s.to_robot(sensor) - t));
    }
  }
  // Without drift compensation the error would reach 150 ppm x 60 s window = 9 ms.
  EXPECT_LT(worst, 0.0015);
  EXPECT_NEAR(s.skew(), 1.0 / (1.0 + drift) - 1.0, 20e-6);
}

TEST(TimeSync, ResetsWhenTheSensorClockRestarts) {
  TimeSync s;
  s.add(100.0, 5.0);
  s.add(100.1, 5.1);
  s.add(0.0, 6.0);
  EXPECT_EQ(s.samples(), 1u);
  EXPECT_NEAR(s.to_robot(0.0), 6.0, 1e-12);
}

}  // namespace
}  // namespace bluefoot::upper
