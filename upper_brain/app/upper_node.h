// The upper brain's composition: state packets -> pose history, LIDAR scans -> terrain map,
// camera frames -> goal track; each control period a command (gait velocity, turn rate and
// footholds, Table 8). No I/O here: upper_main.cpp wires ports, LCM and files to it.
#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "link/rm48_link.h"
#include "nav/foothold_cost.h"
#include "nav/potential_field.h"
#include "terrain/terrain_mapper.h"
#include "vision/goal_tracker.h"
#include "vision/scene_renderer.h"

namespace bluefoot::upper {

struct UpperNodeConfig {
  ProjectionModel projection;
  ElevationMapConfig map;
  FootholdModel foothold;
  PotentialFieldModel nav;
  GoalColour colour;
  TrackerConfig tracker;
  CameraModel camera;
  double goal_radius_m = 0.06;            ///< size of the coloured goal (range from its image)
  double standing_height_m = 0.12;        ///< trunk above the ground it stands on
  double obstacle_height_m = 0.06;        ///< higher than a step the gait can take: an obstacle
  double step_period_s = 0.5;             ///< footholds are planned this far ahead
  std::optional<Eigen::Vector2d> goal_W;  ///< a known goal (world), used when none is tracked
};

struct NodeStats {
  uint64_t states = 0, scans = 0, frames = 0, detections = 0, commands = 0, footholds = 0;
  double fuse_s = 0.0;  ///< CPU seconds in scan fusion
  double vision_s = 0.0;
};

class UpperNode {
 public:
  explicit UpperNode(const UpperNodeConfig& config);
  void on_state(const StateSample& s);
  void on_scan(const ScanView& scan);
  void on_frame(const cv::Mat& bgr);
  /// The command for this control period.
  UpperCommand command(double dt_s);
  const TerrainMapper& mapper() const { return mapper_; }
  const NodeStats& stats() const { return stats_; }
  const TrackState& track() const { return track_; }
  bool have_pose() const { return poses_.size() > 0; }

 private:
  std::optional<Eigen::Vector2d> goal_in_body() const;
  std::vector<Eigen::Vector2d> obstacles_in_body() const;

  UpperNodeConfig config_;
  PoseHistory poses_;
  TerrainMapper mapper_;
  PotentialField nav_;
  GoalTracker tracker_;
  TrackState track_;
  cv::Mat hsv_, mask_;
  StateSample last_state_;
  double goal_area_px_ = 0.0;
  NodeStats stats_;
};

}  // namespace bluefoot::upper
