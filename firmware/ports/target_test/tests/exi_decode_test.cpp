// EXI on the target: every golden frame decodes and re-encodes to the same bytes, and a long
// stream with garbage and damaged frames delivers every intact frame, on the host and on both
// ISAs under QEMU (counters and decoded floats compared between the platforms).
#include <cstring>

#include "bluefoot/exi/packets.h"
#include "bluefoot/exi/stream_decoder.h"
#include "bluefoot/target_test/target_test.h"
#include "exi_golden.h"
#include "exi_stream.h"

namespace exi = bluefoot::exi;
namespace tt = bluefoot::target_test;

namespace {

struct Roundtrip {
  const uint8_t* expected;
  size_t expected_len;
  int delivered;
  int identical;
  float float_sum;  ///< of every decoded f32 field, compared host vs target
};

template <typename P>
size_t reencode(const exi::Frame& f, uint8_t* out, size_t cap, P* p) {
  return exi::decode(f, p) ? exi::encode(*p, f.seq, out, cap) : 0U;
}

void add_floats(const exi::Rm48ToOdroid& p, float* sum) {
  for (float v : p.orientation_rad)
    *sum += v;
  for (float v : p.foot_position_m)
    *sum += v;
}
void add_floats(const exi::OdroidToRm48& p, float* sum) {
  *sum += p.forward_velocity_mps + p.turning_rate_radps;
  for (float v : p.foothold_m)
    *sum += v;
}
template <typename P>
void add_floats(const P&, float*) {}

void on_frame(void* ctx, const exi::Frame& f) {
  auto* rt = static_cast<Roundtrip*>(ctx);
  ++rt->delivered;
  uint8_t out[exi::kMaxFrame];
  size_t n = 0;
  switch (static_cast<exi::PacketType>(f.type_id)) {
#define BF_ROUNDTRIP(Name)                 \
  case exi::PacketType::k##Name: {         \
    exi::Name p{};                         \
    n = reencode(f, out, sizeof(out), &p); \
    add_floats(p, &rt->float_sum);         \
    break;                                 \
  }
    BLUEFOOT_EXI_PACKETS(BF_ROUNDTRIP)
#undef BF_ROUNDTRIP
  }
  if (n == rt->expected_len && std::memcmp(out, rt->expected, n) == 0) {
    ++rt->identical;
  }
}

void every_golden_frame_roundtrips() {
  Roundtrip rt{};
  exi::StreamDecoder dec(on_frame, &rt);
  for (size_t i = 0; i < tt::golden::kVectorCount; ++i) {
    const auto& g = tt::golden::kVectors[i];
    rt.expected = g.bytes;
    rt.expected_len = g.len;
    dec.push(g.bytes, g.len);
  }
  BF_EXPECT(rt.delivered == static_cast<int>(tt::golden::kVectorCount));
  BF_EXPECT(rt.identical == static_cast<int>(tt::golden::kVectorCount));
  tt::report_int("golden_delivered", rt.delivered);
  tt::report_value("golden_float_sum", rt.float_sum);
}

uint8_t g_stream[16384];

void counting_handler(void* ctx, const exi::Frame&) {
  ++*static_cast<int*>(ctx);
}

void stream_with_garbage_delivers_every_intact_frame() {
  int frames = 0;
  int damaged = 0;
  const size_t len = tt::build_exi_stream(12, g_stream, sizeof(g_stream), &frames, &damaged);
  int delivered = 0;
  exi::StreamDecoder dec(counting_handler, &delivered);
  dec.push(g_stream, len);
  const exi::DecoderCounters& c = dec.counters();
  BF_EXPECT(delivered == frames);
  BF_EXPECT(c.delivered == static_cast<uint32_t>(frames));
  BF_EXPECT(damaged > 0 && c.bad_crc + c.bad_header_crc >= static_cast<uint32_t>(damaged));
  tt::report_int("stream_bytes", static_cast<int32_t>(len));
  tt::report_int("stream_delivered", static_cast<int32_t>(c.delivered));
  tt::report_int("stream_bad_header_crc", static_cast<int32_t>(c.bad_header_crc));
  tt::report_int("stream_bad_crc", static_cast<int32_t>(c.bad_crc));
  tt::report_int("stream_discarded", static_cast<int32_t>(c.discarded_bytes));
  tt::report_int("stream_seq_gaps", static_cast<int32_t>(c.seq_gaps));
  tt::report_int("stream_seq_resets", static_cast<int32_t>(c.seq_resets));
}

}  // namespace

void bluefoot_target_test_run() {
  every_golden_frame_roundtrips();
  stream_with_garbage_delivers_every_intact_frame();
}
