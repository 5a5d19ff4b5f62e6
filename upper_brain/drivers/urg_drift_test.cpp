// The URG driver's time mapping over minutes, in virtual time: the byte-exact emulator behind a
// port whose replies arrive after a jittered delay, with the sensor's crystal 100..500 ppm fast or
// slow and its 24-bit millisecond counter wrapping during the run. The whole driver path runs
// (SCIP 1.1 -> 2.0, MD, parser, unwrapping, TimeSync); only the clock is simulated.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <vector>

#include "drivers/testing/virtual_port.h"
#include "drivers/urg_driver.h"
#include "lidar_wire/urg_emulator.h"

namespace bluefoot::upper {
namespace {

// The sensor's counter starts 80 s before it wraps (2^24 ms = 4.66 h).
constexpr double kCounterStartMs = 16777216.0 - 80000.0;

struct DriftingUrg {
  explicit DriftingUrg(double ppm) : rate(1.0 + ppm * 1e-6) {}
  void step(const std::vector<uint8_t>& in, double now, std::vector<uint8_t>* out) {
    emu.receive(in.data(), in.size());
    // Sweep k starts when the sensor's clock reads 100 k ms and ends 682/1024 of a turn later.
    const double sensor_ms = now * 1e3 * rate;
    while (sensor_ms >= 100.0 * static_cast<double>(k) + 100.0 * 682.0 / 1024.0) {
      const double start_ms = 100.0 * static_cast<double>(k);
      const auto stamp =
          static_cast<uint32_t>(static_cast<uint64_t>(kCounterStartMs + start_ms) & 0xFFFFFF);
      truth[stamp] = start_ms * 1e-3 / rate;  // robot time at which the counter read `stamp`
      emu.sweep(ranges.data(), ranges.size(), stamp);
      ++k;
    }
    uint8_t b[4096];
    size_t n;
    while ((n = emu.transmit(b, sizeof b)) > 0) {
      out->insert(out->end(), b, b + n);
    }
  }
  double rate;
  long k = 0;
  lidar_wire::UrgEmulator emu;
  std::vector<float> ranges = std::vector<float>(682, 1.0f);
  std::map<uint32_t, double> truth;
};

struct DriftResult {
  double worst_s = 0.0;  ///< |mapped - true| after the warm-up, drift-compensated
  double median_s = 0.0;
  double uncompensated_s = 0.0;  ///< the same stamps with the offset of the first 10 s only
  size_t scans = 0;
};

DriftResult run(double ppm, double minutes, uint64_t seed) {
  testing::ManualClock clock;
  DriftingUrg dev(ppm);
  std::mt19937_64 rng(seed);
  std::exponential_distribution<double> jitter(1.0 / 0.002);
  std::uniform_real_distribution<double> spike(0.0, 0.020);
  // USB and scheduling: 1 ms fixed, exponential 2 ms mean, and 2 % of replies 0..20 ms later.
  testing::VirtualDevicePort port(
      clock,
      [&](const std::vector<uint8_t>& in, double now, std::vector<uint8_t>* out) {
        dev.step(in, now, out);
      },
      [&] { return 0.001 + jitter(rng) + ((rng() % 50) == 0 ? spike(rng) : 0.0); });
  UrgDriver driver(port, clock);
  DriftResult r;
  std::vector<double> err;
  double first_offset = HUGE_VAL;
  UrgScan s;
  while (clock.now_s() < minutes * 60.0) {
    if (!driver.poll(&s)) {
      continue;
    }
    const double truth = dev.truth.at(s.sensor_ms);
    ++r.scans;
    if (clock.now_s() < 10.0) {
      // What a driver without drift compensation would keep: the least delay seen at start.
      first_offset =
          std::min(first_offset, s.t_received_s - 0.1 * 682.0 / 1024.0 - truth * dev.rate);
      continue;
    }
    err.push_back(std::abs(s.t_first_beam_s - truth));
    r.uncompensated_s =
        std::max(r.uncompensated_s, std::abs(truth * dev.rate + first_offset - truth));
  }
  std::sort(err.begin(), err.end());
  r.worst_s = err.empty() ? HUGE_VAL : err.back();
  r.median_s = err.empty() ? HUGE_VAL : err[err.size() / 2];
  EXPECT_EQ(driver.counters().opens, 1u);
  EXPECT_EQ(driver.parser_counters().errors(), 0u);
  return r;
}

TEST(UrgDriverDrift, MappedStampsStayWithin3msOverFiveMinutes) {
  for (const double ppm : {-500.0, -100.0, 100.0, 500.0}) {
    const DriftResult r = run(ppm, 5.0, static_cast<uint64_t>(ppm + 1000.0));
    std::printf(
        "%+5.0f ppm: %zu scans, mapped stamp error median %.2f ms, worst %.2f ms; "
        "without drift compensation up to %.1f ms\n",
        ppm, r.scans, 1e3 * r.median_s, 1e3 * r.worst_s, 1e3 * r.uncompensated_s);
    EXPECT_GT(r.scans, 2900u) << ppm;  // 3000 in 5 min, less the start-up
    EXPECT_LT(r.worst_s, 0.003) << ppm << " ppm";
    EXPECT_LT(r.median_s, 0.002) << ppm << " ppm";
    EXPECT_GT(r.uncompensated_s, 10.0 * r.worst_s) << ppm << " ppm";
  }
}

TEST(UrgDriverVirtual, ForeignStreamIsIgnoredUntilItsOwnScansCome) {
  testing::ManualClock clock;
  DriftingUrg dev(0.0);
  dev.emu = lidar_wire::UrgEmulator(lidar_wire::UrgGeometry{}, false);  // already in SCIP 2.0
  const std::string md = "MD0100020001000\n";  // another program's extent, left running
  dev.emu.receive(reinterpret_cast<const uint8_t*>(md.data()), md.size());
  testing::VirtualDevicePort port(
      clock,
      [&](const std::vector<uint8_t>& in, double now, std::vector<uint8_t>* out) {
        dev.step(in, now, out);
      },
      [] { return 0.002; });
  UrgDriver driver(port, clock);
  clock.advance(0.35);  // the stream has been running for three sweeps when the driver starts
  std::vector<UrgScan> scans;
  UrgScan s;
  while (clock.now_s() < 3.0) {
    if (driver.poll(&s)) {
      scans.push_back(s);
    }
  }
  ASSERT_GT(scans.size(), 20u);
  for (const UrgScan& x : scans) {
    EXPECT_EQ(x.ranges_m.size(), 682u);
  }
  EXPECT_GE(driver.counters().ignored_scans, 1u);
}

}  // namespace
}  // namespace bluefoot::upper
