// The stream decoder against damaged, truncated, over-long, foreign and interleaved input.
#include "bluefoot/exi/stream_decoder.h"

#include <gtest/gtest.h>

#include <cstring>

#include "random_packets_test.h"

namespace bluefoot::exi {
namespace {

using testing::Bytes;
using testing::Collector;

struct Rig {
  Collector got;
  StreamDecoder dec{&Collector::on_frame, &got};
  size_t pushed = 0;
  size_t feed(const Bytes& b) {
    pushed += b.size();
    return dec.push(b.data(), b.size());
  }
  // Every byte pushed is in a delivered frame, was discarded, or waits in the buffer.
  void expect_accounting() const {
    size_t delivered_bytes = 0;
    for (const Bytes& f : got.frames) {
      delivered_bytes += f.size();
    }
    EXPECT_EQ(delivered_bytes + dec.counters().discarded_bytes + dec.buffered(), pushed);
  }
};

uint32_t rejections(const DecoderCounters& c) {
  return c.bad_header_crc + c.version_mismatch + c.oversize + c.unknown_type + c.schema_mismatch +
         c.bad_length + c.bad_crc + c.bad_value;
}

const TypeInfo& type_named(const char* name) {
  for (size_t i = 0; i < kTypeCount; ++i) {
    if (std::strcmp(type_at(i).name, name) == 0) {
      return type_at(i);
    }
  }
  return type_at(0);
}

TEST(StreamDecoder, DeliversBackToBackFramesOfEveryType) {
  std::mt19937 rng(1);
  Rig r;
  std::vector<Bytes> sent;
  for (int k = 0; k < 50; ++k) {
    for (size_t i = 0; i < kTypeCount; ++i) {
      sent.push_back(testing::random_frame(type_at(i), static_cast<uint8_t>(sent.size()), rng));
      r.feed(sent.back());
    }
  }
  EXPECT_EQ(r.got.frames, sent);
  EXPECT_EQ(r.dec.counters().delivered, sent.size());
  EXPECT_EQ(rejections(r.dec.counters()), 0u);
  EXPECT_EQ(r.dec.counters().seq_gaps, 0u);
  EXPECT_EQ(r.dec.counters().discarded_bytes, 0u);
  EXPECT_EQ(r.dec.buffered(), 0u);
}

TEST(StreamDecoder, EverySingleBitFlipIsRejectedAndTheNextFrameSurvives) {
  std::mt19937 rng(2);
  for (size_t i = 0; i < kTypeCount; ++i) {
    const Bytes good = testing::random_frame(type_at(i), 10, rng);
    const Bytes next = testing::random_frame(type_at((i + 1) % kTypeCount), 11, rng);
    for (size_t bit = 0; bit < good.size() * 8; ++bit) {
      Bytes bad = good;
      bad[bit / 8] = static_cast<uint8_t>(bad[bit / 8] ^ (1u << (bit % 8)));
      Rig r;
      r.feed(bad);
      r.feed(next);
      ASSERT_EQ(r.got.frames.size(), 1u) << type_at(i).name << " bit " << bit;
      EXPECT_EQ(r.got.frames[0], next);
      // A flip in the sync bytes makes the frame invisible (garbage); any other is counted.
      if (bit >= 16) {
        EXPECT_EQ(rejections(r.dec.counters()), 1u) << type_at(i).name << " bit " << bit;
      }
      r.expect_accounting();
    }
  }
}

TEST(StreamDecoder, RandomGarbageBetweenFramesLosesNothingAndInventsNothing) {
  // 10^6 bytes: valid frames, random garbage between them, and some frames overwritten in place.
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> byte(0, 255);
  Rig r;
  std::vector<Bytes> expected;
  size_t overwritten = 0;
  uint8_t seq = 0;
  while (r.pushed < 1000000) {
    Bytes garbage(std::uniform_int_distribution<size_t>(0, 60)(rng));
    for (uint8_t& g : garbage) {
      g = static_cast<uint8_t>(byte(rng));
    }
    if (rng() % 8 == 0 && !garbage.empty()) {
      garbage[0] = kSync0;  // false sync starts
      if (garbage.size() > 1) {
        garbage[1] = kSync1;
      }
    }
    r.feed(garbage);
    Bytes f = testing::random_frame(type_at(rng() % kTypeCount), seq++, rng);
    if (rng() % 10 == 0) {
      const size_t at = rng() % f.size();  // overwrite a run of bytes with garbage
      const size_t len = 1 + rng() % 8;
      bool changed = false;
      for (size_t k = at; k < std::min(f.size(), at + len); ++k) {
        const uint8_t g = static_cast<uint8_t>(byte(rng));
        changed = changed || g != f[k];
        f[k] = g;
      }
      overwritten += changed ? 1 : 0;
      if (!changed) {
        expected.push_back(f);
      }
    } else {
      expected.push_back(f);
    }
    r.feed(f);
  }
  ASSERT_EQ(r.got.frames.size(), expected.size());
  EXPECT_EQ(r.got.frames, expected);
  EXPECT_GT(overwritten, 100u);
  EXPECT_GT(rejections(r.dec.counters()), 0u);
  EXPECT_EQ(r.dec.counters().seq_gaps, overwritten);  // every lost frame shows as a gap
  r.expect_accounting();
}

TEST(StreamDecoder, TruncatedFrameIsDroppedAndTheNextDelivered) {
  std::mt19937 rng(4);
  const Bytes a = testing::random_frame(type_named("Rm48ToOdroid"), 1, rng);
  const Bytes b = testing::random_frame(type_named("Tm4cToRm48"), 2, rng);
  const Bytes c = testing::random_frame(type_named("Rm48ToTm4c"), 3, rng);
  for (size_t cut = 1; cut < a.size(); ++cut) {
    Rig r;
    r.feed(Bytes(a.begin(), a.begin() + static_cast<long>(cut)));
    r.feed(b);
    r.feed(c);
    const std::vector<Bytes> want = {b, c};
    ASSERT_EQ(r.got.frames, want) << "cut at " << cut;
    EXPECT_EQ(r.dec.counters().seq_gaps, 0u);
    r.expect_accounting();
  }
}

TEST(StreamDecoder, TruncatedAtEndOfStreamIsNeverDelivered) {
  std::mt19937 rng(5);
  const Bytes a = testing::random_frame(type_at(0), 1, rng);
  Rig r;
  r.feed(Bytes(a.begin(), a.end() - 1));
  EXPECT_TRUE(r.got.frames.empty());
  EXPECT_EQ(r.dec.buffered(), a.size() - 1);
  r.dec.reset();
  EXPECT_EQ(r.dec.buffered(), 0u);
}

TEST(StreamDecoder, LongTextFrameCutShortReleasesTheFramesItSwallowed) {
  // A script frame whose header promises 207 payload bytes but stops after 3: the short frames
  // behind it are held until the promised length is reached, then found again in the buffer.
  std::mt19937 rng(6);
  GsToTm4c s{};
  s.script_len = 200;
  Bytes big(kMaxFrame);
  ASSERT_EQ(encode(s, 0, big.data(), big.size()), kMaxFrame);
  Rig r;
  r.feed(Bytes(big.begin(), big.begin() + kHeaderSize + 3));
  std::vector<Bytes> sent;
  size_t delivered_in_one_push = 0;
  for (uint8_t k = 1; k <= 6; ++k) {
    sent.push_back(testing::random_frame(type_named("Rm48ToTm4c"), k, rng));
    for (uint8_t byte : sent.back()) {
      delivered_in_one_push = std::max(delivered_in_one_push, r.dec.push(byte));
      ++r.pushed;
    }
  }
  EXPECT_EQ(r.got.frames, sent);
  EXPECT_EQ(r.dec.counters().bad_crc, 1u);
  EXPECT_GT(delivered_in_one_push, 1u);  // several frames released by one byte
  r.expect_accounting();
}

TEST(StreamDecoder, OverlongPayloadsAreRejectedNotTruncated) {
  std::mt19937 rng(7);
  const TypeInfo& t = type_named("Tm4cToRm48");
  const Bytes next = testing::random_frame(t, 9, rng);
  Bytes payload = testing::random_payload(t, rng);
  payload.push_back(0x55);  // one byte longer than the type allows
  {
    Rig r;
    r.feed(testing::make_frame(t.id, 8, payload));
    r.feed(next);
    EXPECT_EQ(r.dec.counters().bad_length, 1u);
    ASSERT_EQ(r.got.frames.size(), 1u);
    EXPECT_EQ(r.got.frames[0], next);
    r.expect_accounting();
  }
  {
    // A header declaring more payload than the decoder's buffer holds.
    Rig r;
    Bytes huge(250, 0x11);
    r.feed(testing::make_frame(type_named("GsToTm4c").id, 8, huge));
    r.feed(next);
    EXPECT_EQ(r.dec.counters().oversize, 1u);
    ASSERT_EQ(r.got.frames.size(), 1u);
    EXPECT_EQ(r.got.frames[0], next);
    r.expect_accounting();
  }
  {
    // Text one byte over its maximum (payload 208 > 207).
    Rig r;
    r.feed(testing::make_frame(type_named("GsToTm4c").id, 8, Bytes(kMaxPayload + 1, 'a')));
    EXPECT_EQ(r.dec.counters().oversize, 1u);
    EXPECT_TRUE(r.got.frames.empty());
  }
  {
    // Too short for its type.
    Rig r;
    r.feed(testing::make_frame(t.id, 8, Bytes(38, 0)));
    r.feed(next);
    EXPECT_EQ(r.dec.counters().bad_length, 1u);
    EXPECT_EQ(r.got.frames.size(), 1u);
  }
}

TEST(StreamDecoder, ForeignFramesAreCountedByKind) {
  std::mt19937 rng(8);
  const TypeInfo& t = type_named("Rm48ToOdroid");
  const Bytes payload = testing::random_payload(t, rng);
  const Bytes next = testing::random_frame(t, 2, rng);
  struct Case {
    Bytes frame;
    uint32_t DecoderCounters::*counter;
  };
  Bytes nan_payload = payload;
  wire::put_u32(&nan_payload[7 + 4], 0x7F800000u);  // +inf in orientation_rad[1]
  Bytes bad_crc = testing::make_frame(t.id, 1, payload);
  bad_crc.back() = static_cast<uint8_t>(bad_crc.back() ^ 0x80u);
  const Case cases[] = {
      {testing::make_frame(t.id, 1, payload, kProtocolVersion + 1),
       &DecoderCounters::version_mismatch},
      {testing::make_frame(0x7E, 1, payload), &DecoderCounters::unknown_type},
      {testing::make_frame(t.id, 1, payload, kProtocolVersion, t.schema_hash ^ 0x0100),
       &DecoderCounters::schema_mismatch},
      {testing::make_frame(t.id, 1, nan_payload), &DecoderCounters::bad_value},
      {bad_crc, &DecoderCounters::bad_crc},
  };
  for (const Case& c : cases) {
    Rig r;
    r.feed(c.frame);
    r.feed(next);
    EXPECT_EQ(r.dec.counters().*c.counter, 1u);
    EXPECT_EQ(rejections(r.dec.counters()), 1u);
    ASSERT_EQ(r.got.frames.size(), 1u);
    EXPECT_EQ(r.got.frames[0], next);
    r.expect_accounting();
  }
}

TEST(StreamDecoder, CountsSequenceGapsAcrossTheWrap) {
  std::mt19937 rng(9);
  const TypeInfo& t = type_named("Rm48ToTm4c");
  Rig r;
  for (int s : {250, 251, 254, 255, 0, 1, 5}) {  // missing: 252 253, 2 3 4
    r.feed(testing::random_frame(t, static_cast<uint8_t>(s), rng));
  }
  EXPECT_EQ(r.dec.counters().seq_gaps, 5u);
  EXPECT_EQ(r.dec.counters().seq_resets, 0u);
  r.feed(testing::random_frame(t, 5, rng));  // duplicate
  r.feed(testing::random_frame(t, 2, rng));  // backwards
  EXPECT_EQ(r.dec.counters().seq_resets, 2u);
  EXPECT_EQ(r.dec.counters().seq_gaps, 5u);
  EXPECT_EQ(r.dec.counters().delivered, 9u);
  r.dec.reset();  // a reset forgets the history: the next frame starts afresh
  r.feed(testing::random_frame(t, 100, rng));
  EXPECT_EQ(r.dec.counters().seq_gaps, 5u);
}

TEST(StreamDecoder, SyncBytesInsidePayloadsDoNotConfuseIt) {
  Tm4cToRm48 p{};
  for (int i = 0; i < 16; ++i) {
    p.joint_position_100urad[i] = static_cast<int16_t>(0xF0B1);  // "B1 F0" repeated
  }
  Bytes f(kMaxFrame);
  f.resize(encode(p, 3, f.data(), f.size()));
  Rig r;
  r.feed(Bytes{kSync0, kSync1, kSync0});
  r.feed(f);
  r.feed(f);
  EXPECT_EQ(r.got.frames.size(), 2u);
  r.expect_accounting();
}

}  // namespace
}  // namespace bluefoot::exi
