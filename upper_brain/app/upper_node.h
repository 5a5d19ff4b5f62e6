// The upper brain's composition: state packets -> pose history, LIDAR scans -> terrain map,
// camera frames -> goal track; each control period a command (gait velocity, turn rate and
// footholds, Table 8). No I/O here: upper_main.cpp wires ports, LCM and files to it.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "link/rm48_link.h"
#include "nav/foothold_cost.h"
#include "nav/foothold_surface.h"
#include "nav/grid_planner.h"
#include "nav/potential_field.h"
#include "terrain/foot_height_correction.h"
#include "terrain/terrain_mapper.h"
#include "vision/goal_tracker.h"
#include "vision/scene_renderer.h"

namespace bluefoot::upper {

struct UpperNodeConfig {
  ProjectionModel projection;
  ElevationMapConfig map;
  FootholdModel foothold;
  /// Footholds on the MLS surface (nav/foothold_surface.h); false: each foot window's own plane.
  bool foothold_on_surface = true;
  SurfaceConfig surface;
  PotentialFieldModel nav;
  GridPlannerModel planner;
  bool use_planner = true;  ///< the global layer under the field (nav/grid_planner.h)
  int plan_every_commands = 5;
  /// No walking command before the state stream is this old: the motion brain stands up and the
  /// EKF's attitude settles first (stand_up_s + settle_s of the motion brain, about 2.5 s).
  double start_delay_s = 3.0;
  /// Re-head the RM48's odometry steps with the EKF yaw (see on_state).
  bool reheaded_odometry = true;
  /// Hold the odometry's trunk height to the map through the stance feet
  /// (terrain/foot_height_correction.h).
  bool foot_height_correction = true;
  FootHeightConfig foot_height;
  GoalColour colour;
  TrackerConfig tracker;
  CameraModel camera;
  double goal_radius_m = 0.06;      ///< size of the coloured goal (range from its image)
  double standing_height_m = 0.12;  ///< trunk above the ground it stands on
  double obstacle_height_m = 0.06;  ///< higher than a step the gait can take: an obstacle
  double step_period_s = 0.5;       ///< footholds are planned this far ahead
  /// Send the planned footholds in Table 8 (the RM48 adopts them, docs/gait.md "Given
  /// footholds"). Off: the plan (v x step_period_s ahead of the current foot) trails the RM48's
  /// own touch-down by ~2 cm at 0.1 m/s and ignores turning; adopted, it cost nav seed 1 its goal
  /// and the 10 seeds half their SPL (docs/upper_brain.md). Planned either way (stats, CPU).
  bool send_footholds = false;
  std::optional<Eigen::Vector2d> goal_W;  ///< a known goal (odometry frame), the mission
  /// Camera sightings nearer than this correct the goal estimate (farther, the range from the
  /// blob's size is too coarse: a 6 cm ball is a few rendered pixels across at 2 m).
  double camera_trust_range_m = 1.3;
  double camera_gain = 0.2;  ///< per sighting, toward the camera's goal position
};

struct NodeStats {
  uint64_t states = 0, scans = 0, frames = 0, detections = 0, commands = 0, footholds = 0;
  uint64_t plans = 0, plans_failed = 0;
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
  const FootHeightCorrection& foot_height() const { return foot_height_; }
  const NodeStats& stats() const { return stats_; }
  const TrackState& track() const { return track_; }
  bool have_pose() const { return poses_.size() > 0; }
  /// The last navigation command (at_goal, escaping).
  const NavCommand& navigation() const { return nav_cmd_; }
  const PlanResult& plan() const { return plan_; }
  const GridPlanner& planner() const { return planner_; }
  /// The goal in the odometry frame: the mission point, corrected by the camera's sightings.
  const std::optional<Eigen::Vector2d>& goal_estimate() const { return goal_est_W_; }
  /// The latest trunk estimate: x, y (odometry frame) and yaw.
  Eigen::Vector3d pose_xy_yaw() const;

 private:
  std::optional<Eigen::Vector2d> goal_in_body() const;
  std::optional<Eigen::Vector2d> camera_goal_in_body() const;
  double yaw() const;
  std::vector<Eigen::Vector2d> obstacles_in_body() const;
  /// The four footholds (Table 8 order) for the coming step; false unless all four were found.
  bool plan_footholds(const TrunkPose& p, double forward_mps, std::array<float, 12>* out) const;

  UpperNodeConfig config_;
  PoseHistory poses_;
  TerrainMapper mapper_;
  FootHeightCorrection foot_height_;
  PotentialField nav_;
  GoalTracker tracker_;
  TrackState track_;
  cv::Mat hsv_, mask_;
  StateSample last_state_;
  double goal_area_px_ = 0.0;
  std::optional<Eigen::Vector2d> goal_est_W_;
  NavCommand nav_cmd_;
  GridPlanner planner_;
  PlanResult plan_;
  uint64_t plans_ = 0;
  double first_state_s_ = -1.0;
  // Dead reckoning: the RM48's open-loop odometry turns with the commanded yaw rate; its steps
  // are re-headed here with the EKF's yaw (which follows the real turn).
  bool have_odom_ = false;
  Eigen::Vector2d last_odom_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d position_ = Eigen::Vector2d::Zero();
  NodeStats stats_;
  std::array<float, 12> footholds_{};
  bool have_footholds_ = false;
  uint64_t footholds_at_scans_ = 0;  ///< stats_.scans when they were planned
};

}  // namespace bluefoot::upper
