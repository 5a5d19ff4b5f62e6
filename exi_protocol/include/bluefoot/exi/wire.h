// Little-endian field access for EXI payloads (errata 7: all ends are little-endian ARM, but the
// bytes are assembled explicitly so the code does not depend on the host's byte order or
// alignment).
#pragma once

#include <cstdint>
#include <cstring>

namespace bluefoot::exi::wire {

inline void put_u8(uint8_t* p, uint8_t v) {
  p[0] = v;
}
inline void put_u16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v & 0xFFu);
  p[1] = static_cast<uint8_t>(v >> 8);
}
inline void put_i16(uint8_t* p, int16_t v) {
  put_u16(p, static_cast<uint16_t>(v));
}
inline void put_u32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) {
    p[i] = static_cast<uint8_t>((v >> (8 * i)) & 0xFFu);
  }
}
/// IEEE-754 binary32, stored as its bit pattern.
inline void put_f32(uint8_t* p, float v) {
  uint32_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  put_u32(p, bits);
}

inline uint8_t get_u8(const uint8_t* p) {
  return p[0];
}
inline uint16_t get_u16(const uint8_t* p) {
  return static_cast<uint16_t>(p[0] | (p[1] << 8));
}
inline int16_t get_i16(const uint8_t* p) {
  return static_cast<int16_t>(get_u16(p));
}
inline uint32_t get_u32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
         (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}
inline float get_f32(const uint8_t* p) {
  const uint32_t bits = get_u32(p);
  float v = 0.0f;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

/// True unless `bits` (a binary32 pattern) is an infinity or a NaN (exponent all ones).
inline bool f32_bits_finite(uint32_t bits) {
  return (bits & 0x7F800000u) != 0x7F800000u;
}
/// True for a finite float; works under -ffast-math too, since it looks at the bits.
inline bool is_finite(float v) {
  uint32_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  return f32_bits_finite(bits);
}

}  // namespace bluefoot::exi::wire
