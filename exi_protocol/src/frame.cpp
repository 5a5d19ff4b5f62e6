#include "bluefoot/exi/frame.h"

#include "bluefoot/exi/crc16.h"
#include "bluefoot/exi/packets.h"
#include "bluefoot/exi/wire.h"

namespace bluefoot::exi {

size_t finish_frame(uint8_t type_id, uint16_t schema_hash, uint8_t seq, uint8_t* out,
                    size_t payload_len) {
  out[0] = kSync0;
  out[1] = kSync1;
  out[2] = kProtocolVersion;
  out[3] = type_id;
  out[4] = seq;
  out[5] = static_cast<uint8_t>(payload_len);
  wire::put_u16(out + 6, schema_hash);
  wire::put_u16(out + 8, crc16_ccitt_false(out, 8));
  const size_t body = kHeaderSize + payload_len;
  wire::put_u16(out + body, crc16_ccitt_false(out, body));
  return body + kCrcSize;
}

bool payload_valid(const FieldInfo* fields, size_t field_count, const uint8_t* payload,
                   size_t payload_len) {
  for (size_t f = 0; f < field_count; ++f) {
    if (fields[f].type != WireType::kF32) {
      continue;
    }
    for (size_t i = 0; i < fields[f].count; ++i) {
      const size_t at = size_t{fields[f].offset} + 4 * i;
      if (at + 4 > payload_len || !wire::f32_bits_finite(wire::get_u32(payload + at))) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace bluefoot::exi
