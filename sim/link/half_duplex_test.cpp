#include "link/half_duplex.h"

#include <gtest/gtest.h>

namespace bluefoot::sim {
namespace {

constexpr double kByteNs = 10000.0;  // 1 Mbps, 10 bits per frame
constexpr int64_t kBitNs = 1000;

TEST(HalfDuplexWire, APinHeldInTransmitForTheWholeFrameDeliversTheByte) {
  HalfDuplexWire w(kByteNs);
  EXPECT_FALSE(w.direction_at(0));  // power-up: receive
  w.set_direction(0, true);
  w.set_direction(20000, false);  // exactly at the second frame's end: still whole
  uint8_t a = 0x5A, b = 0xC3;
  EXPECT_EQ(w.master_to_devices(0, a), WireFate::kDelivered);
  EXPECT_EQ(w.master_to_devices(10000, b), WireFate::kDelivered);
  EXPECT_EQ(a, 0x5A);
  EXPECT_EQ(b, 0xC3);
  uint8_t c = 0x11;
  EXPECT_EQ(w.master_to_devices(20000, c), WireFate::kBlocked);  // the buffer is off
  EXPECT_EQ(w.to_devices().blocked, 1);
  EXPECT_EQ(w.to_devices().truncated, 0);
}

TEST(HalfDuplexWire, ReleasingMidFrameReadsTheRestOfTheBitsAsIdle) {
  HalfDuplexWire w(kByteNs);
  w.set_direction(0, true);
  // Start bit [0, 1) us, data bit i at [(1 + i), (2 + i)) us: released at 5 us, so bits 0..3
  // (centres 1.5..4.5 us) were driven and bits 4..7 read as the pull-up's 1.
  w.set_direction(5 * kBitNs, false);
  uint8_t v = 0xD0;  // the READ's checksum in the exchange test
  EXPECT_EQ(w.master_to_devices(0, v), WireFate::kTruncated);
  EXPECT_EQ(v, 0xF0);
  // Released during the stop bit only: the value survives but the frame still counts as cut.
  HalfDuplexWire s(kByteNs);
  s.set_direction(0, true);
  s.set_direction(9500, false);
  uint8_t u = 0x00;
  EXPECT_EQ(s.master_to_devices(0, u), WireFate::kTruncated);
  EXPECT_EQ(u, 0x00);
  EXPECT_EQ(w.to_devices().truncated + s.to_devices().truncated, 2);
}

TEST(HalfDuplexWire, TheMasterHearsServosOnlyWhileItsPinIsInReceive) {
  HalfDuplexWire w(kByteNs);
  w.set_direction(0, true);
  w.set_direction(100000, false);
  w.set_direction(200000, true);
  EXPECT_EQ(w.device_to_master(50000), WireFate::kBlocked);     // in transmit: RX disabled
  EXPECT_EQ(w.device_to_master(95000), WireFate::kBlocked);     // turned around mid-frame
  EXPECT_EQ(w.device_to_master(100000), WireFate::kDelivered);  // from the turn-around on
  EXPECT_EQ(w.device_to_master(190000), WireFate::kDelivered);  // ends as the pin goes TX
  EXPECT_EQ(w.device_to_master(195000), WireFate::kBlocked);
  EXPECT_EQ(w.to_master().blocked, 3);
  EXPECT_EQ(w.to_master().collisions, 0);
}

TEST(HalfDuplexWire, BothDriversAtOnceAreCountedAsCollisions) {
  HalfDuplexWire w(kByteNs);
  w.set_direction(0, true);
  w.note_device_byte(15000);  // a servo answering while the TM4C still sends
  w.note_master_byte(10000);
  w.note_master_byte(20000);
  uint8_t a = 1, b = 2, c = 3;
  EXPECT_EQ(w.master_to_devices(0, a), WireFate::kDelivered);
  EXPECT_EQ(w.master_to_devices(10000, b), WireFate::kCollision);
  EXPECT_EQ(w.master_to_devices(20000, c), WireFate::kCollision);
  EXPECT_EQ(w.device_to_master(15000), WireFate::kCollision);
  EXPECT_EQ(w.to_devices().collisions, 2);
  EXPECT_EQ(w.to_master().collisions, 1);
  // A TM4C byte that the buffer never drove (pin in receive) cannot collide.
  HalfDuplexWire r(kByteNs);
  r.note_master_byte(0);
  EXPECT_EQ(r.device_to_master(5000), WireFate::kDelivered);
}

TEST(HalfDuplexWire, ForgettingHistoryKeepsThePinValue) {
  HalfDuplexWire w(kByteNs);
  w.set_direction(0, true);
  w.set_direction(10, false);
  w.set_direction(10, true);  // same instant: the last write wins
  w.set_direction(50, true);  // no change
  w.forget_before(1000000);
  EXPECT_TRUE(w.direction_at(2000000));
  w.set_direction(3000000, false);
  EXPECT_TRUE(w.direction_at(2999999));
  EXPECT_FALSE(w.direction_at(3000000));
}

}  // namespace
}  // namespace bluefoot::sim
