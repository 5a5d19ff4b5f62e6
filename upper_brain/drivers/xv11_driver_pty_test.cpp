// The XV-11 driver through the real termios code on a pseudo-terminal, against the byte-exact
// packet encoder on the master side, paced at 115 200 baud: scans and their time, a damaged
// stream, speeds outside the valid range, a sensor that falls silent, a device that goes away and
// comes back.
#include "drivers/xv11_driver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>
#include <mutex>
#include <random>
#include <vector>

#include "drivers/termios_port.h"
#include "drivers/testing/pty_device.h"
#include "lidar_wire/xv11_emulator.h"

namespace bluefoot::upper {
namespace {

constexpr double kByteS = 10.0 / 115200.0;

// The sensor: the head turns at `rpm` (real time), a packet leaves once its fourth reading is
// taken, bytes go out at the line rate. The sensor's clock runs `clock_ppm` fast, so it reports
// the speed it measures with it, quantised to 1/64 rpm. Remembers when each turn's reading 0 was
// taken (the truth for the time mapping).
struct Xv11Model {
  void step(double now, std::vector<uint8_t>* out) {
    std::lock_guard<std::mutex> lock(mu);
    if (t_last < 0 || now - t_last > 0.05) {
      // Power-up, or back after being unplugged: the head is somewhere in a turn, the line idle.
      next_ready = now;
      line.clear();
      line_free = now;
    }
    t_last = now;
    while (next_ready <= now) {
      const int k = static_cast<int>(packet % 90);
      const double reading_s = 60.0 / (360.0 * rpm);
      if (k == 0) {
        turn_start.push_back(next_ready - 3 * reading_s);
      }
      lidar_wire::Xv11Reading r[4];
      for (int i = 0; i < 4; ++i) {
        r[i].distance_mm = static_cast<uint16_t>(500 + 4 * k + i);
        r[i].strength = 1000;
        r[i].weak = k == 10;  // readings 40..43: strength warning
      }
      const double reported = std::round(rpm / (1.0 + clock_ppm * 1e-6) * 64.0) / 64.0;
      auto p = lidar_wire::xv11_packet(static_cast<uint8_t>(0xA0 + k), reported, r);
      std::vector<uint8_t> bytes(p.begin(), p.end());
      if (corrupt > 0 && k == 40) {
        --corrupt;
        bytes[7] ^= 0x10;  // a flipped bit inside packet 40: its checksum fails
        for (int j = 0; j < 25; ++j) {
          bytes.push_back(static_cast<uint8_t>(rng()));  // and line noise after it
        }
        bytes.push_back(0xFA);  // a false start right before the next packet
      }
      for (uint8_t b : bytes) {
        line_free = std::max(line_free, next_ready) + kByteS;
        line.push_back({b, line_free});
      }
      ++packet;
      next_ready += 4 * reading_s;
    }
    while (!line.empty() && line.front().second <= now) {
      if (!mute) {
        out->push_back(line.front().first);
      }
      line.pop_front();
    }
  }
  // The truth nearest to a mapped time.
  double error_s(double t) {
    std::lock_guard<std::mutex> lock(mu);
    double best = 1e9;
    for (double s : turn_start) {
      best = std::min(best, std::abs(t - s));
    }
    return best;
  }
  void set(double new_rpm, bool new_mute = false) {
    std::lock_guard<std::mutex> lock(mu);
    rpm = new_rpm;
    mute = new_mute;
  }

  std::mutex mu;
  double rpm = 300.0;
  double clock_ppm = 300.0;
  bool mute = false;
  int corrupt = 0;
  double t_last = -1.0, next_ready = 0.0, line_free = 0.0;
  long packet = 0;
  std::deque<std::pair<uint8_t, double>> line;
  std::vector<double> turn_start;
  std::mt19937 rng{5};
};

struct Rig {
  Rig()
      : model(std::make_shared<Xv11Model>()),
        dev([m = model](const std::vector<uint8_t>&, double now, std::vector<uint8_t>* out) {
          m->step(now, out);
        }),
        port(dev.path(), 115200),
        driver(port, clock) {}
  std::vector<Xv11Scan> run(size_t n, double timeout_s) {
    std::vector<Xv11Scan> scans;
    const double end = clock.now_s() + timeout_s;
    Xv11Scan s;
    while (scans.size() < n && clock.now_s() < end) {
      if (driver.poll(&s)) {
        scans.push_back(s);
      }
    }
    return scans;
  }
  SteadyClock clock;
  std::shared_ptr<Xv11Model> model;
  testing::PtyDevice dev;
  TermiosPort port;
  Xv11Driver driver;
};

TEST(Xv11DriverPty, AssemblesTurnsAndMapsTime) {
  Rig rig;
  const auto scans = rig.run(14, 6.0);
  ASSERT_EQ(scans.size(), 14u);
  const Xv11Scan& s = scans.back();
  EXPECT_EQ(s.packets, 90);
  EXPECT_NEAR(s.rpm, 300.0 / 1.0003, 1.0 / 64);
  for (size_t i = 0; i < 360; ++i) {
    EXPECT_EQ(s.distance_mm[i], 500 + i) << i;
    if (i >= 40 && i < 44) {
      EXPECT_EQ(s.flag[i], Xv11Flag::kWeak) << i;
      EXPECT_EQ(s.ranges_m[i], 0.0f) << i;  // kept out of mapping
      continue;
    }
    ASSERT_EQ(s.flag[i], Xv11Flag::kValid) << i;
    ASSERT_NEAR(s.ranges_m[i], 0.5 + 0.001 * static_cast<double>(i), 1e-6) << i;
  }
  EXPECT_NEAR(s.time_increment_s, 60.0 / (360.0 * 300.0), 1e-6);
  // Each turn's reading 0 maps to the robot time at which the head passed it.
  std::vector<double> err;
  for (size_t k = 4; k < scans.size(); ++k) {
    err.push_back(rig.model->error_s(scans[k].t_first_beam_s));
  }
  std::sort(err.begin(), err.end());
  std::printf("XV-11 mapped time error: median %.2f ms, worst %.2f ms\n", 1e3 * err[err.size() / 2],
              1e3 * err.back());
  EXPECT_LT(err[err.size() / 2], 0.003);  // 22 byte times (1.9 ms) of line delay removed
  EXPECT_LT(err.back(), 0.05);
  EXPECT_EQ(rig.driver.parser_counters().bad_checksum, 0u);
  EXPECT_EQ(rig.driver.counters().speed_refused, 0u);
}

TEST(Xv11DriverPty, DamagedPacketCostsOnlyItsOwnReadings) {
  Rig rig;
  ASSERT_EQ(rig.run(2, 3.0).size(), 2u);
  {
    std::lock_guard<std::mutex> lock(rig.model->mu);
    rig.model->corrupt = 2;
  }
  const auto scans = rig.run(4, 3.0);
  ASSERT_EQ(scans.size(), 4u);
  int damaged = 0;
  for (const Xv11Scan& s : scans) {
    if (s.packets == 90) {
      continue;
    }
    ++damaged;
    EXPECT_EQ(s.packets, 89);
    for (int i = 160; i < 164; ++i) {
      EXPECT_EQ(s.flag[static_cast<size_t>(i)], Xv11Flag::kMissing) << i;
    }
    // Resync within one frame: the packet right after the damage and its false start is there.
    for (int i = 164; i < 168; ++i) {
      EXPECT_EQ(s.flag[static_cast<size_t>(i)], Xv11Flag::kValid) << i;
    }
  }
  EXPECT_EQ(damaged, 2);
  EXPECT_GE(rig.driver.parser_counters().bad_checksum, 2u);
}

TEST(Xv11DriverPty, TurnsOutsideTheSpeedRangeAreRefusedAndCounted) {
  Rig rig;
  ASSERT_EQ(rig.run(1, 3.0).size(), 1u);
  // Too slow (ranges not valid): every turn refused but the one the change fell into.
  rig.model->set(120.0);
  EXPECT_LE(rig.run(100, 2.5).size(), 1u);
  const uint64_t slow = rig.driver.counters().speed_refused;
  EXPECT_GE(slow, 3u);
  rig.model->set(380.0);  // too fast
  EXPECT_LE(rig.run(100, 1.2).size(), 1u);
  EXPECT_GE(rig.driver.counters().speed_refused, slow + 4);
  rig.model->set(300.0);
  const auto back = rig.run(2, 3.0);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].flag[100], Xv11Flag::kValid);
}

TEST(Xv11DriverPty, ReconnectsWithinTwoSecondsAfterTheDeviceGoesAway) {
  Rig rig;
  ASSERT_EQ(rig.run(2, 3.0).size(), 2u);
  const double gone = rig.clock.now_s();
  rig.dev.unplug();
  Xv11Scan s;
  while (rig.driver.state() == Xv11Driver::State::kStreaming && rig.clock.now_s() < gone + 1.0) {
    rig.driver.poll(&s);
  }
  EXPECT_NE(rig.driver.state(), Xv11Driver::State::kStreaming);
  rig.run(1, 0.3);  // the port is missing now: open() fails and is retried
  EXPECT_GE(rig.driver.counters().open_failures, 1u);
  const double replug = rig.clock.now_s();
  rig.dev.plug();
  const auto after = rig.run(1, 3.0);
  ASSERT_EQ(after.size(), 1u);
  const double back = after[0].t_received_s - replug;
  std::printf("XV-11: first scan %.3f s after the device came back\n", back);
  EXPECT_LT(back, 2.0);
  EXPECT_GE(rig.driver.counters().port_lost, 1u);
  EXPECT_GE(rig.driver.counters().opens, 2u);
}

TEST(Xv11DriverPty, SilentSensorTimesOutAndResumes) {
  Rig rig;
  ASSERT_EQ(rig.run(1, 3.0).size(), 1u);
  rig.model->set(300.0, true);
  rig.run(1, 0.8);
  EXPECT_GE(rig.driver.counters().data_timeouts, 1u);
  const double unmute = rig.clock.now_s();
  rig.model->set(300.0, false);
  const auto after = rig.run(1, 3.0);
  ASSERT_EQ(after.size(), 1u);
  EXPECT_LT(after[0].t_received_s - unmute, 2.0);
}

}  // namespace
}  // namespace bluefoot::upper
