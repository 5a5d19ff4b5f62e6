#include "exi_stream.h"

#include "bluefoot/exi/golden_vectors.h"

namespace bluefoot::target_test {

size_t build_exi_stream(int rounds, uint8_t* out, size_t cap, int* frames, int* damaged) {
  uint32_t lcg = 12345U;  // fixed seed: the same stream on every platform
  size_t n = 0;
  *frames = 0;
  *damaged = 0;
  for (int r = 0; r < rounds; ++r) {
    for (size_t v = 0; v < exi::kGoldenVectorCount; ++v) {
      const exi::GoldenVector& g = exi::kGoldenVectors[v];
      lcg = lcg * 1664525U + 1013904223U;
      const size_t garbage = (lcg >> 24) % 9U;
      if (n + garbage + g.size > cap) {
        return n;
      }
      for (size_t k = 0; k < garbage; ++k) {
        lcg = lcg * 1664525U + 1013904223U;
        out[n++] = static_cast<uint8_t>(lcg >> 24);
      }
      const bool damage = v == static_cast<size_t>(r) % exi::kGoldenVectorCount;
      for (size_t k = 0; k < g.size; ++k) {
        // The damaged copy has one payload bit flipped: its frame CRC must reject it.
        out[n + k] = (damage && k == 12U) ? static_cast<uint8_t>(g.bytes[k] ^ 0x10U) : g.bytes[k];
      }
      n += g.size;
      ++(damage ? *damaged : *frames);
    }
  }
  return n;
}

}  // namespace bluefoot::target_test
