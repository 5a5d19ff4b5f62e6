// Parsing Protocol 1.0 packets: one whole packet from a byte string (the tools, the tests), and
// the bus master's check of a status reply as its bytes arrive (the scheduler). Both are plain
// functions over caller-owned bytes: no heap, no state, bounded by the input length.
#pragma once

#include <cstddef>
#include <cstdint>

#include "bluefoot/ax12/protocol.h"

namespace bluefoot::ax12 {

/// What is wrong with a packet, in the order the checks run.
enum class ParseError : uint8_t {
  kOk = 0,
  kTooShort,     ///< fewer than 6 bytes (the smallest packet)
  kBadHeader,    ///< the first two bytes are not 0xFF 0xFF
  kBadId,        ///< ID 0xFF (never valid: it would be read as a header byte)
  kBadLength,    ///< LEN < 2
  kTruncated,    ///< fewer bytes than LEN + 4
  kTrailing,     ///< more bytes than LEN + 4
  kBadChecksum,  ///< layout complete, checksum wrong (the packet is still returned)
};
/// "ok", "too_short", "bad_header", "bad_id", "bad_length", "truncated", "trailing_bytes",
/// "bad_checksum" (the tools print these; the golden vectors use them).
const char* parse_error_name(ParseError e);

/// One parsed packet. `params` points into the caller's bytes.
struct Packet {
  uint8_t id;
  uint8_t len;   ///< the LEN byte
  uint8_t code;  ///< instruction (instruction packet) or error byte (status packet)
  const uint8_t* params;
  size_t n_params;
  uint8_t checksum;  ///< as received
  bool checksum_ok;
};

/// Parses exactly one packet occupying all `n` bytes. On kOk and kBadChecksum `out` is filled.
ParseError parse_packet(const uint8_t* bytes, size_t n, Packet* out);

enum class PacketKind : uint8_t { kInstruction, kStatus };
/// Instruction and status packets share one layout. A packet is an instruction if its id is the
/// broadcast id or its code byte is a known instruction; otherwise a status packet (error byte,
/// bit 7 clear); otherwise (bit 7 set, unknown code) an instruction with an unknown code. The
/// ambiguous case (a status whose error byte equals an instruction code, e.g. 0x01 input voltage
/// vs PING) reads as the instruction; callers that know the direction say so instead.
PacketKind classify(const Packet& p);

/// Result of checking the bytes received so far against the status packet the master expects.
enum class ReplyStatus : uint8_t {
  kPending = 0,  ///< nothing wrong yet, more bytes needed
  kOk,           ///< a status packet from the expected id with the expected parameter count
  kBadChecksum,
  kWrongId,      ///< a well-formed, correct-checksum packet from another id
  kWrongLength,  ///< LEN is not n_params + 2
};

struct Reply {
  ReplyStatus status;
  uint8_t error;          ///< the error byte (kOk, kBadChecksum, kWrongId)
  const uint8_t* params;  ///< kOk: n_params bytes inside the caller's buffer
  size_t consumed;        ///< bytes up to the end of the packet that decided the status
  size_t noise;           ///< bytes skipped before the header
};

/// Checks `rx[0..n)` for the status packet of servo `id` with `n_params` parameters: skips bytes
/// before the first 0xFF 0xFF (a line glitch), then checks id, LEN and checksum as soon as they
/// are there. O(n).
Reply check_reply(const uint8_t* rx, size_t n, uint8_t id, size_t n_params);

}  // namespace bluefoot::ax12
