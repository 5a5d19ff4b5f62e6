// The attitude accuracy of a motion brain run as an ODROID sees it: the bytes the RM48 sends on
// Table 2's RM48 -> ODROID line are decoded (exi StreamDecoder, Rm48ToOdroid) and each packet's
// orientation_rad (the EKF's roll, pitch, yaw) is compared with the simulator's truth at the
// time the packet was sent (AttitudeMetrics: attitude_rms_error_rad, yaw_drift_radpm).
// Truth comes from the world after each physics step (a small ring of recent poses); the
// packet's send time is its batch's utime. The estimate itself is in the LCM log twice: the
// line's bytes (UART_RM48_TO_ODROID) and MOTION_BRAIN.attitude_rad, beside SIM_TRUTH.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <Eigen/Geometry>
#include <lcm/lcm-cpp.hpp>

#include "bluefoot/exi/stream_decoder.h"
#include "bluefoot/lcmt_uart_bytes.hpp"
#include "run/attitude_metrics.h"

namespace bluefoot::sim {

class Simulation;

class AttitudeMonitor {
 public:
  /// Subscribes to the RM48 -> ODROID line of `sim` and samples its truth after each step.
  explicit AttitudeMonitor(Simulation& sim, double skip_s = 2.0);
  ~AttitudeMonitor();
  AttitudeMonitor(const AttitudeMonitor&) = delete;
  AttitudeMonitor& operator=(const AttitudeMonitor&) = delete;

  const AttitudeMetrics& metrics() const { return metrics_; }
  int64_t packets() const { return packets_; }
  const exi::DecoderCounters& decoder_counters() const { return decoder_.counters(); }

 private:
  static void on_frame(void* self, const exi::Frame& frame);
  void on_bytes(const lcm::ReceiveBuffer*, const std::string&, const bluefoot::lcmt_uart_bytes* m);
  /// Truth at `t_us` (the newest pose not after it).
  bool truth_at(int64_t t_us, Eigen::Quaterniond* q) const;

  Simulation& sim_;
  AttitudeMetrics metrics_;
  exi::StreamDecoder decoder_;
  lcm::Subscription* sub_ = nullptr;
  int64_t batch_us_ = 0;
  int64_t packets_ = 0;
  static constexpr int kRing = 64;  ///< 64 ms of poses: the line's latency is a few ms
  std::array<int64_t, kRing> ring_t_{};
  std::array<Eigen::Quaterniond, kRing> ring_q_{};
  int64_t ring_n_ = 0;
};

}  // namespace bluefoot::sim
