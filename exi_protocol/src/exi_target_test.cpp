// On-target test of the EXI codec and stream decoder: the same source runs natively on the host and
// under QEMU on the Cortex-M4F (tm4c123) and Cortex-R4F (rm48) builds, and every reported integer
// must match the host run exactly (qemu.exi.vs_host). The golden vectors come in as byte arrays
// generated from golden/vectors.json at build time.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "bluefoot/exi/crc16.h"
#include "bluefoot/exi/packets.h"
#include "bluefoot/exi/stream_decoder.h"
#include "bluefoot/target_test/target_test.h"

namespace {

using namespace bluefoot::exi;
namespace tt = bluefoot::target_test;

struct GoldenVector {
  const char* name;
  const uint8_t* bytes;
  size_t size;
};
#include "golden_vectors.inc"

constexpr size_t kGoldenCount = sizeof kGolden / sizeof kGolden[0];

// Decodes a delivered frame into its struct, encodes it again and compares with the frame bytes.
struct RoundTrip {
  uint32_t frames = 0;
  uint32_t mismatches = 0;
  uint16_t crc_of_all = kCrcInit;  // CRC over every re-encoded frame: compared with the host
  static void on_frame(void* ctx, const Frame& f) {
    auto* self = static_cast<RoundTrip*>(ctx);
    uint8_t out[kMaxFrame];
    size_t n = 0;
    switch (static_cast<PacketType>(f.type_id)) {
#define BLUEFOOT_EXI_ROUND_TRIP(Name)        \
  case Name::kType: {                        \
    Name p{};                                \
    if (decode(f, &p)) {                     \
      n = encode(p, f.seq, out, sizeof out); \
    }                                        \
    break;                                   \
  }
      BLUEFOOT_EXI_PACKETS(BLUEFOOT_EXI_ROUND_TRIP)
#undef BLUEFOOT_EXI_ROUND_TRIP
      default:
        break;
    }
    const uint8_t* orig = f.payload - kHeaderSize;
    const size_t orig_len = f.payload_len + kHeaderSize + kCrcSize;
    if (n != orig_len || std::memcmp(out, orig, n) != 0) {
      ++self->mismatches;
    }
    self->crc_of_all = crc16_ccitt_false(out, n, self->crc_of_all);
    ++self->frames;
  }
};

void crc_check_value() {
  const uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  BF_EXPECT(crc16_ccitt_false(text, sizeof text) == kCrcCheckValue);
}

void golden_vectors_round_trip() {
  RoundTrip rt;
  StreamDecoder dec(&RoundTrip::on_frame, &rt);
  for (const GoldenVector& v : kGolden) {
    BF_EXPECT(dec.push(v.bytes, v.size) == 1);
  }
  BF_EXPECT(rt.frames == kGoldenCount);
  BF_EXPECT(rt.mismatches == 0);
  tt::report_int("golden_frames", static_cast<int32_t>(rt.frames));
  tt::report_int("golden_reencoded_crc", rt.crc_of_all);
}

// Spot values of two golden vectors, decoded on this chip.
void golden_fields() {
  for (const GoldenVector& v : kGolden) {
    const Frame f{v.bytes[3], v.bytes[4], v.bytes + kHeaderSize, v.size - kHeaderSize - kCrcSize};
    if (std::strcmp(v.name, "tm4c_rm48_standing") == 0) {
      Tm4cToRm48 p{};
      BF_EXPECT(decode(f, &p));
      BF_EXPECT(p.joint_position_100urad[2] == -15708);
      BF_EXPECT(p.status.battery_voltage_dV == 118);
      BF_EXPECT(p.status.network_info == 0x0702);
    }
    if (std::strcmp(v.name, "rm48_odroid_level") == 0) {
      Rm48ToOdroid p{};
      BF_EXPECT(decode(f, &p));
      BF_EXPECT_NEAR(p.orientation_rad[2], 1.5707964f, 0.0f);
      tt::report_value("odroid_yaw_rad", p.orientation_rad[2]);
      tt::report_value("odroid_foot1_z_m", p.foot_position_m[2]);
    }
  }
}

// A deterministic stream of golden frames, garbage (LCG) and one-bit-damaged copies: every intact
// frame is delivered, no damaged one, and the counters must equal the host's.
void damaged_stream() {
  RoundTrip rt;
  StreamDecoder dec(&RoundTrip::on_frame, &rt);
  uint32_t lcg = 12345;
  auto next = [&lcg]() {
    lcg = lcg * 1664525u + 1013904223u;
    return static_cast<uint8_t>(lcg >> 24);
  };
  uint32_t intact = 0;
  for (int round = 0; round < 40; ++round) {
    for (size_t i = 0; i < kGoldenCount; ++i) {
      const GoldenVector& v = kGolden[i];
      const size_t garbage = next() % 24;
      for (size_t k = 0; k < garbage; ++k) {
        dec.push(next());
      }
      const bool damage = next() % 4 == 0;
      const size_t bit = (static_cast<size_t>(next()) << 8 | next()) % (v.size * 8);
      for (size_t k = 0; k < v.size; ++k) {
        uint8_t b = v.bytes[k];
        if (damage && k == bit / 8) {
          b = static_cast<uint8_t>(b ^ (1u << (bit % 8)));
        }
        dec.push(b);
      }
      intact += damage ? 0 : 1;
    }
  }
  const DecoderCounters& c = dec.counters();
  BF_EXPECT(rt.frames == intact);
  BF_EXPECT(rt.mismatches == 0);
  tt::report_int("stream_delivered", static_cast<int32_t>(c.delivered));
  tt::report_int("stream_bad_header_crc", static_cast<int32_t>(c.bad_header_crc));
  tt::report_int("stream_bad_crc", static_cast<int32_t>(c.bad_crc));
  tt::report_int("stream_bad_length", static_cast<int32_t>(c.bad_length));
  tt::report_int("stream_unknown_type", static_cast<int32_t>(c.unknown_type));
  tt::report_int("stream_schema_mismatch", static_cast<int32_t>(c.schema_mismatch));
  tt::report_int("stream_version_mismatch", static_cast<int32_t>(c.version_mismatch));
  tt::report_int("stream_oversize", static_cast<int32_t>(c.oversize));
  tt::report_int("stream_seq_gaps", static_cast<int32_t>(c.seq_gaps));
  tt::report_int("stream_discarded_bytes", static_cast<int32_t>(c.discarded_bytes));
  tt::report_int("stream_reencoded_crc", rt.crc_of_all);
}

// Instruction counts on the chip (BENCH lines; read by `tools/bluefoot bench exi --chips` under
// QEMU -icount; not compared with the host): encode and the receive path per frame.
void bench() {
  const GoldenVector* fb = nullptr;
  for (const GoldenVector& v : kGolden) {
    if (std::strcmp(v.name, "tm4c_rm48_standing") == 0) {
      fb = &v;
    }
  }
  BF_EXPECT(fb != nullptr);
  if (fb == nullptr) {
    return;
  }
  const Frame f{fb->bytes[3], fb->bytes[4], fb->bytes + kHeaderSize,
                fb->size - kHeaderSize - kCrcSize};
  Tm4cToRm48 p{};
  BF_EXPECT(decode(f, &p));
  constexpr int kFrames = 100;
  uint8_t out[kMaxFrame];
  size_t bytes = 0;
  uint64_t t0 = tt::cycle_counter();
  for (int i = 0; i < kFrames; ++i) {
    bytes += encode(p, static_cast<uint8_t>(i), out, sizeof out);
  }
  uint64_t t1 = tt::cycle_counter();
  BF_EXPECT(bytes == kFrames * fb->size);
  tt::report_bench("encode_tm4c_rm48_x100", (t1 - t0) * tt::instructions_per_count());

  RoundTrip rt;
  StreamDecoder dec(&RoundTrip::on_frame, &rt);  // decode + re-encode per frame in the handler
  StreamDecoder plain;
  t0 = tt::cycle_counter();
  for (int i = 0; i < kFrames; ++i) {
    plain.push(fb->bytes, fb->size);
  }
  t1 = tt::cycle_counter();
  BF_EXPECT(plain.counters().delivered == kFrames);
  tt::report_bench("stream_decode_tm4c_rm48_x100", (t1 - t0) * tt::instructions_per_count());
  tt::report_bench("stream_decode_bytes", kFrames * fb->size);
  t0 = tt::cycle_counter();
  for (int i = 0; i < kFrames; ++i) {
    dec.push(fb->bytes, fb->size);
  }
  t1 = tt::cycle_counter();
  BF_EXPECT(rt.frames == kFrames && rt.mismatches == 0);
  tt::report_bench("stream_decode_typed_tm4c_rm48_x100", (t1 - t0) * tt::instructions_per_count());
}

}  // namespace

void bluefoot_target_test_run() {
  crc_check_value();
  golden_vectors_round_trip();
  golden_fields();
  damaged_stream();
  bench();
}
