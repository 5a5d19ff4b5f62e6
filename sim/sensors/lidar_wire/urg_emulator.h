// A Hokuyo URG-04LX as its host sees it on the serial line: SCIP 1.1 after power-up, SCIP 2.0 after
// "SCIP2.0", then BM/QT/RS and the MD/GD range commands with 3-character encoding (hardware facts
// in docs/upper_brain.md). Bytes in from the host (`receive`), bytes out to the host (`transmit`);
// the owner calls `sweep()` each time the mirror completes a turn (every 100 ms) with the ranges it
// measured. No clock, no thread, no I/O: the pty tests and the simulator both drive it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

namespace bluefoot::lidar_wire {

/// URG-04LX geometry (SCIP "PP": AMIN, AMAX, AFRT, ARES, DMIN, DMAX).
struct UrgGeometry {
  int first_step = 44;           ///< AMIN
  int last_step = 725;           ///< AMAX
  int front_step = 384;          ///< AFRT: the step along sensor x
  int steps_per_turn = 1024;     ///< ARES
  uint32_t range_min_mm = 20;    ///< DMIN; smaller values are error codes
  uint32_t range_max_mm = 5600;  ///< DMAX
  int beams() const { return last_step - first_step + 1; }
};

class UrgEmulator {
 public:
  explicit UrgEmulator(const UrgGeometry& geometry = UrgGeometry{}, bool start_in_scip11 = true);

  /// Bytes the host wrote.
  void receive(const uint8_t* data, size_t n);
  /// One completed sweep: `ranges_m[i]` for step first_step + i (0 = no return), sensor clock
  /// `sensor_time_ms` (24-bit counter, wraps). Queues the MD/GD replies that wait for it.
  void sweep(const float* ranges_m, size_t n, uint32_t sensor_time_ms);
  /// Moves up to `cap` pending bytes to `out`; returns how many.
  size_t transmit(uint8_t* out, size_t cap);
  size_t pending() const { return out_.size(); }

  bool scip2() const { return scip2_; }
  bool laser_on() const { return laser_on_; }
  bool streaming() const { return md_active_; }
  const UrgGeometry& geometry() const { return geometry_; }
  /// The value a range becomes on the wire: mm, or error code 1 (no echo) below DMIN/above DMAX.
  static uint32_t wire_value(float range_m, const UrgGeometry& g);

 private:
  struct RangeRequest {
    bool continuous = false;
    std::string echo_head;  ///< "MDssssEEEEcci" or "GDssssEEEEcc"
    int start = 0, end = 0, cluster = 1, interval = 0;
    int remaining = 0;  ///< MD scans still to send; 0 = unlimited
    bool unlimited = true;
    int skip = 0;  ///< MD: sweeps to skip before the next one sent
  };

  void command(const std::string& line);
  void reply(const std::string& echo, const std::string& status, const std::string& body = "");
  bool parse_range_command(const std::string& line, bool md, RangeRequest* r, std::string* status);
  void send_scan(const RangeRequest& r, const std::string& echo, const std::string& status,
                 const float* ranges_m, size_t n, uint32_t sensor_time_ms);
  void put(const std::string& s);

  UrgGeometry geometry_;
  bool scip2_;
  bool laser_on_ = false;
  bool md_active_ = false;
  RangeRequest md_;
  std::vector<RangeRequest> gd_waiting_;
  std::string line_;
  bool line_overflow_ = false;
  std::deque<uint8_t> out_;
};

}  // namespace bluefoot::lidar_wire
