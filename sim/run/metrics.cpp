#include "run/metrics.h"

#include <algorithm>
#include <cmath>

namespace bluefoot::sim {

Eigen::Vector3d rpy_from_rotation(const Eigen::Matrix3d& R) {
  return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), -std::asin(std::clamp(R(2, 0), -1.0, 1.0)),
                         std::atan2(R(1, 0), R(0, 0)));
}

RunMetrics::RunMetrics(const World& world, const Eigen::Vector3d& heading_W, double fall_height_m)
    : base_(world.terrain().base_rotation()),
      p0_(world.trunk_pose().translation()),
      heading_(heading_W.normalized()),
      fall_height_m_(fall_height_m) {
  const Eigen::Vector3d up = base_.col(2);
  lateral_ = up.cross(heading_).normalized();
}

double RunMetrics::trunk_height(const World& world) {
  const Eigen::Vector3d p = world.trunk_pose().translation();
  const double dz = p.z() - world.terrain().height_at(p.x(), p.y());
  return dz * world.terrain().base_rotation()(2, 2);  // along the normal on a slope
}

void RunMetrics::sample(const World& world, bool active) {
  const Pose T = world.trunk_pose();
  const Eigen::Vector3d d = T.translation() - p0_;
  distance_m = d.dot(heading_);
  lateral_drift_m = d.dot(lateral_);
  if (!active) {
    return;
  }
  const Eigen::Vector3d rpy = rpy_from_rotation(base_.transpose() * T.linear());
  sum_roll2_ += rpy.x() * rpy.x();
  sum_pitch2_ += rpy.y() * rpy.y();
  ++n_;
  rms_roll_rad = std::sqrt(sum_roll2_ / static_cast<double>(n_));
  rms_pitch_rad = std::sqrt(sum_pitch2_ / static_cast<double>(n_));
  peak_roll_rad = std::max(peak_roll_rad, std::fabs(rpy.x()));
  peak_pitch_rad = std::max(peak_pitch_rad, std::fabs(rpy.y()));
  const double h = trunk_height(world);
  min_trunk_height_m = have_height_ ? std::min(min_trunk_height_m, h) : h;
  have_height_ = true;
  // A fall: trunk low or tipped past 0.8 rad from the ground's normal; counted once until the
  // robot is up again.
  const double tilt = std::acos(std::clamp((base_.col(2)).dot(T.linear().col(2)), -1.0, 1.0));
  const bool down = h < fall_height_m_ || tilt > 0.8;
  if (down && !fallen_) {
    ++falls;
  }
  if (down) {
    fallen_ = true;
  } else if (h > 1.2 * fall_height_m_ && tilt < 0.5) {
    fallen_ = false;
  }
}

bluefoot::lcmt_run_metrics RunMetrics::message(int64_t utime, double sim_time_s,
                                               uint64_t seed) const {
  bluefoot::lcmt_run_metrics m;
  m.utime = utime;
  m.sim_time_s = sim_time_s;
  m.distance_m = distance_m;
  m.mean_speed_mps = sim_time_s > 0.0 ? distance_m / sim_time_s : 0.0;
  m.lateral_drift_m = lateral_drift_m;
  m.rms_roll_rad = rms_roll_rad;
  m.rms_pitch_rad = rms_pitch_rad;
  m.peak_roll_rad = peak_roll_rad;
  m.peak_pitch_rad = peak_pitch_rad;
  m.falls = falls;
  m.min_trunk_height_m = min_trunk_height_m;
  m.seed = static_cast<int64_t>(seed);
  return m;
}

}  // namespace bluefoot::sim
