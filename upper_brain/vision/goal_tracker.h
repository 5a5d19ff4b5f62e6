// Goal tracking on camera frames (thesis 6.1.2): HSV thresholds with hue wrap-around (a red goal's
// hue straddles OpenCV's 0/180), morphological opening and closing, external contours, the
// largest blob's moments (centroid, area, circularity), and a constant-velocity Kalman filter
// (cv::KalmanFilter) in image coordinates that coasts through short occlusions.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/video/tracking.hpp>

namespace bluefoot::upper {

struct GoalColour {
  int hue_low = 170;  ///< OpenCV hue 0..179; low > high means the range wraps through 0
  int hue_high = 6;   ///< brown (hue ~12) stays out
  int sat_min = 110;
  int val_min = 40;
  double min_area_px = 150.0;     ///< at 640 x 480
  double min_circularity = 0.55;  ///< 4 pi A / P^2 (a disc is 1)
  int morph_px = 5;               ///< structuring element of the opening/closing
};

struct Detection {
  bool found = false;
  double u = 0.0, v = 0.0;  ///< centroid, pixels
  double area_px = 0.0;
  double circularity = 0.0;
};

/// One frame's detection. `hsv`, `mask` are scratch images the caller keeps between frames.
Detection detect_goal(const cv::Mat& bgr, const GoalColour& colour, cv::Mat* hsv, cv::Mat* mask);

struct TrackerConfig {
  double frame_dt_s = 1.0 / 30.0;
  double process_noise_px = 40.0;  ///< acceleration, px/s^2 (robot turning)
  double measurement_noise_px = 3.0;
  int max_coast_frames = 15;  ///< 0.5 s of occlusion at 30 fps
  double gate_px = 80.0;      ///< a detection farther from the prediction starts anew
};

struct TrackState {
  bool tracking = false;
  bool measured = false;    ///< this frame had a detection
  int coasted = 0;          ///< frames predicted without a detection
  double u = 0.0, v = 0.0;  ///< filtered position, pixels
};

class GoalTracker {
 public:
  explicit GoalTracker(const TrackerConfig& config = TrackerConfig{});
  TrackState update(const Detection& d);
  const TrackState& state() const { return state_; }

 private:
  void start(const Detection& d);
  TrackerConfig config_;
  cv::KalmanFilter kf_;
  TrackState state_;
};

}  // namespace bluefoot::upper
