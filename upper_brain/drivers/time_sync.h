// Sensor time stamps mapped to robot time with drift compensation. The URG stamps each scan with
// its own 24-bit millisecond counter; its crystal runs at a slightly different rate from the
// robot's clock (tens of ppm) and each reply reaches the host after a variable delay (USB frames,
// scheduling). Model: t_robot = t_sensor + offset + skew * (t_sensor - t_ref). The skew is the
// least-squares slope of (t_rx - t_sensor) over a sliding window; the offset is the lower envelope
// (the smallest observed delay), since a delay can only be positive (the approach of E. Olson, "A
// passive solution to the sensor synchronization problem", IROS 2010, simplified to a window).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

namespace bluefoot::upper {

/// Unwraps a counter of `bits` bits into a monotonic 64-bit count.
class CounterUnwrapper {
 public:
  explicit CounterUnwrapper(int bits) : mask_((uint64_t{1} << bits) - 1) {}
  uint64_t unwrap(uint32_t raw);
  void reset() { started_ = false; }

 private:
  uint64_t mask_;
  bool started_ = false;
  uint64_t last_raw_ = 0;
  uint64_t total_ = 0;
};

struct TimeSyncConfig {
  double window_s = 60.0;      ///< samples older than this (sensor time) are forgotten
  size_t max_samples = 600;    ///< at 10 Hz: the last minute
  double min_latency_s = 0.0;  ///< known fixed part of the delay (transmission), subtracted
};

class TimeSync {
 public:
  explicit TimeSync(const TimeSyncConfig& config = TimeSyncConfig{}) : config_(config) {}
  /// One pair: the sensor's stamp and the robot time at which the stamped data was received.
  void add(double sensor_s, double received_s);
  /// Robot time of sensor time `sensor_s`; NaN before the first sample.
  double to_robot(double sensor_s) const;
  double skew() const { return skew_; }  ///< robot seconds per sensor second, minus 1
  size_t samples() const { return samples_.size(); }
  void reset();

 private:
  struct Sample {
    double x;  ///< sensor time
    double y;  ///< received - sensor
  };
  void refit();

  TimeSyncConfig config_;
  std::deque<Sample> samples_;
  std::vector<double> xs_, ys_, r_, sorted_;  ///< refit() scratch
  std::vector<char> use_;
  double x_ref_ = 0.0;
  double skew_ = 0.0;
  double offset_ = 0.0;
};

}  // namespace bluefoot::upper
