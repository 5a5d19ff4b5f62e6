#include "vision/goal_tracker.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <vector>

namespace bluefoot::upper {

Detection detect_goal(const cv::Mat& bgr, const GoalColour& c, cv::Mat* hsv, cv::Mat* mask) {
  Detection d;
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    return d;
  }
  cv::cvtColor(bgr, *hsv, cv::COLOR_BGR2HSV);
  if (c.hue_low <= c.hue_high) {
    cv::inRange(*hsv, cv::Scalar(c.hue_low, c.sat_min, c.val_min), cv::Scalar(c.hue_high, 255, 255),
                *mask);
  } else {
    // Wrap-around: [low, 179] or [0, high].
    cv::Mat upper;
    cv::inRange(*hsv, cv::Scalar(c.hue_low, c.sat_min, c.val_min), cv::Scalar(179, 255, 255),
                upper);
    cv::inRange(*hsv, cv::Scalar(0, c.sat_min, c.val_min), cv::Scalar(c.hue_high, 255, 255), *mask);
    cv::bitwise_or(*mask, upper, *mask);
  }
  const cv::Mat k = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(c.morph_px, c.morph_px));
  cv::morphologyEx(*mask, *mask, cv::MORPH_OPEN, k);
  cv::morphologyEx(*mask, *mask, cv::MORPH_CLOSE, k);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(*mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  double best = 0.0;
  for (const auto& ct : contours) {
    const cv::Moments m = cv::moments(ct);
    if (m.m00 < c.min_area_px || m.m00 <= best) {
      continue;
    }
    const double perim = cv::arcLength(ct, true);
    const double circ = perim > 0.0 ? 4.0 * M_PI * m.m00 / (perim * perim) : 0.0;
    if (circ < c.min_circularity) {
      continue;
    }
    best = m.m00;
    d.found = true;
    d.u = m.m10 / m.m00;
    d.v = m.m01 / m.m00;
    d.area_px = m.m00;
    d.circularity = circ;
  }
  return d;
}

GoalTracker::GoalTracker(const TrackerConfig& config) : config_(config), kf_(4, 2, 0, CV_64F) {
  const double dt = config_.frame_dt_s;
  kf_.transitionMatrix =
      (cv::Mat_<double>(4, 4) << 1, 0, dt, 0, 0, 1, 0, dt, 0, 0, 1, 0, 0, 0, 0, 1);
  kf_.measurementMatrix = (cv::Mat_<double>(2, 4) << 1, 0, 0, 0, 0, 1, 0, 0);
  // Piecewise-constant white acceleration (Bar-Shalom): Q = G G^T q^2, G = [dt^2/2, dt].
  const double q = config_.process_noise_px * config_.process_noise_px;
  const double a = dt * dt * dt * dt / 4, b = dt * dt * dt / 2, cc = dt * dt;
  kf_.processNoiseCov =
      (cv::Mat_<double>(4, 4) << a, 0, b, 0, 0, a, 0, b, b, 0, cc, 0, 0, b, 0, cc) * q;
  kf_.measurementNoiseCov =
      cv::Mat::eye(2, 2, CV_64F) * config_.measurement_noise_px * config_.measurement_noise_px;
}

void GoalTracker::start(const Detection& d) {
  kf_.statePost = (cv::Mat_<double>(4, 1) << d.u, d.v, 0, 0);
  kf_.errorCovPost = cv::Mat::diag((cv::Mat_<double>(4, 1) << 25, 25, 1e4, 1e4));
  state_.tracking = true;
  state_.coasted = 0;
  state_.u = d.u;
  state_.v = d.v;
}

TrackState GoalTracker::update(const Detection& d) {
  state_.measured = d.found;
  if (!state_.tracking) {
    if (d.found) {
      start(d);
    }
    return state_;
  }
  const cv::Mat pred = kf_.predict();
  const double pu = pred.at<double>(0), pv = pred.at<double>(1);
  if (d.found && std::hypot(d.u - pu, d.v - pv) <= config_.gate_px) {
    const cv::Mat est = kf_.correct((cv::Mat_<double>(2, 1) << d.u, d.v));
    state_.u = est.at<double>(0);
    state_.v = est.at<double>(1);
    state_.coasted = 0;
  } else if (d.found) {
    start(d);  // a jump larger than the gate: a new track
  } else {
    // Occluded: coast on the prediction (statePost = statePre for the next predict()).
    kf_.statePre.copyTo(kf_.statePost);
    kf_.errorCovPre.copyTo(kf_.errorCovPost);
    state_.u = pu;
    state_.v = pv;
    if (++state_.coasted > config_.max_coast_frames) {
      state_.tracking = false;
    }
  }
  return state_;
}

}  // namespace bluefoot::upper
