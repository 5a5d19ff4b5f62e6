// Accuracy of an attitude estimate against the simulator's truth, for `sim --json` and the SIL
// tests: attitude_rms_error_rad (roll and pitch together: sqrt(mean(e_roll^2 + e_pitch^2)))
// and yaw_drift_radpm (the least-squares slope of the yaw error over time, rad per minute),
// both over the pairs after the first `skip_s` seconds (2 s: the stand-up start).
#pragma once

#include <cstdint>

#include <Eigen/Geometry>

namespace bluefoot::sim {

class AttitudeMetrics {
 public:
  explicit AttitudeMetrics(double skip_s = 2.0) : skip_s_(skip_s) {}
  /// One estimate/truth pair at time t_s (rotations of the body into the world, z up).
  void add(double t_s, const Eigen::Quaterniond& estimate_WB, const Eigen::Quaterniond& truth_WB);
  /// One pair as ZYX angles (roll, pitch, yaw) [rad].
  void add_rpy(double t_s, const Eigen::Vector3d& estimate_rpy, const Eigen::Vector3d& truth_rpy);

  int64_t samples() const { return n_; }
  double attitude_rms_error_rad() const;
  double yaw_drift_radpm() const;
  double max_tilt_error_rad() const { return max_tilt_; }

 private:
  double skip_s_;
  int64_t n_ = 0;
  double sum_tilt2_ = 0.0, max_tilt_ = 0.0;
  // Running sums of the yaw-error line fit; the error is unwrapped against the previous one.
  double st_ = 0.0, st2_ = 0.0, sy_ = 0.0, sty_ = 0.0;
  double last_yaw_err_ = 0.0;
  bool have_yaw_ = false;
};

}  // namespace bluefoot::sim
