// One direction of a simulated UART (thesis Table 2): takes bytes from the transmitter's ring at
// the baud rate (10 bits per byte: start, 8 data, stop), adds the latency, and injects seeded
// faults: bit errors, dropped bytes and a cut window. Pure: no LCM, no clock of its own.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "bluefoot/ports/host/host_uart.h"
#include "support/rng.h"

namespace bluefoot::sim {

struct LineFaults {
  double bit_error_rate = 0.0;    ///< probability that a data bit arrives flipped
  double drop_probability = 0.0;  ///< probability that a byte vanishes
  int64_t cut_start_ns = 0;       ///< bytes whose transmission overlaps [start, end) are lost
  int64_t cut_end_ns = 0;         ///< no cut when end <= start
  std::vector<std::pair<int64_t, int64_t>> more_cuts_ns;  ///< further [start, end) windows
};

struct LineConfig {
  uint32_t baud_bps = 115200;  ///< line rate, bit/s
  int64_t latency_ns = 0;      ///< extra delay after the stop bit (USB-serial, radio), ns
  LineFaults faults;
  uint64_t seed = 1;  ///< seeds this direction's fault stream
};

struct LineByte {
  uint8_t value;
  int64_t arrival_ns;  ///< simulation time the stop bit arrives at the receiver, ns
};

struct LineStats {
  int64_t bytes_sent = 0;       ///< started on the line
  int64_t bytes_dropped = 0;    ///< removed by drop_probability
  int64_t bytes_cut = 0;        ///< lost in the cut window
  int64_t bytes_corrupted = 0;  ///< delivered with flipped bits
  int64_t bits_flipped = 0;
};

class UartLine {
 public:
  explicit UartLine(const LineConfig& config);

  /// Moves bytes from `tx` onto the line: every byte whose start bit falls before `until_ns`,
  /// starting no earlier than `now_ns` and one byte time after the previous one. Delivered
  /// bytes are appended to `out` in order. Sets tx's line-busy flag as of `until_ns`.
  void pump(ports::host::HostUart& tx, int64_t now_ns, int64_t until_ns,
            std::vector<LineByte>& out);

  /// Sends `n` bytes that a simulated device (not a HostUart) puts on the line at `start_ns`
  /// (or as soon as the line is free), with the same pacing and faults.
  void send_at(const uint8_t* data, size_t n, int64_t start_ns, std::vector<LineByte>& out);

  /// Time one byte occupies the line, ns (10 bits / baud).
  double byte_time_ns() const { return byte_time_ns_; }
  const LineConfig& config() const { return config_; }
  const LineStats& stats() const { return stats_; }

 private:
  bool in_cut(double start_ns, double end_ns) const;
  void transmit(uint8_t b, std::vector<LineByte>& out);

  LineConfig config_;
  double byte_time_ns_;
  double line_free_ns_ = 0.0;  ///< when the line can start the next byte
  Rng rng_;
  uint64_t bits_to_next_error_ = 0;
  LineStats stats_;
};

}  // namespace bluefoot::sim
