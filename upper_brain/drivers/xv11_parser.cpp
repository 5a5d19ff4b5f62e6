#include "drivers/xv11_parser.h"

#include <algorithm>
#include <cstring>

namespace bluefoot::upper {

namespace {
constexpr uint8_t kStart = 0xFA;
constexpr uint8_t kFirstIndex = 0xA0;
constexpr uint8_t kLastIndex = 0xF9;
}  // namespace

Xv11Parser::Xv11Parser(const Xv11Config& config) : config_(config) {
  clear_turn(&current_);
  clear_turn(&done_);
}

uint16_t Xv11Parser::checksum(const uint8_t* b) {
  // Ten little-endian words folded as the sensor firmware does (docs/upper_brain.md).
  uint32_t c = 0;
  for (int i = 0; i < 20; i += 2) {
    c = (c << 1) + (static_cast<uint32_t>(b[i]) | static_cast<uint32_t>(b[i + 1]) << 8);
  }
  return static_cast<uint16_t>(((c & 0x7FFFu) + (c >> 15)) & 0x7FFFu);
}

void Xv11Parser::clear_turn(Xv11Turn* t) {
  t->distance_mm.fill(0);
  t->strength.fill(0);
  t->flag.fill(Xv11Flag::kMissing);
  t->rpm = 0.0;
  t->packets = 0;
}

void Xv11Parser::reset() {
  len_ = 0;
  last_index_ = -1;
  last_rpm_ = 0.0;
  rpm_sum_ = 0.0;
  clear_turn(&current_);
}

bool Xv11Parser::push(uint8_t byte) {
  ++counters_.bytes;
  if (len_ == 0 && byte != kStart) {
    ++counters_.discarded_bytes;
    return false;
  }
  buf_[len_++] = byte;
  bool turn_done = false;
  // Validate as soon as possible; on failure drop the first byte and rescan what is held.
  while (len_ > 0) {
    if (buf_[0] != kStart) {
      std::memmove(buf_.data(), buf_.data() + 1, --len_);
      ++counters_.discarded_bytes;
      continue;
    }
    if (len_ >= 2 && (buf_[1] < kFirstIndex || buf_[1] > kLastIndex)) {
      ++counters_.bad_index;
    } else if (len_ == buf_.size()) {
      const uint16_t want = static_cast<uint16_t>(buf_[20] | buf_[21] << 8);
      if (checksum(buf_.data()) == want) {
        turn_done = take_packet(buf_.data()) || turn_done;
        len_ = 0;
        break;
      }
      ++counters_.bad_checksum;
    } else {
      break;  // need more bytes
    }
    std::memmove(buf_.data(), buf_.data() + 1, --len_);
    ++counters_.discarded_bytes;
  }
  return turn_done;
}

bool Xv11Parser::take_packet(const uint8_t* p) {
  ++counters_.packets;
  const int index = p[1] - kFirstIndex;
  bool turn_done = false;
  // A turn ends when the index does not go forward (wrapped, or the sensor restarted).
  if (last_index_ >= 0 && index <= last_index_) {
    current_.rpm = current_.packets > 0 ? rpm_sum_ / current_.packets : 0.0;
    done_ = current_;
    clear_turn(&current_);
    rpm_sum_ = 0.0;
    ++counters_.turns;
    turn_done = true;
  }
  last_index_ = index;
  const double rpm = static_cast<double>(p[2] | p[3] << 8) / 64.0;
  last_rpm_ = rpm;
  const bool speed_ok = rpm >= config_.min_rpm && rpm <= config_.max_rpm;
  if (!speed_ok) {
    ++counters_.speed_out_of_range;
  }
  ++current_.packets;
  rpm_sum_ += rpm;
  for (int k = 0; k < 4; ++k) {
    const uint8_t* q = p + 4 + 4 * k;
    const size_t i = static_cast<size_t>(4 * index + k);
    current_.strength[i] = static_cast<uint16_t>(q[2] | q[3] << 8);
    if (q[1] & 0x80) {
      current_.flag[i] = Xv11Flag::kInvalid;
      current_.distance_mm[i] = 0;
      continue;
    }
    current_.distance_mm[i] = static_cast<uint16_t>(q[0] | (q[1] & 0x3F) << 8);
    current_.flag[i] = !speed_ok       ? Xv11Flag::kSpeedRange
                       : (q[1] & 0x40) ? Xv11Flag::kWeak
                                       : Xv11Flag::kValid;
    if (!speed_ok) {
      current_.distance_mm[i] = 0;
    }
  }
  return turn_done;
}

}  // namespace bluefoot::upper
