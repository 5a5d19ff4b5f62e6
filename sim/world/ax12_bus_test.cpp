#include "world/ax12_bus.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "world/servo_model.h"

namespace bluefoot::sim {
namespace {

const ServoModel& servo() {
  return bluefoot_default_model().servo;
}

// Feeds a packet at 1 Mbps (10 us per byte) from t0; returns the last byte's arrival.
int64_t feed(Ax12Bus& bus, std::vector<uint8_t> bytes, int64_t t0 = 0) {
  int64_t t = t0;
  for (uint8_t b : bytes) {
    t += 10000;
    bus.receive(b, t);
  }
  return t;
}

// docs/hardware_facts.md 1 test vectors (checksums recomputed there).
TEST(Ax12Bus, PingAnswersWithAnEmptyStatusAfterTheReturnDelay) {
  Ax12Bus bus(servo());
  const int64_t end = feed(bus, {0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB});
  ASSERT_EQ(bus.responses().size(), 1u);
  EXPECT_EQ(bus.responses().front().bytes,
            (std::vector<uint8_t>{0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC}));
  EXPECT_EQ(bus.responses().front().release_ns, end + 500000);  // default 250 x 2 us
}

TEST(Ax12Bus, ReadTemperature) {
  Ax12Bus bus(servo());
  feed(bus, {0xFF, 0xFF, 0x01, 0x04, 0x02, 0x2B, 0x01, 0xCC});
  ASSERT_EQ(bus.responses().size(), 1u);
  EXPECT_EQ(bus.responses().front().bytes,
            (std::vector<uint8_t>{0xFF, 0xFF, 0x01, 0x03, 0x00, 0x20, 0xDB}));
}

TEST(Ax12Bus, WriteSetsTheTableAndAnswers) {
  Ax12Bus bus(servo());
  feed(bus, {0xFF, 0xFF, 0x01, 0x05, 0x03, 0x0C, 0x64, 0xAA, 0xDC});
  EXPECT_EQ(bus.reg(0, 12), 0x64);
  EXPECT_EQ(bus.reg(0, 13), 0xAA);
  ASSERT_EQ(bus.responses().size(), 1u);
  EXPECT_EQ(bus.responses().front().bytes,
            (std::vector<uint8_t>{0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC}));
}

TEST(Ax12Bus, SyncWriteSetsGoalsWithoutAnswer) {
  Ax12Bus bus(servo());
  feed(bus, {0xFF, 0xFF, 0xFE, 0x0E, 0x83, 0x1E, 0x04, 0x00, 0x10, 0x00, 0x50, 0x01, 0x01, 0x20,
             0x02, 0x60, 0x03, 0x67});
  EXPECT_TRUE(bus.responses().empty());
  double q = 0.0;
  ASSERT_TRUE(bus.take_goal(0, q));  // id 1 = joint 0: goal 0x220 = 544
  EXPECT_NEAR(q, servo_rad_from_steps(servo(), 544), 1e-12);
  EXPECT_FALSE(bus.take_goal(0, q));  // once
  EXPECT_FALSE(bus.take_goal(1, q));  // id 0 is not on this bus
  EXPECT_EQ(bus.counters().goals, 1);
}

TEST(Ax12Bus, BadChecksumAndGarbageAreCountedAndSkipped) {
  Ax12Bus bus(servo());
  feed(bus, {0x12, 0x34, 0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFA,  // wrong checksum
             0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB});            // good PING
  EXPECT_EQ(bus.counters().bad_checksum, 1);
  EXPECT_EQ(bus.counters().discarded_bytes, 2);
  EXPECT_EQ(bus.counters().packets, 1);
  EXPECT_EQ(bus.responses().size(), 1u);
}

TEST(Ax12Bus, PresentValuesAndTorqueEnable) {
  Ax12Bus bus(servo());
  EXPECT_FALSE(bus.torque_enabled(3));
  // Broadcast WRITE of Torque Enable = 1: no answer, every servo on.
  std::vector<uint8_t> p = {0xFF, 0xFF, 0xFE, 0x04, 0x03, 0x18, 0x01};
  p.push_back(Ax12Bus::checksum(p.data() + 2, p.size() - 2));
  feed(bus, p);
  EXPECT_TRUE(bus.torque_enabled(3));
  EXPECT_TRUE(bus.responses().empty());
  bus.set_present(3, 0.5, -1.0, -0.4, 11.7);
  const int pos = bus.reg(3, 36) | (bus.reg(3, 37) << 8);
  EXPECT_EQ(pos, servo_steps_from_rad(servo(), 0.5));
  EXPECT_EQ(bus.reg(3, 41) & 0x04, 0x04);  // load direction bit (CW)
  EXPECT_EQ(bus.reg(3, 42), 117);          // 11.7 V
  // READ 2 bytes at 36 from id 4 returns that position.
  std::vector<uint8_t> r = {0xFF, 0xFF, 0x04, 0x04, 0x02, 0x24, 0x02};
  r.push_back(Ax12Bus::checksum(r.data() + 2, r.size() - 2));
  feed(bus, r);
  ASSERT_EQ(bus.responses().size(), 1u);
  const auto& b = bus.responses().front().bytes;
  ASSERT_EQ(b.size(), 8u);
  EXPECT_EQ(b[5] | (b[6] << 8), pos);
  EXPECT_EQ(b[7], Ax12Bus::checksum(b.data() + 2, 5));
}

}  // namespace
}  // namespace bluefoot::sim

namespace bluefoot::sim {
namespace {

TEST(Ax12Bus, RandomBytesNeverBreakIt) {
  Ax12Bus bus(servo());
  std::mt19937 gen(11);
  int64_t t = 0;
  for (int i = 0; i < 200000; ++i) {
    // Mostly noise, with 0xFF often enough to start many false packets.
    const uint8_t b = (gen() % 4 == 0) ? 0xFF : static_cast<uint8_t>(gen());
    t += 10000;
    bus.receive(b, t);
    bus.responses().clear();
  }
  const Ax12Counters& c = bus.counters();
  EXPECT_GT(c.discarded_bytes, 0);
  EXPECT_GT(c.bad_checksum, 0);
  // Noise may leave the parser inside a long false packet; as on the servo, a pause of more than
  // 100 ms resynchronises it, and the next packet is understood.
  const int64_t before = c.packets;
  feed(bus, {0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB}, t + 150000000);
  EXPECT_EQ(bus.counters().packets, before + 1);
  EXPECT_EQ(bus.responses().size(), 1u);
}

}  // namespace
}  // namespace bluefoot::sim
