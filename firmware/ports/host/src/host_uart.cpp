#include "bluefoot/ports/host/host_uart.h"

namespace bluefoot::ports::host {

size_t HostUart::write(const uint8_t* data, size_t len) {
  if (data == nullptr || len == 0) {
    return 0;
  }
  if (dir_gpio_ != nullptr && !transmitting_) {
    dir_gpio_->write(dir_, true);  // drive the bus before the first start bit
    transmitting_ = true;
  }
  size_t n = 0;
  while (n < len && tx_.push(data[n])) {
    ++n;
  }
  return n;
}

size_t HostUart::read(uint8_t* out, size_t max_len) {
  if (out == nullptr) {
    return 0;
  }
  size_t n = 0;
  while (n < max_len && rx_.pop(out[n])) {
    ++n;
  }
  return n;
}

void HostUart::line_idle_at(uint64_t t_ns) {
  if (dir_gpio_ != nullptr && transmitting_ && tx_.empty()) {
    dir_gpio_->write_at(dir_, false, t_ns);
    transmitting_ = false;
  }
}

bool HostUart::push_rx(uint8_t b) {
  if (rx_.push(b)) {
    return true;
  }
  ++rx_overruns_;
  return false;
}

}  // namespace bluefoot::ports::host
