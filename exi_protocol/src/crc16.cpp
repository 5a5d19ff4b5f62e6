#include "bluefoot/exi/crc16.h"

#include <array>

namespace bluefoot::exi {
namespace {

// The 256-entry table, built at compile time from the polynomial (MSB first).
constexpr std::array<uint16_t, 256> make_table() {
  std::array<uint16_t, 256> t{};
  for (unsigned b = 0; b < 256; ++b) {
    unsigned crc = b << 8;
    for (int k = 0; k < 8; ++k) {
      crc = (crc & 0x8000u) != 0 ? ((crc << 1) ^ 0x1021u) : (crc << 1);
    }
    t[b] = static_cast<uint16_t>(crc & 0xFFFFu);
  }
  return t;
}

constexpr std::array<uint16_t, 256> kTable = make_table();

}  // namespace

uint16_t crc16_ccitt_false(const uint8_t* data, size_t n, uint16_t crc) {
  for (size_t i = 0; i < n; ++i) {
    crc = static_cast<uint16_t>((crc << 8) ^ kTable[((crc >> 8) ^ data[i]) & 0xFFu]);
  }
  return crc;
}

}  // namespace bluefoot::exi
