// The XV-11 driver's time axis over minutes, in virtual time: the packet encoder paced at
// 115 200 baud behind a port whose bytes arrive after a jittered delay, the head's speed wobbling
// as a real motor controller's does, the sensor's crystal 300 ppm fast or slow (it reports the
// speed it measures with it, quantised to 1/64 rpm).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "drivers/testing/virtual_port.h"
#include "drivers/xv11_driver.h"
#include "lidar_wire/xv11_emulator.h"

namespace bluefoot::upper {
namespace {

struct WobblingXv11 {
  explicit WobblingXv11(double ppm) : rate(1.0 + ppm * 1e-6) {}
  // True speed: 300 rpm +- 4 rpm over 2.3 s, +- 1.5 rpm over 0.37 s.
  static double rpm_at(double t) {
    return 300.0 + 4.0 * std::sin(2.0 * M_PI * t / 2.3) + 1.5 * std::sin(2.0 * M_PI * t / 0.37);
  }
  void step(double now, std::vector<uint8_t>* out) {
    while (next_ready <= now) {
      const int k = static_cast<int>(packet % 90);
      const double rpm = rpm_at(next_ready);
      const double reading_s = 60.0 / (360.0 * rpm);
      if (k == 0) {
        turn_start.push_back(next_ready - 3.0 * reading_s);
      }
      lidar_wire::Xv11Reading r[4];
      for (auto& x : r) {
        x.distance_mm = 1000;
      }
      const double reported = std::round(rpm / rate * 64.0) / 64.0;
      const auto p = lidar_wire::xv11_packet(static_cast<uint8_t>(0xA0 + k), reported, r);
      for (uint8_t b : p) {
        line_free = std::max(line_free, next_ready) + 10.0 / 115200.0;
        line.push_back({b, line_free});
      }
      ++packet;
      next_ready += 4.0 * reading_s;
    }
    size_t n = 0;
    while (n < line.size() && line[n].second <= now) {
      out->push_back(line[n++].first);
    }
    line.erase(line.begin(), line.begin() + static_cast<long>(n));
  }
  double error_s(double t) const {
    const auto it = std::lower_bound(turn_start.begin(), turn_start.end(), t);
    double best = HUGE_VAL;
    if (it != turn_start.end()) {
      best = *it - t;
    }
    if (it != turn_start.begin()) {
      best = std::min(best, t - *(it - 1));
    }
    return best;
  }
  double rate;
  long packet = 0;
  double next_ready = 0.0, line_free = 0.0;
  std::vector<std::pair<uint8_t, double>> line;
  std::vector<double> turn_start;
};

TEST(Xv11DriverDrift, MappedTurnTimesStayWithin3msOverThreeMinutes) {
  for (const double ppm : {-300.0, 300.0}) {
    testing::ManualClock clock;
    WobblingXv11 dev(ppm);
    std::mt19937_64 rng(static_cast<uint64_t>(ppm + 1000.0));
    std::exponential_distribution<double> jitter(1.0 / 0.002);
    std::uniform_real_distribution<double> spike(0.0, 0.020);
    testing::VirtualDevicePort port(
        clock,
        [&](const std::vector<uint8_t>&, double now, std::vector<uint8_t>* out) {
          dev.step(now, out);
        },
        [&] { return 0.001 + jitter(rng) + ((rng() % 50) == 0 ? spike(rng) : 0.0); });
    Xv11Driver driver(port, clock);
    std::vector<double> err;
    size_t scans = 0;
    Xv11Scan s;
    while (clock.now_s() < 180.0) {
      if (!driver.poll(&s)) {
        continue;
      }
      ++scans;
      if (clock.now_s() > 10.0) {
        err.push_back(dev.error_s(s.t_first_beam_s));
      }
    }
    std::sort(err.begin(), err.end());
    ASSERT_FALSE(err.empty());
    std::printf(
        "XV-11 %+4.0f ppm, wobbling head: %zu turns, mapped reading-0 error median %.2f ms, "
        "worst %.2f ms\n",
        ppm, scans, 1e3 * err[err.size() / 2], 1e3 * err.back());
    EXPECT_GT(scans, 880u);  // 5 turns/s for 3 min, less the first
    EXPECT_LT(err.back(), 0.003) << ppm;
    EXPECT_LT(err[err.size() / 2], 0.002) << ppm;
    EXPECT_EQ(driver.counters().opens, 1u);
    EXPECT_EQ(driver.counters().time_restarts, 0u);
    EXPECT_EQ(driver.parser_counters().bad_checksum, 0u);
  }
}

}  // namespace
}  // namespace bluefoot::upper
