#include "drivers/testing/virtual_port.h"

#include <algorithm>
#include <cmath>

namespace bluefoot::upper::testing {

long ChunkPort::read(uint8_t* buf, size_t cap, int timeout_ms) {
  if (!open_) {
    return -1;
  }
  if (chunks_.empty()) {
    clock_.advance(timeout_ms * 1e-3);
    return 0;
  }
  Chunk& c = chunks_.front();
  if (c.hangup) {
    chunks_.pop_front();
    open_ = false;
    return -1;
  }
  if (c.dt_s > timeout_ms * 1e-3) {
    // Nothing within the timeout: the wait is spent, the chunk comes later.
    clock_.advance(timeout_ms * 1e-3);
    c.dt_s -= timeout_ms * 1e-3;
    return 0;
  }
  clock_.advance(c.dt_s);
  c.dt_s = 0.0;
  const size_t n = std::min(cap, c.bytes.size());
  std::copy(c.bytes.begin(), c.bytes.begin() + static_cast<long>(n), buf);
  c.bytes.erase(c.bytes.begin(), c.bytes.begin() + static_cast<long>(n));
  if (c.bytes.empty()) {
    chunks_.pop_front();
  }
  return static_cast<long>(n);
}

void ChunkPort::push_chunk(const uint8_t* data, size_t n, double dt_s) {
  chunks_.push_back({std::vector<uint8_t>(data, data + n), dt_s, false});
}

VirtualDevicePort::VirtualDevicePort(ManualClock& clock, Model model,
                                     std::function<double()> delay_s)
    : clock_(clock), model_(std::move(model)), delay_s_(std::move(delay_s)) {}

bool VirtualDevicePort::write(const uint8_t* data, size_t n, int) {
  if (!open_) {
    return false;
  }
  in_.insert(in_.end(), data, data + n);
  return true;
}

void VirtualDevicePort::step() {
  std::vector<uint8_t> out;
  model_(in_, clock_.now_s(), &out);
  in_.clear();
  if (!out.empty()) {
    const double at = std::max(last_arrival_s_, clock_.now_s() + delay_s_());
    last_arrival_s_ = at;
    for (uint8_t b : out) {
      rx_.push_back({b, at});
    }
  }
}

long VirtualDevicePort::read(uint8_t* buf, size_t cap, int timeout_ms) {
  if (!open_) {
    return -1;
  }
  const double end = clock_.now_s() + timeout_ms * 1e-3;
  for (;;) {
    size_t n = 0;
    while (n < cap && !rx_.empty() && rx_.front().second <= clock_.now_s()) {
      buf[n++] = rx_.front().first;
      rx_.pop_front();
    }
    if (n > 0) {
      return static_cast<long>(n);
    }
    if (clock_.now_s() >= end - 1e-9) {
      return 0;
    }
    // Wake at the next millisecond or at the next byte's arrival, whichever is first.
    double next = std::floor(clock_.now_s() * 1e3 + 1e-6) * 1e-3 + 1e-3;
    if (!rx_.empty()) {
      next = std::min(next, rx_.front().second);
    }
    next = std::min(next, end);
    const bool tick = std::abs(next * 1e3 - std::round(next * 1e3)) < 1e-6;
    clock_.advance(next - clock_.now_s());
    if (tick) {
      step();
    }
  }
}

}  // namespace bluefoot::upper::testing
