#include "bluefoot/ports/host/host_uart.h"

namespace bluefoot::ports::host {

size_t HostUart::write(const uint8_t* data, size_t len) {
  if (data == nullptr) {
    return 0;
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

bool HostUart::push_rx(uint8_t b) {
  if (rx_.push(b)) {
    return true;
  }
  ++rx_overruns_;
  return false;
}

}  // namespace bluefoot::ports::host
