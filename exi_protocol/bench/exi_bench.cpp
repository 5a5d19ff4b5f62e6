// Google Benchmark: EXI encode and decode throughput on the host (bytes/s and packets/s).
// Run: build/host/exi_protocol/exi_bench   (or `tools/bluefoot bench exi --run`).
#include <benchmark/benchmark.h>

#include <cstring>
#include <random>

#include "../src/random_packets_test.h"
#include "bluefoot/exi/stream_decoder.h"

namespace bluefoot::exi {
namespace {

// A typed packet with non-trivial content, built by decoding one random frame of its type.
template <typename T>
T sample_packet() {
  std::mt19937 rng(7);
  const testing::Bytes f =
      testing::random_frame(*find_type(static_cast<uint8_t>(T::kType)), 0, rng);
  T p{};
  decode(testing::view(f), &p);
  return p;
}

template <typename T>
void BM_Encode(benchmark::State& state) {
  const T p = sample_packet<T>();
  uint8_t out[kMaxFrame];
  uint8_t seq = 0;
  size_t n = 0;
  for (auto _ : state) {
    n = encode(p, seq++, out, sizeof out);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * n));
  state.counters["frame_bytes"] = static_cast<double>(n);
}
BENCHMARK_TEMPLATE(BM_Encode, GsToTm4c);
BENCHMARK_TEMPLATE(BM_Encode, Tm4cToGs);
BENCHMARK_TEMPLATE(BM_Encode, Tm4cToRm48);
BENCHMARK_TEMPLATE(BM_Encode, Rm48ToTm4c);
BENCHMARK_TEMPLATE(BM_Encode, Rm48ToOdroid);
BENCHMARK_TEMPLATE(BM_Encode, OdroidToRm48);
BENCHMARK_TEMPLATE(BM_Encode, Tm4cToRm48Script);

// Typed decode of a frame the stream decoder has already checked.
template <typename T>
void BM_DecodeTyped(benchmark::State& state) {
  const T p = sample_packet<T>();
  uint8_t buf[kMaxFrame];
  const size_t n = encode(p, 0, buf, sizeof buf);
  const Frame f{buf[3], buf[4], buf + kHeaderSize, n - kHeaderSize - kCrcSize};
  T q{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(decode(f, &q));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * n));
}
BENCHMARK_TEMPLATE(BM_DecodeTyped, Tm4cToRm48);
BENCHMARK_TEMPLATE(BM_DecodeTyped, Rm48ToOdroid);
BENCHMARK_TEMPLATE(BM_DecodeTyped, OdroidToRm48);

struct Sink {
  size_t frames = 0;
  static void on_frame(void* ctx, const Frame& f) {
    static_cast<Sink*>(ctx)->frames += f.payload_len > 0 ? 1 : 0;
  }
};

// The whole receive path: bytes pushed one at a time through StreamDecoder (CRCs, checks, resync).
// range(0) = percent of the stream that is random garbage between frames.
void BM_StreamDecode(benchmark::State& state) {
  std::mt19937 rng(11);
  testing::Bytes stream;
  size_t frames = 0;
  const auto garbage_pct = static_cast<unsigned>(state.range(0));
  while (stream.size() < 200000) {
    const testing::Bytes f =
        testing::random_frame(type_at(rng() % kTypeCount), static_cast<uint8_t>(frames++), rng);
    if (garbage_pct > 0) {
      const size_t g = f.size() * garbage_pct / (100 - garbage_pct);
      for (size_t i = 0; i < g; ++i) {
        stream.push_back(static_cast<uint8_t>(rng()));
      }
    }
    stream.insert(stream.end(), f.begin(), f.end());
  }
  Sink sink;
  for (auto _ : state) {
    StreamDecoder dec(&Sink::on_frame, &sink);
    benchmark::DoNotOptimize(dec.push(stream.data(), stream.size()));
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * stream.size()));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * frames));
}
BENCHMARK(BM_StreamDecode)->Arg(0)->Arg(50);

void BM_Crc16(benchmark::State& state) {
  uint8_t data[kMaxFrame];
  for (size_t i = 0; i < sizeof data; ++i) {
    data[i] = static_cast<uint8_t>(i * 37);
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(crc16_ccitt_false(data, sizeof data));
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * sizeof data));
}
BENCHMARK(BM_Crc16);

}  // namespace
}  // namespace bluefoot::exi

BENCHMARK_MAIN();
