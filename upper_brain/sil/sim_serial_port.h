// The upper brain's SerialPort on a simulated line (sim/link/uart_line.h) inside the simulator's
// tick: bytes the device sent arrive at their line times, bytes written go on the line at the
// current simulated time. Reads never wait (simulated time does not pass inside a step): a read
// with nothing arrived returns 0, as a real read whose timeout ran out.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "drivers/serial_port.h"
#include "link/uart_line.h"

namespace bluefoot::upper {

class SimSerialPort : public SerialPort {
 public:
  /// `to_device` carries what the host writes, starting at *now_ns.
  SimSerialPort(sim::UartLine& to_device, const int64_t* now_ns) : line_(to_device), now_(now_ns) {}
  bool open() override {
    open_ = true;
    return true;
  }
  void close() override { open_ = false; }
  bool is_open() const override { return open_; }
  long read(uint8_t* buf, size_t cap, int timeout_ms) override;
  bool write(const uint8_t* data, size_t n, int timeout_ms) override;
  void flush_input() override;

  /// Bytes the device put on its line (arrival times included).
  void arrive(const std::vector<sim::LineByte>& bytes);
  /// Bytes on the way to the device: the owner hands those arrived by `until_ns` to it.
  std::vector<sim::LineByte>& outbound() { return outbound_; }
  size_t available() const;

 private:
  sim::UartLine& line_;
  const int64_t* now_;
  bool open_ = false;
  std::deque<sim::LineByte> inbound_;
  std::vector<sim::LineByte> outbound_;
};

/// Simulated time as the drivers' Clock.
class SimClock : public Clock {
 public:
  explicit SimClock(const int64_t* now_us) : now_us_(now_us) {}
  double now_s() const override { return 1e-6 * static_cast<double>(*now_us_); }

 private:
  const int64_t* now_us_;
};

}  // namespace bluefoot::upper
