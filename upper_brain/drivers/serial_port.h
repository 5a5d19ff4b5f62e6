// The narrow serial interface the upper brain's drivers talk through: a real port on the ODROID
// (termios_port.h), a pseudo-terminal in the tests, the simulated USB-serial link in SIL.
#pragma once

#include <cstddef>
#include <cstdint>

namespace bluefoot::upper {

class SerialPort {
 public:
  virtual ~SerialPort() = default;
  /// Opens (or re-opens) the device; false if it is not there (yet).
  virtual bool open() = 0;
  virtual void close() = 0;
  virtual bool is_open() const = 0;
  /// Waits at most `timeout_ms` for bytes. Returns the count read (> 0), 0 on timeout, -1 when
  /// the device went away (the port is then closed).
  virtual long read(uint8_t* buf, size_t cap, int timeout_ms) = 0;
  /// Writes all of `data` within `timeout_ms`; false (and the port closed) on failure.
  virtual bool write(const uint8_t* data, size_t n, int timeout_ms) = 0;
  /// Drops bytes received but not yet read.
  virtual void flush_input() = 0;
};

/// Monotonic time in seconds: the steady clock on the robot, simulated time in SIL.
class Clock {
 public:
  virtual ~Clock() = default;
  virtual double now_s() const = 0;
};

/// std::chrono::steady_clock.
class SteadyClock : public Clock {
 public:
  double now_s() const override;
};

/// The reconnect gate both LIDAR drivers use for a device that may be unplugged: opens `port` once
/// `now_s` has reached `*next_open_s`; a failed try is counted in `*open_failures` and the next one
/// waits `period_s`. True when the port opened in this call.
inline bool try_reopen(SerialPort& port, double now_s, double period_s, double* next_open_s,
                       uint64_t* open_failures) {
  if (now_s < *next_open_s) {
    return false;
  }
  if (!port.open()) {
    ++*open_failures;
    *next_open_s = now_s + period_s;
    return false;
  }
  return true;
}

}  // namespace bluefoot::upper
