#include "link/half_duplex.h"

#include <cmath>

namespace bluefoot::sim {

namespace {
constexpr int kDataBits = 8;
constexpr double kBitsPerFrame = 10.0;  // start, 8 data, stop
}  // namespace

HalfDuplexWire::HalfDuplexWire(double byte_time_ns)
    : byte_time_ns_(byte_time_ns), byte_ns_(static_cast<int64_t>(std::llround(byte_time_ns))) {}

void HalfDuplexWire::set_direction(int64_t t_ns, bool tx) {
  if (!edges_.empty() && edges_.back().t_ns >= t_ns) {
    edges_.back().tx = tx;  // same instant: the last write wins
    return;
  }
  if (direction_at(t_ns) == tx) {
    return;  // no change
  }
  edges_.push_back(Edge{t_ns, tx});
}

bool HalfDuplexWire::direction_at(int64_t t_ns) const {
  for (auto it = edges_.rbegin(); it != edges_.rend(); ++it) {
    if (it->t_ns <= t_ns) {
      return it->tx;
    }
  }
  return initial_tx_;
}

bool HalfDuplexWire::holds(int64_t a_ns, int64_t b_ns, bool tx) const {
  if (direction_at(a_ns) != tx) {
    return false;
  }
  for (const Edge& e : edges_) {
    if (e.t_ns > a_ns && e.t_ns < b_ns && e.tx != tx) {
      return false;
    }
  }
  return true;
}

bool HalfDuplexWire::overlaps(const std::deque<int64_t>& starts, int64_t a_ns, int64_t b_ns,
                              int64_t len_ns) {
  for (const int64_t s : starts) {
    if (s < b_ns && s + len_ns > a_ns) {
      return true;
    }
  }
  return false;
}

void HalfDuplexWire::note_master_byte(int64_t start_ns) {
  master_starts_.push_back(start_ns);
}

void HalfDuplexWire::note_device_byte(int64_t start_ns) {
  device_starts_.push_back(start_ns);
}

WireFate HalfDuplexWire::master_to_devices(int64_t start_ns, uint8_t& value) {
  const int64_t end_ns = start_ns + byte_ns_;
  if (!direction_at(start_ns)) {
    ++to_devices_.blocked;  // the buffer never put the start bit on the wire
    return WireFate::kBlocked;
  }
  if (overlaps(device_starts_, start_ns, end_ns, byte_ns_)) {
    ++to_devices_.collisions;
    return WireFate::kCollision;
  }
  if (holds(start_ns, end_ns, true)) {
    return WireFate::kDelivered;
  }
  // Released mid-frame: where the bus floats the pull-up holds it high.
  const double bit_ns = byte_time_ns_ / kBitsPerFrame;
  for (int i = 0; i < kDataBits; ++i) {
    const double centre = static_cast<double>(start_ns) + (1.5 + i) * bit_ns;
    if (!direction_at(static_cast<int64_t>(std::llround(centre)))) {
      value = static_cast<uint8_t>(value | (1u << i));
    }
  }
  ++to_devices_.truncated;  // counted even when the value survives: the frame was cut
  return WireFate::kTruncated;
}

WireFate HalfDuplexWire::device_to_master(int64_t start_ns) {
  const int64_t end_ns = start_ns + byte_ns_;
  for (const int64_t m : master_starts_) {
    // A TM4C byte collides only if the buffer drove it onto the wire for part of its frame.
    if (m < end_ns && m + byte_ns_ > start_ns && !holds(m, m + byte_ns_, false)) {
      ++to_master_.collisions;
      return WireFate::kCollision;
    }
  }
  if (!holds(start_ns, end_ns, false)) {
    ++to_master_.blocked;  // the buffer to RX was disabled for part of the frame
    return WireFate::kBlocked;
  }
  return WireFate::kDelivered;
}

void HalfDuplexWire::forget_before(int64_t t_ns) {
  while (!edges_.empty() && edges_.front().t_ns < t_ns) {
    initial_tx_ = edges_.front().tx;
    edges_.pop_front();
  }
  while (!master_starts_.empty() && master_starts_.front() + byte_ns_ < t_ns) {
    master_starts_.pop_front();
  }
  while (!device_starts_.empty() && device_starts_.front() + byte_ns_ < t_ns) {
    device_starts_.pop_front();
  }
}

}  // namespace bluefoot::sim
