// Run metrics of the summary (tools/bluefoot sim --json): travel along and across the commanded
// heading, trunk roll/pitch relative to the ground's base orientation, falls, lowest trunk height.
#pragma once

#include <cstdint>

#include <Eigen/Geometry>

#include "bluefoot/lcmt_run_metrics.hpp"
#include "world/world.h"

namespace bluefoot::sim {

/// Roll, pitch, yaw (ZYX) of rotation R, rad.
Eigen::Vector3d rpy_from_rotation(const Eigen::Matrix3d& R);

class RunMetrics {
 public:
  /// `heading_W` the commanded heading (unit, horizontal in the ground's base frame).
  RunMetrics(const World& world, const Eigen::Vector3d& heading_W, double fall_height_m);
  /// Samples the world; `active` false (sitting, standing up) excludes attitude and height.
  void sample(const World& world, bool active);
  bluefoot::lcmt_run_metrics message(int64_t utime, double sim_time_s, uint64_t seed) const;
  /// Samples taken while `active` (standing): 0 means attitude and height were never measured.
  int64_t active_samples() const { return n_; }
  /// Trunk origin above the ground below it (along the slope's normal on a slope), m.
  static double trunk_height(const World& world);

  double distance_m = 0.0;
  double lateral_drift_m = 0.0;
  double rms_roll_rad = 0.0, rms_pitch_rad = 0.0;
  double peak_roll_rad = 0.0, peak_pitch_rad = 0.0;
  int32_t falls = 0;
  double min_trunk_height_m = 0.0;

 private:
  Eigen::Matrix3d base_;
  Eigen::Vector3d p0_, heading_, lateral_;
  double fall_height_m_;
  double sum_roll2_ = 0.0, sum_pitch2_ = 0.0;
  int64_t n_ = 0;
  bool fallen_ = false;
  bool have_height_ = false;
};

}  // namespace bluefoot::sim
