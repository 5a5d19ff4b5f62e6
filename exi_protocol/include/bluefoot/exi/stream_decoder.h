// Byte-at-a-time EXI frame decoder (docs/protocol.md "Framing and resync"). No heap: one buffer
// of kMaxFrame bytes. A frame that fails any check is never delivered; the counter of its first
// failed check goes up, and the bytes after its start are scanned again for the next sync, so a
// false sync (or a damaged packet) never costs the good packet that follows it.
//
// Work per pushed byte: O(1) while hunting or filling a frame, one CRC pass over the frame when it
// completes, and after a rejection a re-scan of at most kMaxFrame buffered bytes (each re-scan step
// drops at least one byte), so the worst case of one push is bounded by a constant of about
// kMaxFrame^2/2 byte operations; the amortised cost per byte is O(kMaxFrame) at worst, O(1)
// typical.
#pragma once

#include <cstddef>
#include <cstdint>

#include "bluefoot/exi/frame.h"
#include "bluefoot/exi/packets.h"

namespace bluefoot::exi {

/// Why bytes were not delivered, one counter per kind (all wrap at 2^32).
struct DecoderCounters {
  uint32_t delivered;         ///< frames that passed every check
  uint32_t bad_header_crc;    ///< header CRC wrong (also every false sync in garbage)
  uint32_t version_mismatch;  ///< header CRC right, protocol version differs
  uint32_t oversize;          ///< declared payload longer than kMaxPayload (the buffer)
  uint32_t unknown_type;      ///< type id not in the schema
  uint32_t schema_mismatch;   ///< schema hash differs: the sender was built from another schema
  uint32_t bad_length;        ///< payload length outside the type's min..max
  uint32_t bad_crc;           ///< frame CRC wrong (damaged, truncated or overwritten frame)
  uint32_t bad_value;         ///< CRC right but a float is NaN or infinite
  uint32_t seq_gaps;          ///< frames missing between delivered ones, from sequence numbers
  uint32_t seq_resets;        ///< delivered frames whose seq was not ahead of the last (restart,
                              ///< duplicate, or a gap of 128 or more)
  uint32_t discarded_bytes;   ///< bytes dropped outside delivered frames
};

/// Streaming decoder for one receiving link (one sender, one sequence counter).
class StreamDecoder {
 public:
  /// Called once per delivered frame, in stream order, from inside push(). The frame's payload
  /// lives in the decoder's buffer and is valid only during the call; the handler must not call
  /// push() or reset() of the same decoder.
  using FrameHandler = void (*)(void* context, const Frame& frame);

  /// A decoder without a handler (frames are counted but go nowhere until set_handler()).
  StreamDecoder() = default;
  StreamDecoder(FrameHandler handler, void* context) : handler_(handler), context_(context) {}

  void set_handler(FrameHandler handler, void* context) {
    handler_ = handler;
    context_ = context;
  }

  /// Feeds one received byte; returns how many frames it completed (0, 1, or more after a resync).
  size_t push(uint8_t byte);
  /// Feeds n bytes; returns the frames they completed.
  size_t push(const uint8_t* data, size_t n);

  /// Forgets buffered bytes and the sequence history (counters are kept).
  void reset();
  /// Zeroes the counters.
  void clear_counters() { counters_ = DecoderCounters{}; }

  const DecoderCounters& counters() const { return counters_; }
  /// Bytes held for a frame not yet complete (0..kMaxFrame).
  size_t buffered() const { return len_; }

 private:
  enum class Step : uint8_t { kMore, kDrop, kDeliver };
  Step examine(uint32_t** reason, size_t* frame_len);
  Step finish(uint32_t** reason, size_t* frame_len);
  size_t process();
  void drop_to_next_sync();
  void count_seq(uint8_t seq);

  FrameHandler handler_ = nullptr;
  void* context_ = nullptr;
  uint8_t buf_[kMaxFrame] = {};
  size_t len_ = 0;
  size_t checked_len_ = 0;  ///< frame length once buf_'s header passed its checks, else 0
  const TypeInfo* checked_type_ = nullptr;
  bool have_seq_ = false;
  uint8_t last_seq_ = 0;
  DecoderCounters counters_ = {};
};

}  // namespace bluefoot::exi
