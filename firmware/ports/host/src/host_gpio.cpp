#include "bluefoot/ports/host/host_gpio.h"

#include "bluefoot/common/check.h"

namespace bluefoot::ports::host {

void HostGpio::write(hal::DigitalOut pin, bool value) {
  const uint64_t t_ns = clock_ != nullptr ? clock_->now_us() * 1000U : 0U;
  write_at(pin, value, t_ns);
}

void HostGpio::write_at(hal::DigitalOut pin, bool value, uint64_t t_ns) {
  const int i = static_cast<int>(pin);
  BF_CHECK(i >= 0 && i < kOut);  // a hal::DigitalOut, as on the chip (gpio_driver.cpp)
  if (i < 0 || i >= kOut) {
    return;
  }
  if (out_[i] != value) {
    ++toggles_[i];
    if (i == watched_) {
      log_edge(t_ns, value);
    }
  }
  out_[i] = value;
}

void HostGpio::log_edge(uint64_t t_ns, bool value) {
  if (edge_count_ > 0) {
    OutputEdge& last = edges_[(edge_head_ + edge_count_ - 1) % kEdgeLogSize];
    if (last.t_ns >= t_ns) {
      last.value = value;  // same instant: only the final level lasts
      return;
    }
  }
  if (edge_count_ == kEdgeLogSize) {
    edge_head_ = (edge_head_ + 1) % kEdgeLogSize;
    --edge_count_;
    ++edges_lost_;
  }
  edges_[(edge_head_ + edge_count_) % kEdgeLogSize] = OutputEdge{t_ns, value};
  ++edge_count_;
}

void HostGpio::watch(hal::DigitalOut pin) {
  const int i = static_cast<int>(pin);
  watched_ = (i >= 0 && i < kOut) ? i : -1;
  edge_head_ = edge_count_ = 0;
}

bool HostGpio::pop_edge(OutputEdge& e) {
  if (edge_count_ == 0) {
    return false;
  }
  e = edges_[edge_head_];
  edge_head_ = (edge_head_ + 1) % kEdgeLogSize;
  --edge_count_;
  return true;
}

bool HostGpio::read(hal::DigitalIn pin) const {
  const int i = static_cast<int>(pin);
  return i >= 0 && i < kIn && in_[i];
}

bool HostGpio::output_state(hal::DigitalOut pin) const {
  const int i = static_cast<int>(pin);
  return i >= 0 && i < kOut && out_[i];
}

void HostGpio::set_input(hal::DigitalIn pin, bool value) {
  const int i = static_cast<int>(pin);
  if (i >= 0 && i < kIn) {
    in_[i] = value;
  }
}

uint32_t HostGpio::toggles(hal::DigitalOut pin) const {
  const int i = static_cast<int>(pin);
  return (i >= 0 && i < kOut) ? toggles_[i] : 0;
}

}  // namespace bluefoot::ports::host
