// Encoders: sizes, LEN, capacity refusals, and the LEN bound of SYNC_WRITE.
#include "bluefoot/ax12/protocol.h"

#include <gtest/gtest.h>

#include "bluefoot/ax12/parser.h"

namespace bluefoot::ax12 {
namespace {

TEST(Ax12Protocol, ChecksumOfTheManualsReadExample) {
  const uint8_t body[] = {0x01, 0x04, 0x02, 0x2B, 0x01};
  EXPECT_EQ(checksum(body, sizeof body), 0xCC);
}

TEST(Ax12Protocol, EncodedPacketsParseBack) {
  uint8_t out[kMaxPacket];
  const uint8_t data[3] = {1, 2, 3};
  const size_t n = encode_write(7, kGoalPosition, data, 3, out, sizeof out);
  ASSERT_EQ(n, packet_size(4));
  Packet p{};
  ASSERT_EQ(parse_packet(out, n, &p), ParseError::kOk);
  EXPECT_EQ(p.id, 7);
  EXPECT_EQ(p.len, 6);
  EXPECT_EQ(p.code, static_cast<uint8_t>(Instruction::kWrite));
  ASSERT_EQ(p.n_params, 4u);
  EXPECT_EQ(p.params[0], kGoalPosition);
  EXPECT_EQ(p.params[3], 3);
  EXPECT_EQ(classify(p), PacketKind::kInstruction);
}

TEST(Ax12Protocol, RefusesWhatDoesNotFit) {
  uint8_t out[8];
  EXPECT_EQ(encode_read(1, 36, 2, out, 7), 0u);
  EXPECT_EQ(encode_read(1, 36, 2, out, 8), 8u);
  const uint8_t data[4] = {};
  EXPECT_EQ(encode_write(1, 30, data, 4, out, sizeof out), 0u);
  // SYNC_WRITE: LEN = (L + 1) N + 4 must stay <= 255: L = 2 allows 83 servos, not 84.
  uint8_t big[kMaxPacket + 8];
  uint8_t ids[84] = {};
  uint8_t goals[168] = {};
  EXPECT_EQ(encode_sync_write(30, 2, ids, goals, 83, big, sizeof big), packet_size(2 + 83 * 3));
  EXPECT_EQ(encode_sync_write(30, 2, ids, goals, 84, big, sizeof big), 0u);
  EXPECT_EQ(encode_sync_write(30, 0, ids, goals, 1, big, sizeof big), 0u);
}

TEST(Ax12Protocol, SixteenGoalsAreFiftySixBytes) {
  // thesis 2.3.1, docs/lower_brain.md "Bus timing budget": one SYNC_WRITE of 16 goal positions is
  // 56 bytes, 560 us.
  uint8_t ids[16];
  uint8_t goals[32] = {};
  for (int i = 0; i < 16; ++i) {
    ids[i] = static_cast<uint8_t>(i + 1);
  }
  uint8_t out[64];
  EXPECT_EQ(encode_sync_write(kGoalPosition, 2, ids, goals, 16, out, sizeof out), 56u);
  EXPECT_EQ(out[3], 52);
}

TEST(Ax12Protocol, NamesOfCodesAndBits) {
  EXPECT_STREQ(instruction_name(0x83), "SYNC_WRITE");
  EXPECT_EQ(instruction_name(0x07), nullptr);
  EXPECT_STREQ(error_bit_name(5), "overload");
  EXPECT_EQ(error_bit_name(7), nullptr);
}

}  // namespace
}  // namespace bluefoot::ax12
