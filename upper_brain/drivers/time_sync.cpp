#include "drivers/time_sync.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace bluefoot::upper {

uint64_t CounterUnwrapper::unwrap(uint32_t raw) {
  const uint64_t r = raw & mask_;
  if (!started_) {
    started_ = true;
    total_ = r;
  } else {
    total_ += (r - last_raw_) & mask_;  // forward by the wrapped difference
  }
  last_raw_ = r;
  return total_;
}

void TimeSync::reset() {
  samples_.clear();
  skew_ = 0.0;
  offset_ = 0.0;
}

void TimeSync::add(double sensor_s, double received_s) {
  if (!std::isfinite(sensor_s) || !std::isfinite(received_s)) {
    return;
  }
  if (!samples_.empty() && sensor_s < samples_.back().x) {
    reset();  // the sensor restarted its clock
  }
  samples_.push_back({sensor_s, received_s - config_.min_latency_s - sensor_s});
  while (samples_.size() > config_.max_samples ||
         (samples_.size() > 2 && sensor_s - samples_.front().x > config_.window_s)) {
    samples_.pop_front();
  }
  refit();
}

namespace {

// Least-squares slope of y over x for the samples with `use` set.
bool slope(const std::vector<double>& xs, const std::vector<double>& ys,
           const std::vector<char>& use, double* out) {
  double n = 0.0, mx = 0.0, my = 0.0;
  for (size_t i = 0; i < xs.size(); ++i) {
    if (use[i]) {
      n += 1.0;
      mx += xs[i];
      my += ys[i];
    }
  }
  if (n < 8.0) {
    return false;
  }
  mx /= n;
  my /= n;
  double sxy = 0.0, sxx = 0.0;
  for (size_t i = 0; i < xs.size(); ++i) {
    if (use[i]) {
      sxy += (xs[i] - mx) * (ys[i] - my);
      sxx += (xs[i] - mx) * (xs[i] - mx);
    }
  }
  if (sxx < 1e-6) {
    return false;
  }
  *out = sxy / sxx;
  return true;
}

}  // namespace

void TimeSync::refit() {
  x_ref_ = samples_.back().x;
  const size_t n = samples_.size();
  // Scratch kept between calls: no allocation once the window is full.
  xs_.resize(n);
  ys_.resize(n);
  r_.resize(n);
  use_.assign(n, 1);
  for (size_t i = 0; i < n; ++i) {
    xs_[i] = samples_[i].x - x_ref_;
    ys_[i] = samples_[i].y;
  }
  // Fit the lower edge of the delays, not their mean: a least-squares line, then again through
  // the samples below it (twice), so the skew follows the fastest replies.
  double k = 0.0;
  if (slope(xs_, ys_, use_, &k)) {
    for (int pass = 0; pass < 2; ++pass) {
      for (size_t i = 0; i < n; ++i) {
        r_[i] = ys_[i] - k * xs_[i];
      }
      sorted_ = r_;
      std::nth_element(sorted_.begin(), sorted_.begin() + static_cast<long>(n / 4), sorted_.end());
      const double q = sorted_[n / 4];
      for (size_t i = 0; i < n; ++i) {
        use_[i] = r_[i] <= q;
      }
      double k2;
      if (slope(xs_, ys_, use_, &k2)) {
        k = k2;
      }
    }
  }
  // Clocks of real crystals differ by < 1000 ppm; a larger slope is jitter, not drift.
  skew_ = std::clamp(k, -1e-3, 1e-3);
  offset_ = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {
    offset_ = std::min(offset_, ys_[i] - skew_ * xs_[i]);
  }
}

double TimeSync::to_robot(double sensor_s) const {
  if (samples_.empty()) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return sensor_s + offset_ + skew_ * (sensor_s - x_ref_);
}

}  // namespace bluefoot::upper
