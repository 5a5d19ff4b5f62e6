// The bus master against 16 fake AX-12A servos with wire timing (10 us per byte, the Return
// Delay Time of each servo's own register) and per-servo faults.
#include "bluefoot/ax12/bus_scheduler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bluefoot/ax12/fake_servos.h"
#include "bluefoot/ax12/parser.h"
#include "bluefoot/ax12/protocol.h"
#include "bluefoot/robot_model/servo_units.h"

namespace bluefoot::ax12 {
namespace {

using testing::FakeBus;
using testing::Fault;

struct Rig {
  explicit Rig(BusModel m = ax12_default_bus_model())
      : model(m), bus(model, bluefoot_default_model().servo) {}
  // Runs the master with a step every `tick_us` until `until_us`.
  void run(uint64_t until_us, uint64_t tick_us) {
    uint8_t rx[64];
    uint8_t tx[BusScheduler::kMaxTxBytes];
    for (; now_us < until_us; now_us += tick_us) {
      const size_t n_rx = fake.receive(now_us, rx, sizeof rx);
      const size_t n_tx = bus.step(now_us, rx, n_rx, tx, sizeof tx);
      fake.transmit(now_us, tx, n_tx);
    }
  }
  BusModel model;
  BusScheduler bus;
  FakeBus fake;
  uint64_t now_us = 0;
};

TEST(Ax12Bus, ConfiguresEveryServoAndReadsEveryPosition) {
  Rig r;
  r.run(200000, 10);  // > 16 cycles: every servo had its slow-rotation turn
  for (int k = 0; k < 16; ++k) {
    EXPECT_EQ(r.fake.servo[k].table[kReturnDelayTime], r.model.return_delay_units) << k;
    const ServoState& s = r.bus.servo(k);
    EXPECT_TRUE(s.configured);
    EXPECT_FALSE(s.stale);
    EXPECT_FALSE(s.lost);
    EXPECT_EQ(s.position, 100 + 37 * k);
    EXPECT_FLOAT_EQ(s.position_rad,
                    servo_rad_from_position(bluefoot_default_model().servo, s.position));
    EXPECT_EQ(s.voltage_dV, 118) << "slow rotation reads voltage";
    EXPECT_EQ(s.temperature_C, 35);
    EXPECT_EQ(s.counters.no_reply, 0u);
  }
  EXPECT_EQ(r.bus.lost_mask(), 0);
  EXPECT_EQ(r.bus.counters().stray_bytes, 0u);
}

TEST(Ax12Bus, FullCyclesAboveOneHundredHertz) {
  // Step every 10 us (the chip runs the scheduler on every UART interrupt and tick).
  Rig r;
  r.bus.set_torque(true);
  for (int k = 0; k < 16; ++k) {
    r.bus.set_goal_rad(k, 0.1f * static_cast<float>(k - 8));
  }
  r.run(1000000, 10);
  const uint32_t cycles = r.bus.counters().full_cycles;
  EXPECT_GE(cycles, 100u);
  // Steady state: each cycle is one SYNC_WRITE and 16 READs, 3.9 ms with RDT 20 us.
  EXPECT_LT(r.bus.counters().last_cycle_us, 10000u);
  EXPECT_GT(1e6 / r.bus.counters().last_cycle_us, 100.0);
  EXPECT_EQ(r.fake.sync_writes, static_cast<int>(r.bus.counters().sync_writes));
  for (int k = 0; k < 16; ++k) {
    EXPECT_EQ(r.fake.goal(k), servo_position_from_rad(bluefoot_default_model().servo,
                                                      0.1f * static_cast<float>(k - 8)));
    EXPECT_EQ(r.fake.servo[k].table[kTorqueEnable], 1);
  }
}

TEST(Ax12Bus, TorqueOffIsRepeatedAndNoGoalIsSent) {
  Rig r;
  r.bus.set_goal_rad(0, 0.5f);
  r.bus.set_torque(true);
  r.run(20000, 10);
  EXPECT_EQ(r.fake.servo[0].table[kTorqueEnable], 1);
  r.bus.set_torque(false);
  const int syncs = r.fake.sync_writes;
  const uint32_t torque_writes = r.bus.counters().torque_writes;
  r.run(40000, 10);
  EXPECT_EQ(r.fake.sync_writes, syncs);
  for (int k = 0; k < 16; ++k) {
    EXPECT_EQ(r.fake.servo[k].table[kTorqueEnable], 0);
  }
  EXPECT_GE(r.bus.counters().torque_writes - torque_writes, 4u);
}

TEST(Ax12Bus, TorqueOffGoesOutBeforeTheNextRequestNotAtTheCycleEnd) {
  Rig r;
  r.bus.set_goal_rad(0, 0.5f);
  r.bus.set_torque(true);
  r.run(60000, 10);            // configured: replies within 0.3 ms
  r.run(r.now_us + 1500, 10);  // somewhere inside a cycle (3.9 ms long)
  ASSERT_EQ(r.fake.servo[15].table[kTorqueEnable], 1);
  r.bus.set_torque(false);
  // The reply in flight (at most 0.3 ms) plus the 8-byte broadcast.
  r.run(r.now_us + 500, 10);
  for (int k = 0; k < 16; ++k) {
    EXPECT_EQ(r.fake.servo[k].table[kTorqueEnable], 0) << k;
  }
}

TEST(Ax12Bus, NanGoalIsIgnored) {
  Rig r;
  r.bus.set_goal_rad(2, 0.3f);
  const uint16_t before = r.bus.goal_position(2);
  r.bus.set_goal_rad(2, std::nanf(""));
  EXPECT_EQ(r.bus.goal_position(2), before);
}

TEST(Ax12Bus, SilentServoIsLostKeepsItsLastValueAndComesBack) {
  Rig r;
  r.run(30000, 10);
  const uint16_t last = r.bus.servo(5).position;
  r.fake.servo[5].fault = Fault::kSilent;
  r.fake.set_position(5, 900);
  const uint32_t c0 = r.bus.counters().full_cycles;
  r.run(30000 + 20000 + 4000 * r.model.lost_after_misses, 10);  // N cycles of about 4 ms
  const ServoState& s = r.bus.servo(5);
  EXPECT_TRUE(s.lost);
  EXPECT_TRUE(s.stale);
  EXPECT_EQ(s.position, last);
  EXPECT_GE(s.counters.no_reply, r.model.lost_after_misses);
  EXPECT_EQ(r.bus.lost_mask(), 1u << 5);
  EXPECT_EQ(r.bus.stale_mask() & ~(1u << 5), 0u);
  // The others keep being read, and the cycle rate stays above 100 Hz.
  EXPECT_GT(r.bus.counters().full_cycles - c0, 3u);
  EXPECT_LT(r.bus.counters().last_cycle_us, 10000u);
  // Back (e.g. power restored with the default delay): found on a lost poll, configured again.
  r.fake.servo[5].fault = Fault::kNone;
  r.fake.servo[5].table[kReturnDelayTime] = 250;
  r.run(200000, 10);
  EXPECT_FALSE(r.bus.servo(5).lost);
  EXPECT_FALSE(r.bus.servo(5).stale);
  EXPECT_EQ(r.bus.servo(5).position, 900);
  EXPECT_EQ(r.fake.servo[5].table[kReturnDelayTime], r.model.return_delay_units);
}

TEST(Ax12Bus, EachBadReplyIsCountedForItsServo) {
  Rig r;
  r.run(30000, 10);
  r.fake.servo[1].fault = Fault::kBadChecksum;
  r.fake.servo[2].fault = Fault::kWrongId;
  r.fake.servo[3].fault = Fault::kShort;
  r.fake.servo[4].fault = Fault::kErrorBits;
  r.fake.set_position(4, 777);
  r.run(40000, 10);
  EXPECT_GT(r.bus.servo(1).counters.bad_checksum, 0u);
  EXPECT_GT(r.bus.servo(2).counters.wrong_id, 0u);
  EXPECT_GT(r.bus.servo(3).counters.short_reply, 0u);
  EXPECT_GT(r.bus.servo(4).counters.error_bits, 0u);
  EXPECT_EQ(r.bus.servo(4).last_error, kErrOverload);
  EXPECT_EQ(r.bus.servo(4).position, 777) << "error bits do not invalidate the data";
  EXPECT_FALSE(r.bus.servo(4).stale);
  for (int k = 1; k <= 3; ++k) {
    EXPECT_TRUE(r.bus.servo(k).stale) << k;
    EXPECT_EQ(r.bus.servo(k).counters.no_reply, 0u) << k;
  }
  EXPECT_EQ(r.bus.servo(0).counters.bad_checksum + r.bus.servo(0).counters.wrong_id, 0u);
}

TEST(Ax12Bus, OnAOneMillisecondTickEachReadCostsATick) {
  // The SIL harness's 1 ms tick: one transaction per tick, 17 ticks per cycle (the SYNC_WRITE
  // rides with the first READ): 58.8 Hz, which is why the chip runs the scheduler on every
  // UART interrupt (docs/lower_brain.md).
  Rig r;
  r.run(1000000, 1000);
  EXPECT_EQ(r.bus.counters().last_cycle_us, 16000u);
  EXPECT_NEAR(static_cast<double>(r.bus.counters().full_cycles), 1e6 / 16000, 3.0);
}

}  // namespace
}  // namespace bluefoot::ax12
