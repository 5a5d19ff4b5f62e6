// Goal detection and tracking on frames from the ray-cast renderer: a seeded set over lighting
// changes of +-50 % with distractor objects, the hue wrap-around, occlusions.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <random>

#include "vision/goal_tracker.h"
#include "vision/scene_renderer.h"

namespace bluefoot::upper {
namespace {

Eigen::Isometry3d standing_pose(double yaw = 0.0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(Eigen::Vector3d(0, 0, 0.12));
  T.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return T;
}

// Pixel of a world point (the renderer's pinhole model), for checking centroids.
cv::Point2d project(const CameraModel& cam, const Eigen::Isometry3d& T_WB,
                    const Eigen::Vector3d& p) {
  Eigen::Isometry3d T_BC = Eigen::Isometry3d::Identity();
  T_BC.translate(cam.p_BC_m);
  T_BC.rotate(Eigen::AngleAxisd(cam.pitch_down_rad, Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d c = (T_WB * T_BC).inverse() * p;
  const double f = 0.5 * cam.width / std::tan(0.5 * cam.hfov_rad);
  return {0.5 * cam.width - f * c.y() / c.x(), 0.5 * cam.height - f * c.z() / c.x()};
}

Scene random_scene(std::mt19937_64& rng, bool goal) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  Scene s;
  s.has_goal = goal;
  const double x = 0.7 + 1.5 * U(rng);
  s.goal_centre_m = Eigen::Vector3d(x, (U(rng) - 0.5) * 0.8 * x * std::tan(0.45), 0.06);
  // Distractors: blue, green, yellow, grey and brown boxes (brown's hue is close to red's).
  const cv::Vec3b colours[] = {
      {180, 60, 30}, {50, 160, 40}, {40, 200, 220}, {120, 120, 120}, {40, 75, 125}};
  for (int k = 0; k < 3; ++k) {
    SceneBox b;
    b.centre_m = Eigen::Vector3d(0.8 + 2.0 * U(rng), (U(rng) - 0.5) * 2.0, 0.08);
    b.half_m = Eigen::Vector3d(0.06, 0.06 + 0.1 * U(rng), 0.08);
    b.bgr = colours[rng() % 5];
    // Never touching the goal, and never between the camera and it (occlusions are the
    // tracker's test): the detection rate is the detector's, not the scene's.
    const Eigen::Vector2d g = s.goal_centre_m.head<2>(), c = b.centre_m.head<2>();
    const double along = c.dot(g.normalized());
    const double across = std::abs(g.normalized().x() * c.y() - g.normalized().y() * c.x());
    if ((c - g).norm() < 0.35 || (along < g.norm() + 0.2 && across < b.half_m.y() + 0.15)) {
      continue;
    }
    s.boxes.push_back(b);
  }
  return s;
}

TEST(GoalTracking, DetectionAndFalsePositivesOverLighting) {
  std::mt19937_64 rng(11);
  CameraModel cam;
  GoalColour colour;
  cv::Mat img, hsv, mask;
  int shown = 0, found = 0, empty = 0, false_pos = 0;
  double worst_px = 0.0;
  for (int k = 0; k < 300; ++k) {
    const bool goal = k % 3 != 0;
    const Scene s = random_scene(rng, goal);
    RenderOptions opt;
    opt.light_gain = 0.5 + std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    opt.seed = static_cast<uint64_t>(k);
    render_scene(s, cam, standing_pose(), opt, &img);
    const Detection d = detect_goal(img, colour, &hsv, &mask);
    if (goal) {
      ++shown;
      if (d.found) {
        ++found;
        const cv::Point2d truth = project(cam, standing_pose(), s.goal_centre_m);
        worst_px = std::max(worst_px, std::hypot(d.u - truth.x, d.v - truth.y));
      }
    } else {
      ++empty;
      false_pos += d.found;
    }
  }
  std::printf("detected %d of %d, false positives %d of %d, worst centroid error %.1f px\n", found,
              shown, false_pos, empty, worst_px);
  EXPECT_GE(found, shown * 95 / 100) << found << " of " << shown;
  EXPECT_LE(false_pos, empty / 100) << false_pos << " of " << empty;
  EXPECT_LT(worst_px, 12.0);  // the sphere's shading moves the centroid a little
}

TEST(GoalTracking, HueWrapsAroundZero) {
  CameraModel cam;
  cv::Mat img, hsv, mask;
  Scene s;
  s.goal_bgr = cv::Vec3b(60, 20, 200);  // hue ~173: above 170, below 180
  render_scene(s, cam, standing_pose(), RenderOptions{}, &img);
  GoalColour wrap;
  EXPECT_TRUE(detect_goal(img, wrap, &hsv, &mask).found);
  GoalColour no_wrap;  // only [0, 10]: misses the goal's half of red
  no_wrap.hue_low = 0;
  EXPECT_FALSE(detect_goal(img, no_wrap, &hsv, &mask).found);
  s.goal_bgr = cv::Vec3b(20, 45, 200);  // hue ~4
  render_scene(s, cam, standing_pose(), RenderOptions{}, &img);
  EXPECT_TRUE(detect_goal(img, wrap, &hsv, &mask).found);
}

TEST(GoalTracking, KalmanCoastsThroughAnOcclusion) {
  // The robot turns at 0.3 rad/s; a post hides the goal for 8 frames (0.27 s).
  CameraModel cam;
  GoalColour colour;
  GoalTracker tracker;
  cv::Mat img, hsv, mask;
  Scene s;
  s.goal_centre_m = Eigen::Vector3d(1.2, 0.0, 0.06);
  double worst_coast_px = 0.0;
  int coasted = 0;
  for (int k = 0; k < 40; ++k) {
    const double yaw = -0.15 + 0.3 * k / 30.0;
    const bool hidden = k >= 20 && k < 28;
    Detection d;
    if (!hidden) {
      render_scene(s, cam, standing_pose(yaw), RenderOptions{}, &img);
      d = detect_goal(img, colour, &hsv, &mask);
      ASSERT_TRUE(d.found) << k;
    }
    const TrackState t = tracker.update(d);
    ASSERT_TRUE(t.tracking) << k;
    if (hidden) {
      ++coasted;
      const cv::Point2d truth = project(cam, standing_pose(yaw), s.goal_centre_m);
      worst_coast_px = std::max(worst_coast_px, std::hypot(t.u - truth.x, t.v - truth.y));
    }
  }
  EXPECT_EQ(coasted, 8);
  EXPECT_LT(worst_coast_px, 15.0);
  // A longer occlusion ends the track.
  for (int k = 0; k < 20; ++k)
    tracker.update(Detection{});
  EXPECT_FALSE(tracker.state().tracking);
}

TEST(GoalTracking, BadFramesAreRejected) {
  cv::Mat hsv, mask;
  EXPECT_FALSE(detect_goal(cv::Mat(), GoalColour{}, &hsv, &mask).found);
  EXPECT_FALSE(
      detect_goal(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), GoalColour{}, &hsv, &mask).found);
}

TEST(GoalTracking, RendererIsDeterministic) {
  CameraModel cam;
  cv::Mat a, b;
  render_scene(Scene{}, cam, standing_pose(), RenderOptions{}, &a);
  render_scene(Scene{}, cam, standing_pose(), RenderOptions{}, &b);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_EQ(a.cols, 640);
  EXPECT_EQ(a.rows, 480);
}

}  // namespace
}  // namespace bluefoot::upper
