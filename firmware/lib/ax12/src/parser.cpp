#include "bluefoot/ax12/parser.h"

namespace bluefoot::ax12 {

const char* parse_error_name(ParseError e) {
  switch (e) {
    case ParseError::kOk:
      return "ok";
    case ParseError::kTooShort:
      return "too_short";
    case ParseError::kBadHeader:
      return "bad_header";
    case ParseError::kBadId:
      return "bad_id";
    case ParseError::kBadLength:
      return "bad_length";
    case ParseError::kTruncated:
      return "truncated";
    case ParseError::kTrailing:
      return "trailing_bytes";
    case ParseError::kBadChecksum:
      return "bad_checksum";
  }
  return "unknown";
}

ParseError parse_packet(const uint8_t* bytes, size_t n, Packet* out) {
  if (n < kOverhead) {
    return ParseError::kTooShort;
  }
  if (bytes[0] != kHeader || bytes[1] != kHeader) {
    return ParseError::kBadHeader;
  }
  if (bytes[2] == kHeader) {
    return ParseError::kBadId;
  }
  const size_t len = bytes[3];
  if (len < 2) {
    return ParseError::kBadLength;
  }
  if (n < len + 4) {
    return ParseError::kTruncated;
  }
  if (n > len + 4) {
    return ParseError::kTrailing;
  }
  out->id = bytes[2];
  out->len = bytes[3];
  out->code = bytes[4];
  out->params = bytes + 5;
  out->n_params = len - 2;
  out->checksum = bytes[n - 1];
  out->checksum_ok = checksum(bytes + 2, n - 3) == out->checksum;
  return out->checksum_ok ? ParseError::kOk : ParseError::kBadChecksum;
}

PacketKind classify(const Packet& p) {
  if (p.id == kBroadcastId || instruction_known(p.code) || (p.code & 0x80u) != 0u) {
    return PacketKind::kInstruction;
  }
  return PacketKind::kStatus;
}

Reply check_reply(const uint8_t* rx, size_t n, uint8_t id, size_t n_params) {
  Reply r{ReplyStatus::kPending, 0, nullptr, 0, 0};
  // Find 0xFF 0xFF followed by a byte that is not 0xFF (a third 0xFF means the first was noise).
  size_t at = 0;
  while (at + 2 < n && !(rx[at] == kHeader && rx[at + 1] == kHeader && rx[at + 2] != kHeader)) {
    ++at;
  }
  if (at + 2 >= n) {
    // Not decided yet; whatever cannot start a header is noise already.
    size_t keep = 0;
    while (keep < n && keep < 2 && rx[n - 1 - keep] == kHeader) {
      ++keep;
    }
    r.noise = n - keep;
    return r;
  }
  r.noise = at;
  const uint8_t* p = rx + at;
  const size_t have = n - at;
  if (have < 4) {
    return r;  // ID seen, LEN not yet
  }
  const size_t len = p[3];
  if (len != n_params + 2) {
    // A packet from another id may legitimately have another length: check it whole first.
    if (p[2] != id && len >= 2 && have >= len + 4 && checksum(p + 2, len + 1) == p[len + 3]) {
      r.status = ReplyStatus::kWrongId;
      r.error = p[4];
      r.consumed = at + len + 4;
      return r;
    }
    if (p[2] != id && len >= 2 && have < len + 4) {
      return r;  // wait for the rest before deciding
    }
    r.status = ReplyStatus::kWrongLength;
    r.consumed = at + 4;
    return r;
  }
  if (have < len + 4) {
    return r;
  }
  r.consumed = at + len + 4;
  r.error = p[4];
  if (checksum(p + 2, len + 1) != p[len + 3]) {
    r.status = ReplyStatus::kBadChecksum;
    return r;
  }
  if (p[2] != id) {
    r.status = ReplyStatus::kWrongId;
    return r;
  }
  r.status = ReplyStatus::kOk;
  r.params = p + 5;
  return r;
}

}  // namespace bluefoot::ax12
