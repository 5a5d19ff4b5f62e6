// The Neato XV-11 / Piccolo PLDS driver over any SerialPort (115 200 baud, 8N1; the sensor only
// talks, it takes no commands). Bytes go through Xv11Parser (checksum, resync, flags); the driver
// turns its turns into 360-beam scans in robot time, refuses turns the head made outside the valid
// speed range or with too few packets (counted), puts a timeout on every read and re-opens a port
// that went away or fell silent every reopen_period_s, so a sensor that comes back streams again
// within 2 s.
//
// Time: the sensor sends no time stamp. Its own clock shows in the speed it reports: between two
// packets the head turned (index difference x 4 deg), which took 4 deg / (6 rpm) seconds of
// sensor time. The driver integrates that into a sensor time axis and maps it to robot time with
// TimeSync (drift-compensated lower envelope of the delays), one sample per turn: the packet of
// the turn that arrived with the least delay. A packet leaves the sensor once its fourth reading is
// taken and needs 22 byte times on the line (the fixed part of the delay).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "drivers/serial_port.h"
#include "drivers/time_sync.h"
#include "drivers/xv11_parser.h"

namespace bluefoot::upper {

struct Xv11DriverConfig {
  int baud = 115200;       ///< the PLDS line rate (for byte times; the port is opened at it)
  double min_rpm = 180.0;  ///< valid speed range (docs/upper_brain.md, "XV-11")
  double max_rpm = 349.0;
  int min_packets = 45;          ///< a turn with fewer packets (half lost) is refused
  int read_timeout_ms = 50;      ///< every read waits at most this long
  double data_timeout_s = 0.5;   ///< no packet for this long: the sensor is gone, re-open
  double reopen_period_s = 0.2;  ///< how often a missing port is tried again
  double max_gap_s = 0.5;        ///< packets further apart restart the sensor time axis
};

/// One turn in robot time; reading i (angle i deg in the head's turning direction from the
/// sensor's index mark) was measured at t_first_beam_s + i * time_increment_s.
struct Xv11Scan {
  double t_first_beam_s = 0.0;  ///< robot time (TimeSync) of reading 0
  double time_increment_s = 0.0;
  double t_received_s = 0.0;  ///< robot time the turn's last packet arrived
  double rpm = 0.0;           ///< mean reported speed of the turn
  int packets = 0;            ///< of 90
  double angle_increment_rad = M_PI / 180.0;
  /// 0 unless flag is kValid: weak readings stay out of mapping (their distance is in
  /// distance_mm). ScanView{ranges_m.data(), 360, 0, angle_increment_rad, t_first_beam_s,
  /// time_increment_s} feeds the terrain.
  std::array<float, 360> ranges_m{};
  std::array<uint16_t, 360> distance_mm{};  ///< as sent, for kValid and kWeak; else 0
  std::array<Xv11Flag, 360> flag{};
  std::array<uint16_t, 360> strength{};
};

struct Xv11DriverCounters {
  uint64_t opens = 0;  ///< successful opens
  uint64_t open_failures = 0;
  uint64_t port_lost = 0;           ///< a read said the device went away
  uint64_t data_timeouts = 0;       ///< no packet for data_timeout_s
  uint64_t speed_refused = 0;       ///< turns whose mean speed was outside min_rpm..max_rpm
  uint64_t incomplete_refused = 0;  ///< turns with fewer than min_packets packets
  uint64_t time_restarts = 0;       ///< sensor time axis restarted (gap, stalled head)
  uint64_t scans = 0;
};

class Xv11Driver {
 public:
  enum class State { kClosed, kStreaming };

  Xv11Driver(SerialPort& port, const Clock& clock, const Xv11DriverConfig& config = {});
  /// One bounded step (at most one read of read_timeout_ms): connects, reads, parses.
  /// True when `out` holds a new scan.
  bool poll(Xv11Scan* out);
  State state() const { return state_; }
  const Xv11DriverCounters& counters() const { return counters_; }
  const Xv11Counters& parser_counters() const { return parser_.counters(); }
  const TimeSync& time_sync() const { return sync_; }
  void stop();
  /// The fixed part of a packet's delay: 22 bytes of 10 bits at `baud`.
  double packet_latency_s() const;

 private:
  struct TurnTiming {
    bool started = false;
    double start_sensor_s = 0.0;  ///< sensor time of reading 0
    double best_sensor_s = 0.0;   ///< the packet with the least delay
    double best_received_s = 0.0;
    double best_delay_s = HUGE_VAL;
  };
  void on_packet(double received_s);
  bool finish_turn(double now, Xv11Scan* out);
  void lost(double now, bool timeout);

  SerialPort& port_;
  const Clock& clock_;
  Xv11DriverConfig config_;
  Xv11Parser parser_;
  TimeSync sync_;
  State state_ = State::kClosed;
  double next_open_s_ = 0.0;
  double last_packet_s_ = 0.0;
  // The sensor time axis: the last packet's index, speed and sensor time (its fourth reading).
  bool axis_ = false;
  int axis_index_ = 0;
  double axis_rpm_ = 0.0;
  double axis_sensor_s_ = 0.0;
  TurnTiming current_, closed_;
  std::vector<uint8_t> buf_;
  size_t buf_at_ = 0, buf_len_ = 0;
  double read_at_s_ = 0.0;
  Xv11DriverCounters counters_;
};

const char* to_string(Xv11Driver::State s);

}  // namespace bluefoot::upper
