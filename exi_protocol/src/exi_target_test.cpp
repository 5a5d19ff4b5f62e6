// On-target test of the EXI codec and stream decoder: the same source runs natively on the host and
// under QEMU on the Cortex-M4F (tm4c123) and Cortex-R4F (rm48) builds, and every reported integer
// must match the host run exactly, every reported float within float32 tolerance
// (qemu.exi.vs_host). The golden vectors come in as byte arrays generated from golden/vectors.json
// at build time (bluefoot_exi_golden).
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "bluefoot/exi/crc16.h"
#include "bluefoot/exi/golden_vectors.h"
#include "bluefoot/exi/packets.h"
#include "bluefoot/exi/stream_decoder.h"
#include "bluefoot/target_test/target_test.h"

namespace {

using namespace bluefoot::exi;
namespace tt = bluefoot::target_test;

// Sum of every float32 field of a decoded packet: compared host vs target (qemu.exi.vs_host), so
// the chips' float decoding is checked value by value, not only by re-encoded bytes.
template <size_t N>
float sum_of_floats(const float (&values)[N]) {
  float sum = 0.0f;
  for (float v : values) {
    sum += v;
  }
  return sum;
}
float sum_of_floats(const Rm48ToOdroid& p) {
  return sum_of_floats(p.orientation_rad) + sum_of_floats(p.angular_rate_radps) +
         sum_of_floats(p.trunk_position_m) + sum_of_floats(p.foot_position_m);
}
float sum_of_floats(const OdroidToRm48& p) {
  return p.forward_velocity_mps + p.turning_rate_radps + sum_of_floats(p.trunk_pose_rad) +
         sum_of_floats(p.foothold_m) + sum_of_floats(p.trunk_position_m);
}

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

// The golden vector of that name, or nullptr.
const GoldenVector* golden(const char* name) {
  for (size_t i = 0; i < kGoldenVectorCount; ++i) {
    if (std::strcmp(kGoldenVectors[i].name, name) == 0) {
      return &kGoldenVectors[i];
    }
  }
  return nullptr;
}

// The frame of a golden vector as the StreamDecoder would deliver it.
Frame golden_frame(const GoldenVector& v) {
  return Frame{v.bytes[3], v.bytes[4], v.bytes + kHeaderSize, v.size - kHeaderSize - kCrcSize};
}

void crc_check_value() {
  const uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  BF_EXPECT(crc16_ccitt_false(text, sizeof text) == kCrcCheckValue);
}

void golden_vectors_round_trip() {
  RoundTrip rt;
  StreamDecoder dec(&RoundTrip::on_frame, &rt);
  for (size_t i = 0; i < kGoldenVectorCount; ++i) {
    BF_EXPECT(dec.push(kGoldenVectors[i].bytes, kGoldenVectors[i].size) == 1);
  }
  BF_EXPECT(rt.frames == kGoldenVectorCount);
  BF_EXPECT(rt.mismatches == 0);
  tt::report_int("golden_frames", static_cast<int32_t>(rt.frames));
  tt::report_int("golden_reencoded_crc", rt.crc_of_all);
}

// Spot values of two golden vectors, decoded on this chip.
void golden_fields() {
  const GoldenVector* standing = golden("tm4c_rm48_standing");
  const GoldenVector* level = golden("rm48_odroid_level");
  BF_EXPECT(standing != nullptr && level != nullptr);
  if (standing == nullptr || level == nullptr) {
    return;
  }
  Tm4cToRm48 joints{};
  BF_EXPECT(decode(golden_frame(*standing), &joints));
  BF_EXPECT(joints.joint_position_100urad[2] == -15708);
  BF_EXPECT(joints.status.battery_voltage_dV == 118);
  BF_EXPECT(joints.status.network_info == 0x0702);
  Rm48ToOdroid state{};
  BF_EXPECT(decode(golden_frame(*level), &state));
  BF_EXPECT_NEAR(state.orientation_rad[2], 1.5707964f, 0.0f);
  tt::report_value("odroid_yaw_rad", state.orientation_rad[2]);
  tt::report_value("odroid_foot1_z_m", state.foot_position_m[2]);
}

// The float32 fields of every float-carrying golden vector, decoded on this chip and summed per
// vector (named as in vectors.json), so one huge value cannot hide the others of other vectors.
void golden_float_sums() {
  int state_vectors = 0;    // Rm48ToOdroid
  int command_vectors = 0;  // OdroidToRm48
  for (size_t i = 0; i < kGoldenVectorCount; ++i) {
    const GoldenVector& v = kGoldenVectors[i];
    const Frame f = golden_frame(v);
    if (static_cast<PacketType>(f.type_id) == Rm48ToOdroid::kType) {
      Rm48ToOdroid p{};
      BF_EXPECT(decode(f, &p));
      tt::report_value(v.name, sum_of_floats(p));
      ++state_vectors;
    } else if (static_cast<PacketType>(f.type_id) == OdroidToRm48::kType) {
      OdroidToRm48 p{};
      BF_EXPECT(decode(f, &p));
      tt::report_value(v.name, sum_of_floats(p));
      ++command_vectors;
    }
  }
  BF_EXPECT(state_vectors > 0 && command_vectors > 0);
}

// A deterministic stream of golden frames, garbage (LCG) and one-bit-damaged copies: every intact
// frame is delivered, every damaged one behind the sync bytes is a counted rejection, and the
// counters must equal the host's.
void damaged_stream() {
  RoundTrip rt;
  StreamDecoder dec(&RoundTrip::on_frame, &rt);
  uint32_t lcg = 12345;
  auto next = [&lcg]() {
    lcg = lcg * 1664525u + 1013904223u;
    return static_cast<uint8_t>(lcg >> 24);
  };
  uint32_t intact = 0;
  uint32_t damaged_header = 0;  // bit flipped in header bytes 2..9: the header CRC rejects it
  uint32_t damaged_body = 0;    // bit flipped in the payload or frame CRC: the frame CRC rejects it
  for (int round = 0; round < 40; ++round) {
    for (size_t i = 0; i < kGoldenVectorCount; ++i) {
      const GoldenVector& v = kGoldenVectors[i];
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
      damaged_header += damage && bit / 8 >= 2 && bit / 8 < kHeaderSize ? 1 : 0;
      damaged_body += damage && bit / 8 >= kHeaderSize ? 1 : 0;
    }
  }
  const DecoderCounters& c = dec.counters();
  BF_EXPECT(rt.frames == intact);
  BF_EXPECT(c.delivered == intact);
  BF_EXPECT(rt.mismatches == 0);
  BF_EXPECT(damaged_header > 0 && c.bad_header_crc >= damaged_header);
  BF_EXPECT(damaged_body > 0 && c.bad_crc >= damaged_body);
  tt::report_int("stream_delivered", static_cast<int32_t>(c.delivered));
  tt::report_int("stream_bad_header_crc", static_cast<int32_t>(c.bad_header_crc));
  tt::report_int("stream_bad_crc", static_cast<int32_t>(c.bad_crc));
  tt::report_int("stream_bad_length", static_cast<int32_t>(c.bad_length));
  tt::report_int("stream_bad_value", static_cast<int32_t>(c.bad_value));
  tt::report_int("stream_unknown_type", static_cast<int32_t>(c.unknown_type));
  tt::report_int("stream_schema_mismatch", static_cast<int32_t>(c.schema_mismatch));
  tt::report_int("stream_version_mismatch", static_cast<int32_t>(c.version_mismatch));
  tt::report_int("stream_oversize", static_cast<int32_t>(c.oversize));
  tt::report_int("stream_seq_gaps", static_cast<int32_t>(c.seq_gaps));
  tt::report_int("stream_seq_resets", static_cast<int32_t>(c.seq_resets));
  tt::report_int("stream_discarded_bytes", static_cast<int32_t>(c.discarded_bytes));
  tt::report_int("stream_reencoded_crc", rt.crc_of_all);
}

// Instruction counts on the chip (BENCH lines; read by `tools/bluefoot bench exi --chips` under
// QEMU -icount; not compared with the host): encode and the receive path per frame.
void bench() {
  const GoldenVector* fb = golden("tm4c_rm48_standing");
  BF_EXPECT(fb != nullptr);
  if (fb == nullptr) {
    return;
  }
  const Frame f = golden_frame(*fb);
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
  golden_float_sums();
  damaged_stream();
  bench();
}
