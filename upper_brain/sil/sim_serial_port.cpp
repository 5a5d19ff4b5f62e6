#include "sil/sim_serial_port.h"

namespace bluefoot::upper {

long SimSerialPort::read(uint8_t* buf, size_t cap, int /*timeout_ms*/) {
  if (!open_) {
    return -1;
  }
  size_t n = 0;
  while (n < cap && !inbound_.empty() && inbound_.front().arrival_ns <= *now_) {
    buf[n++] = inbound_.front().value;
    inbound_.pop_front();
  }
  return static_cast<long>(n);
}

bool SimSerialPort::write(const uint8_t* data, size_t n, int /*timeout_ms*/) {
  if (!open_) {
    return false;
  }
  line_.send_at(data, n, *now_, outbound_);
  return true;
}

void SimSerialPort::flush_input() {
  while (!inbound_.empty() && inbound_.front().arrival_ns <= *now_) {
    inbound_.pop_front();
  }
}

void SimSerialPort::arrive(const std::vector<sim::LineByte>& bytes) {
  inbound_.insert(inbound_.end(), bytes.begin(), bytes.end());
}

size_t SimSerialPort::available() const {
  size_t n = 0;
  for (const sim::LineByte& b : inbound_) {
    if (b.arrival_ns > *now_) {
      break;
    }
    ++n;
  }
  return n;
}

}  // namespace bluefoot::upper
