#include "link/half_duplex.h"

#include <algorithm>
#include <cmath>
#include <iterator>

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

// Every list is kept in time order (pin changes come in order; bytes on one wire too, and an
// out-of-order one is inserted in place), so each query is a binary search plus the few entries
// inside one byte time: the bus carries 68 000 bytes a second and the 100 ms history holds
// thousands of them (a linear scan per byte was 58 % of a default run's time, measured with perf).
bool HalfDuplexWire::direction_at(int64_t t_ns) const {
  const auto it = std::upper_bound(edges_.begin(), edges_.end(), t_ns,
                                   [](int64_t t, const Edge& e) { return t < e.t_ns; });
  return it == edges_.begin() ? initial_tx_ : std::prev(it)->tx;
}

bool HalfDuplexWire::holds(int64_t a_ns, int64_t b_ns, bool tx) const {
  // One search gives both the pin at a (the edge before) and the edges inside (a, b).
  auto it = std::upper_bound(edges_.begin(), edges_.end(), a_ns,
                             [](int64_t t, const Edge& e) { return t < e.t_ns; });
  if ((it == edges_.begin() ? initial_tx_ : std::prev(it)->tx) != tx) {
    return false;
  }
  for (; it != edges_.end() && it->t_ns < b_ns; ++it) {
    if (it->tx != tx) {
      return false;
    }
  }
  return true;
}

bool HalfDuplexWire::overlaps(const std::deque<int64_t>& starts, int64_t a_ns, int64_t b_ns,
                              int64_t len_ns) {
  // s overlaps [a, b) when s < b and s + len > a, i.e. s in (a - len, b).
  const auto it = std::upper_bound(starts.begin(), starts.end(), a_ns - len_ns);
  return it != starts.end() && *it < b_ns;
}

namespace {
void insert_in_order(std::deque<int64_t>& starts, int64_t t) {
  if (starts.empty() || starts.back() <= t) {
    starts.push_back(t);
  } else {
    starts.insert(std::upper_bound(starts.begin(), starts.end(), t), t);
  }
}
}  // namespace

void HalfDuplexWire::note_master_byte(int64_t start_ns) {
  insert_in_order(master_starts_, start_ns);
}

void HalfDuplexWire::note_device_byte(int64_t start_ns) {
  insert_in_order(device_starts_, start_ns);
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
  // The TM4C bytes that overlap this one start in (start - byte, end).
  for (auto it =
           std::upper_bound(master_starts_.begin(), master_starts_.end(), start_ns - byte_ns_);
       it != master_starts_.end() && *it < end_ns; ++it) {
    const int64_t m = *it;
    // A TM4C byte collides only if the buffer drove it onto the wire for part of its frame.
    if (!holds(m, m + byte_ns_, false)) {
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
