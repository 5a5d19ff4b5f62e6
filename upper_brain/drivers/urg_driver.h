// The Hokuyo URG-04LX driver: SCIP 1.1 -> 2.0 switch at start-up, then continuous MD scans with
// 3-character encoding, over any SerialPort. Every read has a timeout; a sensor that stops talking
// (no scan for scan_timeout_s) or a port that goes away is closed and re-opened every
// reopen_period_s, so a sensor that comes back streams again within 2 s. Scan stamps (the sensor's
// 24-bit ms counter) are mapped to robot time through TimeSync (drift-compensated).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "drivers/scip_parser.h"
#include "drivers/serial_port.h"
#include "drivers/time_sync.h"

namespace bluefoot::upper {

struct UrgDriverConfig {
  int first_step = 44;        ///< URG-04LX AMIN
  int last_step = 725;        ///< AMAX
  int front_step = 384;       ///< AFRT: the step along sensor x
  int steps_per_turn = 1024;  ///< ARES
  int cluster = 1;
  double scan_period_s = 0.1;    ///< 600 rpm
  int read_timeout_ms = 50;      ///< every read waits at most this long
  double reply_timeout_s = 0.5;  ///< for the replies to SCIP2.0 and MD
  double scan_timeout_s = 0.5;   ///< five lost scans: the sensor is gone
  double reopen_period_s = 0.2;  ///< how often a missing port is tried again
  double min_latency_s = 0.0;    ///< fixed delay from stamp to receipt (TimeSync)
  uint32_t range_min_mm = 20;    ///< DMIN: smaller values are error codes
};

/// One scan in robot time; beam i was measured at t_first_beam_s + i * time_increment_s.
struct UrgScan {
  double t_first_beam_s = 0.0;  ///< robot time (TimeSync) of the first beam
  double time_increment_s = 0.0;
  double t_received_s = 0.0;   ///< robot time the last byte arrived
  uint32_t sensor_ms = 0;      ///< raw 24-bit stamp
  double angle_min_rad = 0.0;  ///< of beam 0 from sensor x, counter-clockwise
  double angle_increment_rad = 0.0;
  std::vector<float> ranges_m;      ///< 0 where the sensor sent an error code
  std::vector<uint8_t> error_code;  ///< the code (< 20) where ranges_m is 0, else 0
};

struct UrgDriverCounters {
  uint64_t opens = 0;  ///< successful opens
  uint64_t open_failures = 0;
  uint64_t port_lost = 0;  ///< read/write said the device went away
  uint64_t reply_timeouts = 0;
  uint64_t scan_timeouts = 0;
  uint64_t bad_status = 0;     ///< a reply with an error status
  uint64_t ignored_scans = 0;  ///< before our MD was acknowledged, or of another extent/cluster
  uint64_t scans = 0;
};

class UrgDriver {
 public:
  enum class State { kClosed, kSwitching, kStarting, kStreaming };

  UrgDriver(SerialPort& port, const Clock& clock, const UrgDriverConfig& config = {});
  /// One bounded step (at most one read of read_timeout_ms): connects, handshakes, parses.
  /// True when `out` holds a new scan.
  bool poll(UrgScan* out);
  State state() const { return state_; }
  const UrgDriverCounters& counters() const { return counters_; }
  const ScipCounters& parser_counters() const { return parser_.counters(); }
  const TimeSync& time_sync() const { return sync_; }
  /// Stops the scans (QT) and closes the port.
  void stop();
  /// The MD command this driver sends.
  std::string md_command() const;

 private:
  bool send(const std::string& s, double now);
  void lost(double now);
  bool handle_reply(const ScipReply& r, double now);
  bool make_scan(const ScipScan& s, double now, UrgScan* out);

  SerialPort& port_;
  const Clock& clock_;
  UrgDriverConfig config_;
  ScipParser parser_;
  TimeSync sync_;
  CounterUnwrapper unwrap_{24};
  State state_ = State::kClosed;
  double next_open_s_ = 0.0;
  double deadline_s_ = 0.0;
  double last_scan_s_ = 0.0;
  int retries_ = 0;
  std::vector<uint8_t> buf_;
  size_t buf_at_ = 0, buf_len_ = 0;
  UrgDriverCounters counters_;
};

const char* to_string(UrgDriver::State s);

}  // namespace bluefoot::upper
