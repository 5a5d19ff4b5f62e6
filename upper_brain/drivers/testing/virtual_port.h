// Serial devices in virtual time, for tests that need minutes of sensor time or millions of
// inputs: a manual clock, a port fed with chunks by the test (the fuzz harness), and a port in
// front of a device model stepped every millisecond of virtual time with a delay per chunk (the
// clock-drift tests). Same SerialPort contract as TermiosPort: read() waits (in virtual time) at
// most its timeout, -1 when the device went away.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "drivers/serial_port.h"

namespace bluefoot::upper::testing {

class ManualClock : public Clock {
 public:
  double now_s() const override { return t_s_; }
  void advance(double dt_s) { t_s_ += dt_s; }

 private:
  double t_s_ = 0.0;
};

/// The test queues what each read() returns: bytes, a timeout, or a hang-up.
class ChunkPort : public SerialPort {
 public:
  explicit ChunkPort(ManualClock& clock) : clock_(clock) {}
  bool open() override { return open_ = true; }
  void close() override { open_ = false; }
  bool is_open() const override { return open_; }
  long read(uint8_t* buf, size_t cap, int timeout_ms) override;
  bool write(const uint8_t*, size_t, int) override { return open_; }
  void flush_input() override {}
  /// One read's worth, arriving `dt_s` of virtual time after the previous one.
  void push_chunk(const uint8_t* data, size_t n, double dt_s);
  void push_hangup() { chunks_.push_back({{}, 0.0, true}); }
  bool empty() const { return chunks_.empty(); }

 private:
  struct Chunk {
    std::vector<uint8_t> bytes;
    double dt_s;
    bool hangup;
  };
  ManualClock& clock_;
  bool open_ = false;
  std::deque<Chunk> chunks_;
};

/// A device model (as testing::PtyDevice's) stepped at 1 ms of virtual time. What it sends in a
/// step reaches the host after `delay_s()` (called once per step that sent bytes; the arrival
/// order is kept).
class VirtualDevicePort : public SerialPort {
 public:
  using Model =
      std::function<void(const std::vector<uint8_t>& in, double now_s, std::vector<uint8_t>* out)>;
  VirtualDevicePort(ManualClock& clock, Model model, std::function<double()> delay_s);
  bool open() override { return open_ = true; }
  void close() override { open_ = false; }
  bool is_open() const override { return open_; }
  long read(uint8_t* buf, size_t cap, int timeout_ms) override;
  bool write(const uint8_t* data, size_t n, int timeout_ms) override;
  void flush_input() override { rx_.clear(); }

 private:
  void step();

  ManualClock& clock_;
  Model model_;
  std::function<double()> delay_s_;
  bool open_ = false;
  std::vector<uint8_t> in_;
  std::deque<std::pair<uint8_t, double>> rx_;  ///< byte, arrival time
  double last_arrival_s_ = 0.0;
};

}  // namespace bluefoot::upper::testing
