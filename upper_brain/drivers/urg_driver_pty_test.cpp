// The URG driver through the real termios code on a pseudo-terminal, against the byte-exact
// emulator on the master side: start-up from SCIP 1.1, streaming, time mapping, a device that
// goes away and comes back, a sensor that falls silent, a sensor already streaming.
#include "drivers/urg_driver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>

#include "drivers/termios_port.h"
#include "drivers/testing/pty_device.h"
#include "lidar_wire/urg_emulator.h"

namespace bluefoot::upper {
namespace {

// The sensor: an emulator whose clock runs 200 ppm fast from an arbitrary origin, a sweep every
// 100 ms of real time. Remembers when each stamp was taken (the truth for the time mapping).
struct UrgModel {
  explicit UrgModel(bool scip11 = true) : emu(lidar_wire::UrgGeometry{}, scip11) {}
  void step(const std::vector<uint8_t>& in, double now, std::vector<uint8_t>* out) {
    std::lock_guard<std::mutex> lock(mu);
    if (t0 < 0) {
      t0 = now;
      next_sweep = now + 0.1;
    }
    emu.receive(in.data(), in.size());
    if (now >= next_sweep) {
      next_sweep += 0.1;
      if (!mute) {
        // The sweep just ended: its stamp is that of its first step, 682/1024 of 100 ms ago.
        const double stamp = now - 0.1 * 682.0 / 1024.0;
        const uint32_t ms =
            static_cast<uint32_t>((stamp - t0) * (1.0 + 200e-6) * 1000.0 + 16770000.0) & 0xFFFFFF;
        std::vector<float> r(682);
        for (size_t i = 0; i < r.size(); ++i)
          r[i] = 0.5f + 0.001f * static_cast<float>(i);
        emu.sweep(r.data(), r.size(), ms);
        truth[ms] = stamp;
      }
    }
    uint8_t b[4096];
    size_t n;
    while ((n = emu.transmit(b, sizeof b)) > 0)
      out->insert(out->end(), b, b + n);
  }
  std::mutex mu;
  lidar_wire::UrgEmulator emu;
  double t0 = -1.0, next_sweep = 0.0;
  bool mute = false;
  std::map<uint32_t, double> truth;
};

struct Rig {
  explicit Rig(bool scip11 = true)
      : model(std::make_shared<UrgModel>(scip11)),
        dev([m = model](const std::vector<uint8_t>& in, double now, std::vector<uint8_t>* out) {
          m->step(in, now, out);
        }),
        port(dev.path(), 115200),
        driver(port, clock) {}
  // Polls until `n` scans or `timeout_s`; returns the scans.
  std::vector<UrgScan> run(size_t n, double timeout_s) {
    std::vector<UrgScan> scans;
    const double end = clock.now_s() + timeout_s;
    UrgScan s;
    while (scans.size() < n && clock.now_s() < end) {
      if (driver.poll(&s))
        scans.push_back(s);
    }
    return scans;
  }
  SteadyClock clock;
  std::shared_ptr<UrgModel> model;
  testing::PtyDevice dev;
  TermiosPort port;
  UrgDriver driver;
};

TEST(UrgDriverPty, SwitchesToScip20StreamsAndMapsTime) {
  Rig rig;
  const auto scans = rig.run(25, 8.0);
  ASSERT_EQ(scans.size(), 25u);
  const std::string host = rig.dev.host_bytes();
  EXPECT_EQ(host.rfind("SCIP2.0\nMD0044072501000\n", 0), 0u) << host;
  const UrgScan& s = scans.back();
  ASSERT_EQ(s.ranges_m.size(), 682u);
  EXPECT_FLOAT_EQ(s.ranges_m[0], 0.5f);
  EXPECT_NEAR(s.ranges_m[681], 0.5 + 0.681, 1e-6);
  EXPECT_NEAR(s.angle_min_rad, -340 * 2 * M_PI / 1024, 1e-12);
  // The 24-bit counter wrapped during the run (it started 7 s before the wrap)... not needed:
  // what matters is that each stamp maps to the robot time at which it was taken.
  std::vector<double> err;
  {
    std::lock_guard<std::mutex> lock(rig.model->mu);
    for (size_t k = 10; k < scans.size(); ++k) {
      const auto it = rig.model->truth.find(scans[k].sensor_ms);
      ASSERT_NE(it, rig.model->truth.end());
      err.push_back(std::abs(scans[k].t_first_beam_s - it->second));
    }
  }
  std::sort(err.begin(), err.end());
  EXPECT_LT(err[err.size() / 2], 0.005);
  EXPECT_LT(err.back(), 0.05);
  EXPECT_EQ(rig.driver.parser_counters().errors(), 0u);
}

TEST(UrgDriverPty, ReconnectsWithinTwoSecondsAfterTheDeviceGoesAway) {
  Rig rig;
  ASSERT_EQ(rig.run(3, 5.0).size(), 3u);
  const double gone = rig.clock.now_s();
  rig.dev.unplug();
  // The driver notices the hang-up on its next read.
  UrgScan s;
  while (rig.driver.state() == UrgDriver::State::kStreaming && rig.clock.now_s() < gone + 1.0) {
    rig.driver.poll(&s);
  }
  EXPECT_NE(rig.driver.state(), UrgDriver::State::kStreaming);
  {
    std::lock_guard<std::mutex> lock(rig.model->mu);
    rig.model->emu = lidar_wire::UrgEmulator();  // a fresh power-up: SCIP 1.1 again
  }
  rig.dev.plug();
  const auto after = rig.run(1, 3.0);
  ASSERT_EQ(after.size(), 1u);
  const double back = after[0].t_received_s - gone;
  std::printf("first scan %.3f s after the device went away\n", back);
  EXPECT_LT(back, 2.0) << "first scan " << back << " s after the device went away";
  EXPECT_GE(rig.driver.counters().port_lost, 1u);
  EXPECT_GE(rig.driver.counters().opens, 2u);
}

TEST(UrgDriverPty, SilentSensorIsReopenedAndResumes) {
  Rig rig;
  ASSERT_EQ(rig.run(2, 5.0).size(), 2u);
  {
    std::lock_guard<std::mutex> lock(rig.model->mu);
    rig.model->mute = true;
  }
  rig.run(1, 1.0);
  EXPECT_GE(rig.driver.counters().scan_timeouts, 1u);
  {
    std::lock_guard<std::mutex> lock(rig.model->mu);
    rig.model->mute = false;
  }
  EXPECT_EQ(rig.run(2, 3.0).size(), 2u);
}

TEST(UrgDriverPty, SensorAlreadyInScip20AndStreaming) {
  Rig rig(false);
  {
    std::lock_guard<std::mutex> lock(rig.model->mu);
    const std::string md = "MD0044072501000\n";  // left running by an earlier program
    rig.model->emu.receive(reinterpret_cast<const uint8_t*>(md.data()), md.size());
  }
  EXPECT_EQ(rig.run(5, 5.0).size(), 5u);
}

TEST(TermiosPort, OpensAPtyAtTheRm48LinksCustomRate) {
  testing::PtyDevice dev([](const std::vector<uint8_t>& in, double, std::vector<uint8_t>* out) {
    out->insert(out->end(), in.begin(), in.end());  // echo
  });
  TermiosPort port(dev.path(), 223400);  // not a termios constant: BOTHER
  ASSERT_TRUE(port.open()) << port.last_error();
  const uint8_t msg[3] = {1, 2, 3};
  ASSERT_TRUE(port.write(msg, 3, 100));
  uint8_t got[3] = {};
  size_t n = 0;
  for (int k = 0; k < 100 && n < 3; ++k) {
    const long r = port.read(got + n, 3 - n, 20);
    ASSERT_GE(r, 0);
    n += static_cast<size_t>(r);
  }
  EXPECT_EQ(n, 3u);
  EXPECT_EQ(got[2], 3);
  TermiosPort bad(dev.path(), -5);
  EXPECT_FALSE(bad.open());
}

TEST(UrgDriverPty, MissingPortIsRetriedNotFatal) {
  SteadyClock clock;
  TermiosPort port("/nonexistent/ttyURG", 115200);
  UrgDriver driver(port, clock);
  UrgScan s;
  const double end = clock.now_s() + 0.5;
  while (clock.now_s() < end) {
    EXPECT_FALSE(driver.poll(&s));
  }
  // Retried every 0.2 s: 3 attempts in 0.5 s, not a busy loop.
  EXPECT_GE(driver.counters().open_failures, 2u);
  EXPECT_LE(driver.counters().open_failures, 4u);
}

}  // namespace
}  // namespace bluefoot::upper
