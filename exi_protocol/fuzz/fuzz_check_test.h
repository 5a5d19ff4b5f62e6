// The property every fuzz input is held to (shared by the ctest mutation loop and the libFuzzer
// target): the decoder never reads or writes out of bounds (the sanitizers watch), never holds more
// than kMaxFrame bytes, accounts for every byte, and every frame it delivers decodes into its typed
// struct and encodes back to exactly the same bytes.
#pragma once

#include <cstdio>
#include <cstdlib>

#include "../src/random_packets_test.h"
#include "bluefoot/exi/stream_decoder.h"

namespace bluefoot::exi::fuzz {

struct Totals {
  size_t inputs = 0;
  size_t bytes = 0;
  size_t delivered = 0;
  size_t rejected = 0;
};

[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "exi fuzz: property violated: %s\n", what);
  std::abort();
}

struct Checker {
  size_t delivered_bytes = 0;
  size_t frames = 0;
  static void on_frame(void* ctx, const Frame& f) {
    auto* self = static_cast<Checker*>(ctx);
    const TypeInfo* t = find_type(f.type_id);
    if (t == nullptr || f.payload_len < t->min_payload || f.payload_len > t->max_payload) {
      fail("delivered a frame of unknown type or bad length");
    }
    const testing::Bytes again = testing::reencode(f);
    const testing::Bytes orig(f.payload - kHeaderSize, f.payload + f.payload_len + kCrcSize);
    if (again != orig) {
      fail("a delivered frame does not re-encode to its own bytes");
    }
    self->delivered_bytes += orig.size();
    ++self->frames;
  }
};

/// Pushes data[0..n) through a fresh decoder, byte by byte, and checks the properties.
inline void check_input(const uint8_t* data, size_t n, Totals* totals) {
  Checker checker;
  StreamDecoder dec(&Checker::on_frame, &checker);
  size_t returned = 0;
  for (size_t i = 0; i < n; ++i) {
    returned += dec.push(data[i]);
    if (dec.buffered() > kMaxFrame) {
      fail("buffer above kMaxFrame");
    }
  }
  const DecoderCounters& c = dec.counters();
  if (returned != checker.frames || c.delivered != checker.frames) {
    fail("frame counts disagree");
  }
  if (checker.delivered_bytes + c.discarded_bytes + dec.buffered() != n) {
    fail("bytes not accounted for");
  }
  if (totals != nullptr) {
    ++totals->inputs;
    totals->bytes += n;
    totals->delivered += checker.frames;
    totals->rejected += c.bad_header_crc + c.version_mismatch + c.oversize + c.unknown_type +
                        c.schema_mismatch + c.bad_length + c.bad_crc + c.bad_value;
  }
}

}  // namespace bluefoot::exi::fuzz
