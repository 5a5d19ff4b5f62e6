// Host helper for the decoder parity test (python/tests/test_parity.py): reads a byte stream from
// stdin, pushes it through the C++ StreamDecoder and prints one line per delivered frame (hex) and
// a last line of counters, "name=value" separated by spaces, in DecoderCounters order.
#include <cstdint>
#include <cstdio>
#include <vector>

#include "bluefoot/exi/stream_decoder.h"

namespace {

void print_frame(void*, const bluefoot::exi::Frame& f) {
  const uint8_t* start = f.payload - bluefoot::exi::kHeaderSize;
  const size_t n = f.payload_len + bluefoot::exi::kHeaderSize + bluefoot::exi::kCrcSize;
  for (size_t i = 0; i < n; ++i) {
    std::printf("%02x", start[i]);
  }
  std::printf("\n");
}

}  // namespace

int main() {
  std::vector<uint8_t> data;
  int c = 0;
  while ((c = std::getchar()) != EOF) {
    data.push_back(static_cast<uint8_t>(c));
  }
  bluefoot::exi::StreamDecoder dec(&print_frame, nullptr);
  dec.push(data.data(), data.size());
  const bluefoot::exi::DecoderCounters& k = dec.counters();
  std::printf(
      "delivered=%u bad_header_crc=%u version_mismatch=%u oversize=%u unknown_type=%u "
      "schema_mismatch=%u bad_length=%u bad_crc=%u bad_value=%u seq_gaps=%u seq_resets=%u "
      "discarded_bytes=%u buffered_bytes=%zu\n",
      k.delivered, k.bad_header_crc, k.version_mismatch, k.oversize, k.unknown_type,
      k.schema_mismatch, k.bad_length, k.bad_crc, k.bad_value, k.seq_gaps, k.seq_resets,
      k.discarded_bytes, dec.buffered());
  return 0;
}
