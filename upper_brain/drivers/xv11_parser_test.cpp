// The XV-11 parser against the emulator's turns and against damaged streams.
#include "drivers/xv11_parser.h"

#include <gtest/gtest.h>

#include <vector>

#include "lidar_wire/xv11_emulator.h"

namespace bluefoot::upper {
namespace {

using lidar_wire::kXv11PacketBytes;
using lidar_wire::Xv11Reading;

std::vector<uint8_t> turn_bytes(double rpm, const std::vector<float>& ranges_m) {
  Xv11Reading r[360];
  lidar_wire::xv11_readings_from_ranges(ranges_m.data(), ranges_m.size(), {}, r);
  std::vector<uint8_t> b(90 * kXv11PacketBytes);
  lidar_wire::xv11_turn(r, rpm, b.data());
  return b;
}

int push_all(Xv11Parser& p, const std::vector<uint8_t>& b, std::vector<Xv11Turn>* turns) {
  int n = 0;
  for (uint8_t c : b) {
    if (p.push(c)) {
      turns->push_back(p.turn());
      ++n;
    }
  }
  return n;
}

TEST(Xv11Parser, ChecksumMatchesTheIndependentEncoder) {
  uint8_t b[20];
  for (int i = 0; i < 20; ++i)
    b[i] = static_cast<uint8_t>(37 * i + 11);
  EXPECT_EQ(Xv11Parser::checksum(b), lidar_wire::xv11_checksum(b));
}

TEST(Xv11Parser, TurnsWithFlags) {
  std::vector<float> r(360);
  for (size_t i = 0; i < 360; ++i)
    r[i] = 0.5f + 0.01f * static_cast<float>(i % 100);
  r[10] = 0.0f;  // no return -> invalid
  r[20] = 3.8f;  // far -> weak
  Xv11Parser p;
  std::vector<Xv11Turn> turns;
  const auto b = turn_bytes(300.0, r);
  push_all(p, b, &turns);
  push_all(p, b, &turns);
  ASSERT_EQ(turns.size(), 1u);  // the second turn completes when a third one starts
  const Xv11Turn& t = turns[0];
  EXPECT_EQ(t.packets, 90);
  EXPECT_NEAR(t.rpm, 300.0, 1e-9);
  EXPECT_EQ(t.distance_mm[0], 500);
  EXPECT_EQ(t.flag[0], Xv11Flag::kValid);
  EXPECT_EQ(t.flag[10], Xv11Flag::kInvalid);
  EXPECT_EQ(t.distance_mm[10], 0);
  EXPECT_EQ(t.flag[20], Xv11Flag::kWeak);
  EXPECT_EQ(t.distance_mm[20], 3800);
  EXPECT_EQ(p.counters().bad_checksum, 0u);
}

TEST(Xv11Parser, SpeedOutsideRangeMarksReadings) {
  std::vector<float> r(360, 1.0f);
  Xv11Parser p;
  std::vector<Xv11Turn> turns;
  push_all(p, turn_bytes(120.0, r), &turns);
  push_all(p, turn_bytes(300.0, r), &turns);
  ASSERT_EQ(turns.size(), 1u);
  EXPECT_EQ(turns[0].flag[5], Xv11Flag::kSpeedRange);
  EXPECT_EQ(turns[0].distance_mm[5], 0);
  EXPECT_EQ(p.counters().speed_out_of_range, 90u);
}

TEST(Xv11Parser, LostPacketsLeaveReadingsMissing) {
  std::vector<float> r(360, 1.0f);
  auto b = turn_bytes(300.0, r);
  b.erase(b.begin() + 22 * 7, b.begin() + 22 * 8);  // packet 7 (readings 28..31) lost
  Xv11Parser p;
  std::vector<Xv11Turn> turns;
  push_all(p, b, &turns);
  push_all(p, turn_bytes(300.0, r), &turns);
  ASSERT_EQ(turns.size(), 1u);
  EXPECT_EQ(turns[0].packets, 89);
  EXPECT_EQ(turns[0].flag[29], Xv11Flag::kMissing);
  EXPECT_EQ(turns[0].flag[32], Xv11Flag::kValid);
}

TEST(Xv11Parser, EveryTruncationAndBitFlipCostsOnlyTheDamagedPacket) {
  std::vector<float> r(360, 1.5f);
  const auto turn = turn_bytes(250.0, r);
  const std::vector<uint8_t> a(turn.begin(), turn.begin() + 22);
  const std::vector<uint8_t> rest(turn.begin() + 22, turn.begin() + 66);  // 2 packets
  for (size_t k = 0; k < 22; ++k) {
    Xv11Parser p;
    std::vector<uint8_t> s(a.begin(), a.begin() + static_cast<long>(k));
    s.insert(s.end(), rest.begin(), rest.end());
    std::vector<Xv11Turn> t;
    push_all(p, s, &t);
    EXPECT_EQ(p.counters().packets, 2u) << "cut at " << k;
  }
  for (size_t bit = 0; bit < 22 * 8; ++bit) {
    Xv11Parser p;
    std::vector<uint8_t> s = a;
    s[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    s.insert(s.end(), rest.begin(), rest.end());
    std::vector<Xv11Turn> t;
    push_all(p, s, &t);
    EXPECT_EQ(p.counters().packets, 2u) << "bit " << bit;
  }
}

}  // namespace
}  // namespace bluefoot::upper
