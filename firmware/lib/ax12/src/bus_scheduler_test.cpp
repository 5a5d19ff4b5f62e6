// The bus master against 16 fake AX-12A servos with wire timing (10 us per byte, the Return
// Delay Time of each servo's own register) and per-servo faults.
#include "bluefoot/ax12/bus_scheduler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <vector>

#include "bluefoot/ax12/parser.h"
#include "bluefoot/ax12/protocol.h"
#include "bluefoot/robot_model/servo_units.h"

namespace bluefoot::ax12 {
namespace {

enum class Fault { kNone, kSilent, kBadChecksum, kWrongId, kShort, kErrorBits };

struct FakeServo {
  uint8_t table[50] = {};
  Fault fault = Fault::kNone;
};

// The servos' side: parses what the master sends (whole packets, as the scheduler writes them),
// answers with the timing of the real bus, and keeps the bytes that reach the master.
class FakeBus {
 public:
  FakeBus() {
    for (int k = 0; k < 16; ++k) {
      FakeServo& s = servo[k];
      s.table[kId] = static_cast<uint8_t>(k + 1);
      s.table[kReturnDelayTime] = 250;  // 500 us, the factory default
      s.table[kStatusReturnLevel] = 2;
      set_position(k, static_cast<uint16_t>(100 + 37 * k));
      s.table[kPresentVoltage] = 118;
      s.table[kPresentTemperature] = 35;
    }
  }
  void set_position(int k, uint16_t p) {
    servo[k].table[kPresentPosition] = static_cast<uint8_t>(p & 0xFF);
    servo[k].table[kPresentPosition + 1] = static_cast<uint8_t>(p >> 8);
  }
  uint16_t goal(int k) const {
    return static_cast<uint16_t>(servo[k].table[kGoalPosition] |
                                 (servo[k].table[kGoalPosition + 1] << 8));
  }

  // Master bytes written at `now`: on the wire from max(now, line free).
  void transmit(uint64_t now_us, const uint8_t* b, size_t n) {
    uint64_t t = now_us > line_free_us_ ? now_us : line_free_us_;
    size_t at = 0;
    while (at + 4 <= n) {
      const size_t size = b[at + 3] + 4u;
      t += 10 * size;
      execute(b + at, size, t);
      at += size;
    }
    line_free_us_ = t;
    tx_bytes += n;
  }
  // Reply bytes that have arrived by `now`.
  size_t receive(uint64_t now_us, uint8_t* out, size_t cap) {
    size_t n = 0;
    while (!pending_.empty() && pending_.front().at_us <= now_us && n < cap) {
      out[n++] = pending_.front().b;
      pending_.pop_front();
    }
    return n;
  }

  FakeServo servo[16];
  size_t tx_bytes = 0;
  int sync_writes = 0;

 private:
  struct Timed {
    uint64_t at_us;
    uint8_t b;
  };
  void reply(int k, const uint8_t* params, size_t n, uint64_t end_us) {
    FakeServo& s = servo[k];
    if (s.fault == Fault::kSilent) {
      return;
    }
    uint8_t out[64];
    const uint8_t id = s.fault == Fault::kWrongId ? static_cast<uint8_t>(k + 2) : s.table[kId];
    const uint8_t err = s.fault == Fault::kErrorBits ? kErrOverload : 0;
    size_t len = encode_status(id, err, params, n, out, sizeof out);
    if (s.fault == Fault::kBadChecksum) {
      out[len - 1] ^= 0x5A;
    }
    if (s.fault == Fault::kShort) {
      len -= 2;
    }
    uint64_t t = end_us + 2u * s.table[kReturnDelayTime];
    for (size_t i = 0; i < len; ++i) {
      t += 10;
      pending_.push_back({t, out[i]});
    }
  }
  void execute(const uint8_t* b, size_t size, uint64_t end_us) {
    Packet p{};
    ASSERT_EQ(parse_packet(b, size, &p), ParseError::kOk);
    if (p.code == static_cast<uint8_t>(Instruction::kSyncWrite)) {
      ++sync_writes;
      const int l = p.params[1];
      for (size_t off = 2; off + 1 + l <= p.n_params; off += 1u + l) {
        const int k = p.params[off] - 1;
        for (int i = 0; i < l; ++i) {
          servo[k].table[p.params[0] + i] = p.params[off + 1 + i];
        }
      }
      return;
    }
    for (int k = 0; k < 16; ++k) {
      if (p.id != kBroadcastId && p.id != servo[k].table[kId]) {
        continue;
      }
      if (p.code == static_cast<uint8_t>(Instruction::kWrite)) {
        for (size_t i = 1; i < p.n_params; ++i) {
          servo[k].table[p.params[0] + i - 1] = p.params[i];
        }
        if (p.id != kBroadcastId) {
          reply(k, nullptr, 0, end_us);
        }
      } else if (p.code == static_cast<uint8_t>(Instruction::kRead)) {
        reply(k, servo[k].table + p.params[0], p.params[1], end_us);
      }
    }
  }
  std::deque<Timed> pending_;
  uint64_t line_free_us_ = 0;
};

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
  r.run(60000, 10);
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
