#include "run/attitude_metrics.h"

#include <cmath>

namespace bluefoot::sim {

namespace {

Eigen::Vector3d rpy_of(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const double s = std::fmax(-1.0, std::fmin(1.0, -R(2, 0)));
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(s), std::atan2(R(1, 0), R(0, 0))};
}

double wrap(double a) {
  return std::remainder(a, 2.0 * M_PI);
}

}  // namespace

void AttitudeMetrics::add(double t_s, const Eigen::Quaterniond& estimate_WB,
                          const Eigen::Quaterniond& truth_WB) {
  add_rpy(t_s, rpy_of(estimate_WB), rpy_of(truth_WB));
}

void AttitudeMetrics::add_rpy(double t_s, const Eigen::Vector3d& est, const Eigen::Vector3d& tru) {
  if (t_s < skip_s_ || !est.allFinite() || !tru.allFinite()) {
    return;
  }
  const double er = wrap(est.x() - tru.x());
  const double ep = est.y() - tru.y();
  const double e2 = er * er + ep * ep;
  sum_tilt2_ += e2;
  max_tilt_ = std::fmax(max_tilt_, std::sqrt(e2));
  double ey = wrap(est.z() - tru.z());
  if (have_yaw_) {
    ey = last_yaw_err_ + wrap(ey - last_yaw_err_);  // continuous through +-pi
  }
  last_yaw_err_ = ey;
  have_yaw_ = true;
  const double tm = t_s / 60.0;  // minutes
  st_ += tm;
  st2_ += tm * tm;
  sy_ += ey;
  sty_ += tm * ey;
  ++n_;
}

double AttitudeMetrics::attitude_rms_error_rad() const {
  return n_ > 0 ? std::sqrt(sum_tilt2_ / static_cast<double>(n_)) : std::nan("");
}

double AttitudeMetrics::yaw_drift_radpm() const {
  const double n = static_cast<double>(n_);
  const double den = n * st2_ - st_ * st_;
  if (n_ < 2 || !(den > 0.0)) {
    return std::nan("");
  }
  return (n * sty_ - st_ * sy_) / den;
}

}  // namespace bluefoot::sim
