// Test helpers shared by the EXI tests, the mutation fuzz loop and the benchmark: seeded random
// payloads that follow a type's layout, hand-built frames with any header, and a typed round trip.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "bluefoot/exi/crc16.h"
#include "bluefoot/exi/frame.h"
#include "bluefoot/exi/packets.h"
#include "bluefoot/exi/wire.h"

namespace bluefoot::exi::testing {

using Bytes = std::vector<uint8_t>;

/// A random payload valid for `t`: random bits in every field, finite floats, random text length.
inline Bytes random_payload(const TypeInfo& t, std::mt19937& rng) {
  std::uniform_int_distribution<int> byte(0, 255);
  Bytes p;
  for (size_t f = 0; f < t.field_count; ++f) {
    const FieldInfo& fi = t.fields[f];
    if (fi.type == WireType::kText) {
      const size_t len = std::uniform_int_distribution<size_t>(0, fi.count)(rng);
      for (size_t i = 0; i < len; ++i) {
        p.push_back(static_cast<uint8_t>(byte(rng)));
      }
      continue;
    }
    const size_t width = fi.type == WireType::kU8                                   ? 1
                         : (fi.type == WireType::kU16 || fi.type == WireType::kI16) ? 2
                                                                                    : 4;
    for (size_t i = 0; i < fi.count; ++i) {
      uint8_t v[4];
      for (size_t k = 0; k < width; ++k) {
        v[k] = static_cast<uint8_t>(byte(rng));
      }
      if (fi.type == WireType::kF32 && !wire::f32_bits_finite(wire::get_u32(v))) {
        v[3] = static_cast<uint8_t>(v[3] ^ 0x40u);  // exponent no longer all ones
      }
      p.insert(p.end(), v, v + width);
    }
  }
  return p;
}

/// A frame with any header values (for rejection tests); CRCs computed over what is given.
inline Bytes make_frame(uint8_t type_id, uint8_t seq, const Bytes& payload,
                        uint8_t version = kProtocolVersion, int schema_hash = -1,
                        int length_field = -1) {
  const TypeInfo* t = find_type(type_id);
  const uint16_t hash =
      schema_hash >= 0 ? static_cast<uint16_t>(schema_hash) : (t ? t->schema_hash : 0);
  Bytes f = {kSync0,  kSync1,
             version, type_id,
             seq,     static_cast<uint8_t>(length_field >= 0 ? length_field : int(payload.size())),
             0,       0,
             0,       0};
  wire::put_u16(&f[6], hash);
  wire::put_u16(&f[8], crc16_ccitt_false(f.data(), 8));
  f.insert(f.end(), payload.begin(), payload.end());
  f.resize(f.size() + kCrcSize);
  wire::put_u16(&f[f.size() - 2], crc16_ccitt_false(f.data(), f.size() - kCrcSize));
  return f;
}

/// A random valid frame of type `t`.
inline Bytes random_frame(const TypeInfo& t, uint8_t seq, std::mt19937& rng) {
  return make_frame(t.id, seq, random_payload(t, rng));
}

/// Decodes `frame` into its typed struct and encodes that again; empty when decode() fails.
inline Bytes reencode(const Frame& frame) {
  Bytes out(kMaxFrame);
  size_t n = 0;
  switch (static_cast<PacketType>(frame.type_id)) {
#define BLUEFOOT_EXI_REENCODE(Name)                   \
  case Name::kType: {                                 \
    Name p{};                                         \
    if (!decode(frame, &p)) {                         \
      return {};                                      \
    }                                                 \
    n = encode(p, frame.seq, out.data(), out.size()); \
    break;                                            \
  }
    BLUEFOOT_EXI_PACKETS(BLUEFOOT_EXI_REENCODE)
#undef BLUEFOOT_EXI_REENCODE
    default:
      return {};
  }
  out.resize(n);
  return out;
}

/// The Frame view of a complete frame's bytes (no checks: the caller built it).
inline Frame view(const Bytes& f) {
  return Frame{f[3], f[4], f.data() + kHeaderSize, f.size() - kHeaderSize - kCrcSize};
}

/// Collects delivered frames as complete byte strings (re-framed from the decoder's view).
struct Collector {
  std::vector<Bytes> frames;
  static void on_frame(void* ctx, const Frame& f) {
    auto* self = static_cast<Collector*>(ctx);
    const TypeInfo* t = find_type(f.type_id);
    self->frames.push_back(make_frame(f.type_id, f.seq, Bytes(f.payload, f.payload + f.payload_len),
                                      kProtocolVersion, t ? t->schema_hash : 0));
  }
};

}  // namespace bluefoot::exi::testing
