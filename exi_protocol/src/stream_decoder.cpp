#include "bluefoot/exi/stream_decoder.h"

#include <cstring>

#include "bluefoot/exi/crc16.h"
#include "bluefoot/exi/wire.h"

namespace bluefoot::exi {

size_t StreamDecoder::push(uint8_t byte) {
  // Hunting: a byte that cannot start a frame is dropped without touching the buffer.
  if (len_ == 0 && byte != kSync0) {
    ++counters_.discarded_bytes;
    return 0;
  }
  buf_[len_++] = byte;
  return process();
}

size_t StreamDecoder::push(const uint8_t* data, size_t n) {
  size_t frames = 0;
  for (size_t i = 0; i < n; ++i) {
    frames += push(data[i]);
  }
  return frames;
}

void StreamDecoder::reset() {
  len_ = 0;
  checked_len_ = 0;
  have_seq_ = false;
}

// Checks the buffered bytes as the start of a frame, in header order; the first failed check
// names the counter. Checks that need bytes not yet received answer kMore.
StreamDecoder::Step StreamDecoder::examine(uint32_t** reason, size_t* frame_len) {
  *reason = nullptr;
  if (checked_len_ != 0) {
    // The header was checked on an earlier byte: only the frame's completion is left.
    return finish(reason, frame_len);
  }
  if (buf_[0] != kSync0) {
    return Step::kDrop;
  }
  if (len_ < 2) {
    return Step::kMore;
  }
  if (buf_[1] != kSync1) {
    return Step::kDrop;
  }
  if (len_ < kHeaderSize) {
    return Step::kMore;
  }
  if (crc16_ccitt_false(buf_, 8) != wire::get_u16(buf_ + 8)) {
    *reason = &counters_.bad_header_crc;
    return Step::kDrop;
  }
  if (buf_[2] != kProtocolVersion) {
    *reason = &counters_.version_mismatch;
    return Step::kDrop;
  }
  const size_t n = buf_[5];
  if (n > kMaxPayload) {
    *reason = &counters_.oversize;
    return Step::kDrop;
  }
  const TypeInfo* type = find_type(buf_[3]);
  if (type == nullptr) {
    *reason = &counters_.unknown_type;
    return Step::kDrop;
  }
  if (wire::get_u16(buf_ + 6) != type->schema_hash) {
    *reason = &counters_.schema_mismatch;
    return Step::kDrop;
  }
  if (n < type->min_payload || n > type->max_payload) {
    *reason = &counters_.bad_length;
    return Step::kDrop;
  }
  checked_len_ = kHeaderSize + n + kCrcSize;
  checked_type_ = type;
  return finish(reason, frame_len);
}

StreamDecoder::Step StreamDecoder::finish(uint32_t** reason, size_t* frame_len) {
  const size_t total = checked_len_;
  const size_t n = total - kHeaderSize - kCrcSize;
  if (len_ < total) {
    return Step::kMore;
  }
  checked_len_ = 0;  // from here on the buffer start changes, whatever the outcome
  if (crc16_ccitt_false(buf_, total - kCrcSize) != wire::get_u16(buf_ + total - kCrcSize)) {
    *reason = &counters_.bad_crc;
    return Step::kDrop;
  }
  if (!payload_valid(checked_type_->fields, checked_type_->field_count, buf_ + kHeaderSize, n)) {
    *reason = &counters_.bad_value;
    return Step::kDrop;
  }
  *frame_len = total;
  return Step::kDeliver;
}

// Runs until the buffer holds only the (possibly empty) prefix of a frame. Every pass either
// returns or removes at least one byte, so it ends within kMaxFrame passes.
size_t StreamDecoder::process() {
  size_t frames = 0;
  while (len_ > 0) {
    uint32_t* reason = nullptr;
    size_t total = 0;
    const Step step = examine(&reason, &total);
    if (step == Step::kMore) {
      break;
    }
    if (step == Step::kDeliver) {
      const Frame frame{buf_[3], buf_[4], buf_ + kHeaderSize, total - kHeaderSize - kCrcSize};
      count_seq(frame.seq);
      ++counters_.delivered;
      ++frames;
      if (handler_ != nullptr) {
        handler_(context_, frame);
      }
      len_ -= total;
      std::memmove(buf_, buf_ + total, len_);
      continue;
    }
    if (reason != nullptr) {
      ++*reason;
    }
    drop_to_next_sync();
  }
  return frames;
}

// Drops the rejected start byte and everything up to the next kSync0 after it, which keeps the
// bytes after a false sync for the next pass (the resync rule of docs/protocol.md).
void StreamDecoder::drop_to_next_sync() {
  size_t cut = 1;
  while (cut < len_ && buf_[cut] != kSync0) {
    ++cut;
  }
  counters_.discarded_bytes += static_cast<uint32_t>(cut);
  len_ -= cut;
  std::memmove(buf_, buf_ + cut, len_);
}

void StreamDecoder::count_seq(uint8_t seq) {
  if (have_seq_) {
    const uint8_t gap = static_cast<uint8_t>(seq - last_seq_ - 1);
    if (gap < 128) {
      counters_.seq_gaps += gap;
    } else {
      ++counters_.seq_resets;
    }
  }
  have_seq_ = true;
  last_seq_ = seq;
}

}  // namespace bluefoot::exi
