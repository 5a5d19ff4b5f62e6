// EXI framing (errata 7; docs/protocol.md "Frame"):
//
//   offset size
//   0      1    sync0 (kSync0)
//   1      1    sync1 (kSync1)
//   2      1    protocol version (kProtocolVersion)
//   3      1    packet type id
//   4      1    sequence number (one counter per sender and link, +1 per frame, wraps at 256)
//   5      1    payload length n, bytes
//   6      2    schema hash of the packet type (u16 LE)
//   8      2    header CRC: CRC-16/CCITT-FALSE of bytes 0..7 (u16 LE)
//   10     n    payload: 7-byte master status vector, then the type's fields
//   10+n   2    frame CRC: CRC-16/CCITT-FALSE of bytes 0..9+n (u16 LE)
#pragma once

#include <cstddef>
#include <cstdint>

namespace bluefoot::exi {

/// Bytes before the payload.
inline constexpr size_t kHeaderSize = 10;
/// Bytes of the frame CRC after the payload.
inline constexpr size_t kCrcSize = 2;
/// Bytes of the master status vector at the start of every payload (errata 5).
inline constexpr size_t kStatusSize = 7;

/// A checked frame as the StreamDecoder delivers it. `payload` points into the decoder's buffer
/// and is valid only during the callback that received the frame.
struct Frame {
  uint8_t type_id;         ///< header byte 3 (a known type)
  uint8_t seq;             ///< header byte 4
  const uint8_t* payload;  ///< payload_len bytes, starting with the status vector
  size_t payload_len;      ///< bytes
};

/// Wire type of a schema field.
enum class WireType : uint8_t { kU8, kU16, kI16, kU32, kF32, kText };

/// One field of a packet layout (generated from the schema).
struct FieldInfo {
  const char* name;
  WireType type;
  uint8_t offset;  ///< bytes from the payload start
  uint8_t count;   ///< array length (1 for a scalar); for text, the maximum length in bytes
  const char* unit;
};

/// One packet type (generated from the schema): what the StreamDecoder checks a header against.
struct TypeInfo {
  uint8_t id;
  uint16_t schema_hash;
  uint8_t min_payload;  ///< bytes, with empty text
  uint8_t max_payload;  ///< bytes, with the longest text
  const char* name;
  const FieldInfo* fields;
  uint8_t field_count;
};

/// Writes header and frame CRC around a payload already placed at out[kHeaderSize ..
/// kHeaderSize + payload_len) and returns the frame size. The caller has checked the capacity.
size_t finish_frame(uint8_t type_id, uint16_t schema_hash, uint8_t seq, uint8_t* out,
                    size_t payload_len);

/// Content checks beyond the CRC: every f32 field finite. Never lets a NaN reach a controller.
bool payload_valid(const FieldInfo* fields, size_t field_count, const uint8_t* payload,
                   size_t payload_len);

}  // namespace bluefoot::exi
