// Typed encode/decode of every packet type: random round trips (seeded), byte layout spot checks
// against docs/protocol.md, and the refusals of encode() and decode().
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "bluefoot/exi/packets.h"
#include "random_packets_test.h"

namespace bluefoot::exi {
namespace {

using testing::Bytes;

TEST(Codec, EveryTypeRoundTripsRandomPayloads) {
  std::mt19937 rng(20261213);
  for (size_t i = 0; i < kTypeCount; ++i) {
    const TypeInfo& t = type_at(i);
    for (int k = 0; k < 2000; ++k) {
      const Bytes f = testing::random_frame(t, static_cast<uint8_t>(k), rng);
      const Bytes again = testing::reencode(testing::view(f));
      ASSERT_EQ(again, f) << t.name << " sample " << k;
    }
  }
}

TEST(Codec, StructSurvivesEncodeDecode) {
  Rm48ToOdroid p{};
  p.status.master_toggles = 2;
  p.status.network_info = 0x0103;
  for (int i = 0; i < 12; ++i) {
    p.foot_position_m[i] = 0.01f * static_cast<float>(i) - 0.05f;
  }
  p.orientation_rad[2] = -3.1f;
  uint8_t buf[kMaxFrame];
  const size_t n = encode(p, 42, buf, sizeof buf);
  ASSERT_EQ(n, kHeaderSize + Rm48ToOdroid::kMaxPayload + kCrcSize);
  Rm48ToOdroid q{};
  ASSERT_TRUE(decode(Frame{buf[3], buf[4], buf + kHeaderSize, n - kHeaderSize - kCrcSize}, &q));
  EXPECT_EQ(q, p);
  EXPECT_EQ(buf[4], 42);
}

// Offsets as docs/protocol.md tabulates them, checked byte by byte.
TEST(Codec, Tm4cToRm48LayoutMatchesTheByteTable) {
  Tm4cToRm48 p{};
  p.status.master_toggles = 0x11;
  p.status.power_toggles = 0x22;
  p.status.battery_voltage_dV = 121;
  p.status.power_faults = 0x44;
  p.status.feedback_toggles = 0x05;
  p.status.network_info = 0x0302;
  p.joint_position_100urad[0] = -2;
  p.joint_position_100urad[15] = 15708;  // pi/2 rad
  uint8_t b[64];
  ASSERT_EQ(encode(p, 7, b, sizeof b), 51u);
  EXPECT_EQ(b[0], 0xB1);
  EXPECT_EQ(b[1], 0xF0);
  EXPECT_EQ(b[2], 1);   // version
  EXPECT_EQ(b[3], 3);   // type id
  EXPECT_EQ(b[4], 7);   // seq
  EXPECT_EQ(b[5], 39);  // payload length
  const uint8_t* q = b + 10;
  EXPECT_EQ(q[0], 0x11);
  EXPECT_EQ(q[1], 0x22);
  EXPECT_EQ(q[2], 121);
  EXPECT_EQ(q[3], 0x44);
  EXPECT_EQ(q[4], 0x05);
  EXPECT_EQ(q[5], 0x02);  // network_info, little-endian
  EXPECT_EQ(q[6], 0x03);
  EXPECT_EQ(q[7], 0xFE);  // joint 0 = -2
  EXPECT_EQ(q[8], 0xFF);
  EXPECT_EQ(q[7 + 30], 15708 & 0xFF);
  EXPECT_EQ(q[7 + 31], 15708 >> 8);
}

TEST(Codec, FloatsAreLittleEndianBinary32) {
  OdroidToRm48 p{};
  p.forward_velocity_mps = 1.0f;  // 0x3F800000
  p.turning_rate_radps = -2.0f;   // 0xC0000000
  uint8_t b[kMaxFrame];
  ASSERT_GT(encode(p, 0, b, sizeof b), 0u);
  const uint8_t expect[] = {0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x00, 0xC0};
  EXPECT_EQ(std::memcmp(b + 10 + 7, expect, sizeof expect), 0);
}

TEST(Codec, TextPacketHasVariableLength) {
  GsToTm4c p{};
  const char text[] = "walk(0.06, 0.0)";
  p.script_len = sizeof text - 1;
  std::memcpy(p.script, text, p.script_len);
  uint8_t b[kMaxFrame];
  const size_t n = encode(p, 1, b, sizeof b);
  ASSERT_EQ(n, kHeaderSize + 7 + p.script_len + kCrcSize);
  GsToTm4c q{};
  ASSERT_TRUE(decode(Frame{b[3], b[4], b + kHeaderSize, n - kHeaderSize - kCrcSize}, &q));
  EXPECT_EQ(q, p);
  EXPECT_EQ(std::memcmp(q.script, text, p.script_len), 0);

  p.script_len = 200;  // the documented maximum fits
  EXPECT_EQ(encode(p, 1, b, sizeof b), kMaxFrame);
}

TEST(Codec, EncodeRefusesWhatCannotBeSent) {
  uint8_t b[kMaxFrame];
  Tm4cToGs g{};
  EXPECT_EQ(encode(g, 0, b, 50), 0u);  // needs 51
  EXPECT_EQ(encode(g, 0, nullptr, sizeof b), 0u);
  EXPECT_EQ(encode(g, 0, b, 51), 51u);

  GsToTm4c s{};
  s.script_len = 201;  // over the maximum: refused, not truncated
  EXPECT_EQ(encode(s, 0, b, sizeof b), 0u);

  Rm48ToOdroid r{};
  r.angular_rate_radps[1] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(encode(r, 0, b, sizeof b), 0u);
  r.angular_rate_radps[1] = 0.0f;
  r.trunk_position_m[0] = std::numeric_limits<float>::infinity();
  EXPECT_EQ(encode(r, 0, b, sizeof b), 0u);
  OdroidToRm48 o{};
  o.turning_rate_radps = -std::numeric_limits<float>::infinity();
  EXPECT_EQ(encode(o, 0, b, sizeof b), 0u);
}

TEST(Codec, DecodeRefusesWrongTypeLengthOrNaN) {
  uint8_t b[kMaxFrame];
  Tm4cToRm48 p{};
  const size_t n = encode(p, 0, b, sizeof b);
  const Frame f{b[3], b[4], b + kHeaderSize, n - kHeaderSize - kCrcSize};
  Rm48ToTm4c other{};
  EXPECT_FALSE(decode(f, &other));  // same size, other type
  Tm4cToRm48 same{};
  EXPECT_TRUE(decode(f, &same));
  EXPECT_FALSE(decode(Frame{f.type_id, f.seq, f.payload, f.payload_len - 1}, &same));
  EXPECT_FALSE(decode(f, static_cast<Tm4cToRm48*>(nullptr)));

  OdroidToRm48 o{};
  const size_t m = encode(o, 0, b, sizeof b);
  wire::put_u32(b + kHeaderSize + 7, 0x7FC00000u);  // NaN in forward_velocity_mps
  EXPECT_FALSE(decode(Frame{b[3], b[4], b + kHeaderSize, m - kHeaderSize - kCrcSize}, &o));
}

TEST(Codec, TypeTableMatchesStructs) {
  EXPECT_EQ(kTypeCount, 7u);
  EXPECT_EQ(find_type(0), nullptr);
  EXPECT_EQ(find_type(200), nullptr);
  size_t max_payload = 0;
  for (size_t i = 0; i < kTypeCount; ++i) {
    const TypeInfo& t = type_at(i);
    EXPECT_EQ(find_type(t.id), &t);
    EXPECT_GE(t.min_payload, kStatusSize) << t.name;  // every packet carries the status vector
    EXPECT_EQ(t.fields[0].offset, 0) << t.name;
    max_payload = std::max<size_t>(max_payload, t.max_payload);
    for (size_t j = i + 1; j < kTypeCount; ++j) {
      EXPECT_NE(t.schema_hash, type_at(j).schema_hash);
    }
  }
  EXPECT_EQ(max_payload, kMaxPayload);
  EXPECT_EQ(kMaxFrame, kHeaderSize + kMaxPayload + kCrcSize);
  EXPECT_EQ(sizeof(StatusVector::network_info), 2u);
}

}  // namespace
}  // namespace bluefoot::exi
