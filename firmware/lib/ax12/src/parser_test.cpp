// check_reply(): the master's verdict on a status reply as its bytes arrive.
#include "bluefoot/ax12/parser.h"

#include <gtest/gtest.h>

#include <vector>

namespace bluefoot::ax12 {
namespace {

std::vector<uint8_t> status(uint8_t id, uint8_t err, std::vector<uint8_t> params) {
  uint8_t out[kMaxPacket];
  const size_t n = encode_status(id, err, params.data(), params.size(), out, sizeof out);
  return {out, out + n};
}

TEST(Ax12Reply, PendingUntilCompleteThenOk) {
  const auto b = status(3, 0, {0x00, 0x02});
  for (size_t n = 0; n < b.size(); ++n) {
    EXPECT_EQ(check_reply(b.data(), n, 3, 2).status, ReplyStatus::kPending) << n;
  }
  const Reply r = check_reply(b.data(), b.size(), 3, 2);
  ASSERT_EQ(r.status, ReplyStatus::kOk);
  EXPECT_EQ(r.params[1], 0x02);
  EXPECT_EQ(r.consumed, b.size());
}

TEST(Ax12Reply, NoiseBeforeTheHeaderIsSkippedAndCounted) {
  auto b = status(3, 0x20, {0x10, 0x01});
  b.insert(b.begin(), {0x00, 0x13, 0xFF});
  const Reply r = check_reply(b.data(), b.size(), 3, 2);
  ASSERT_EQ(r.status, ReplyStatus::kOk);
  EXPECT_EQ(r.error, 0x20);
  EXPECT_EQ(r.noise, 3u);
}

TEST(Ax12Reply, EachFaultHasItsVerdict) {
  auto bad = status(3, 0, {1, 2});
  bad.back() ^= 0x01;
  EXPECT_EQ(check_reply(bad.data(), bad.size(), 3, 2).status, ReplyStatus::kBadChecksum);
  const auto other = status(4, 0, {1, 2});
  EXPECT_EQ(check_reply(other.data(), other.size(), 3, 2).status, ReplyStatus::kWrongId);
  const auto longer = status(3, 0, {1, 2, 3});
  EXPECT_EQ(check_reply(longer.data(), longer.size(), 3, 2).status, ReplyStatus::kWrongLength);
  // An error reply without data (Instruction error) to a READ is the wrong length.
  const auto err = status(3, kErrInstruction, {});
  EXPECT_EQ(check_reply(err.data(), err.size(), 3, 2).status, ReplyStatus::kWrongLength);
  // Another id with another length waits for its checksum, then is the wrong id.
  const auto other_long = status(9, 0, {1, 2, 3, 4});
  EXPECT_EQ(check_reply(other_long.data(), 6, 3, 2).status, ReplyStatus::kPending);
  EXPECT_EQ(check_reply(other_long.data(), other_long.size(), 3, 2).status, ReplyStatus::kWrongId);
}

TEST(Ax12Reply, OnlyNoiseIsPendingWithEverythingCountedAsNoise) {
  const uint8_t junk[] = {0x12, 0x34, 0x56};
  const Reply r = check_reply(junk, sizeof junk, 1, 2);
  EXPECT_EQ(r.status, ReplyStatus::kPending);
  EXPECT_EQ(r.noise, 3u);
  const uint8_t tail[] = {0x12, 0xFF, 0xFF};
  EXPECT_EQ(check_reply(tail, sizeof tail, 1, 2).noise, 1u);
}

}  // namespace
}  // namespace bluefoot::ax12
