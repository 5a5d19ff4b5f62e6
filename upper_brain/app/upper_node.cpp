#include "app/upper_node.h"

#include <ctime>

#include <cmath>

namespace bluefoot::upper {

namespace {
double cpu_s() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

UpperNode::UpperNode(const UpperNodeConfig& config)
    : config_(config),
      mapper_(config.projection, config.map),
      foot_height_(config.foot_height),
      nav_(config.nav),
      tracker_(config.tracker),
      goal_est_W_(config.goal_W),
      planner_(config.planner) {}

double UpperNode::yaw() const {
  const TrunkPose& p = poses_.latest();
  return std::atan2(2.0 * (p.q_WB.w() * p.q_WB.z() + p.q_WB.x() * p.q_WB.y()),
                    1.0 - 2.0 * (p.q_WB.y() * p.q_WB.y() + p.q_WB.z() * p.q_WB.z()));
}

Eigen::Vector3d UpperNode::pose_xy_yaw() const {
  if (poses_.size() == 0) {
    return Eigen::Vector3d::Zero();
  }
  const TrunkPose& p = poses_.latest();
  return Eigen::Vector3d(p.p_WB_m.x(), p.p_WB_m.y(), yaw());
}

void UpperNode::on_state(const StateSample& in) {
  StateSample s = in;
  const Eigen::Vector2d odom(static_cast<double>(in.trunk_position_m[0]),
                             static_cast<double>(in.trunk_position_m[1]));
  if (config_.reheaded_odometry && odom.allFinite() && std::isfinite(in.orientation_rad[2])) {
    // The gait only walks forward here (the navigator commands vx >= 0, vy = 0): each odometry
    // step's length goes along the EKF's heading.
    if (have_odom_) {
      const double yaw = static_cast<double>(in.orientation_rad[2]);
      position_ += (odom - last_odom_).norm() * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
    }
    last_odom_ = odom;
    have_odom_ = true;
    s.trunk_position_m[0] = static_cast<float>(position_.x());
    s.trunk_position_m[1] = static_cast<float>(position_.y());
  }
  if (config_.foot_height_correction && std::isfinite(s.trunk_position_m[2])) {
    // The odometry's height drift, measured through the stance feet on the map
    // (terrain/foot_height_correction.h); the pose stored is the corrected one.
    s.trunk_position_m[2] =
        static_cast<float>(static_cast<double>(s.trunk_position_m[2]) - foot_height_.offset_m());
    const TrunkPose T =
        trunk_pose_from_rpy(s.orientation_rad.data(), s.trunk_position_m.data(), s.t_s);
    Eigen::Isometry3d T_WB = Eigen::Isometry3d::Identity();
    T_WB.translate(T.p_WB_m);
    T_WB.rotate(T.q_WB);
    if (T_WB.matrix().allFinite())
      foot_height_.update(mapper_.map(), T_WB, s.foot_position_m, s.foot_contacts, s.t_s);
  }
  if (poses_.add(trunk_pose_from_rpy(s.orientation_rad.data(), s.trunk_position_m.data(), s.t_s))) {
    last_state_ = s;
    ++stats_.states;
    if (first_state_s_ < 0.0) {
      first_state_s_ = s.t_s;
    }
  }
}

void UpperNode::on_scan(const ScanView& scan) {
  if (first_state_s_ < 0.0 || scan.t_first_beam_s - first_state_s_ < config_.start_delay_s) {
    return;  // standing up: the trunk is not at the height and attitude the state says yet
  }
  const double t0 = cpu_s();
  mapper_.add_scan(poses_, scan);
  if (config_.use_planner && poses_.size() > 0) {
    planner_.update(mapper_.map(), poses_.latest().p_WB_m.z() - config_.standing_height_m);
  }
  stats_.fuse_s += cpu_s() - t0;
  ++stats_.scans;
}

void UpperNode::on_frame(const cv::Mat& bgr) {
  const double t0 = cpu_s();
  const Detection d = detect_goal(bgr, config_.colour, &hsv_, &mask_);
  track_ = tracker_.update(d);
  stats_.vision_s += cpu_s() - t0;
  ++stats_.frames;
  stats_.detections += d.found;
  if (d.found) {
    goal_area_px_ = d.area_px;
  }
  // A sighting near enough corrects the goal estimate in the odometry frame: the odometry has
  // drifted by then (it integrates the commanded twist), the camera sees where the goal is now.
  const std::optional<Eigen::Vector2d> b = camera_goal_in_body();
  if (d.found && track_.measured && b && poses_.size() > 0 &&
      b->norm() < config_.camera_trust_range_m) {
    const TrunkPose& p = poses_.latest();
    const Eigen::Vector2d w = p.p_WB_m.head<2>() + Eigen::Rotation2Dd(yaw()) * *b;
    goal_est_W_ =
        goal_est_W_ ? Eigen::Vector2d(*goal_est_W_ + config_.camera_gain * (w - *goal_est_W_)) : w;
  }
}

std::optional<Eigen::Vector2d> UpperNode::camera_goal_in_body() const {
  if (!track_.tracking) {
    return std::nullopt;
  }
  // Bearing from the column, range from the apparent radius (pinhole: r_px = f R / range).
  const CameraModel& cam = config_.camera;
  const double f = 0.5 * cam.width / std::tan(0.5 * cam.hfov_rad);
  const double bearing = cam.bearing_of(track_.u);
  const double r_px = std::max(2.0, std::sqrt(std::max(1.0, goal_area_px_) / M_PI));
  const double range = f * config_.goal_radius_m / r_px;
  return Eigen::Vector2d(range * std::cos(bearing), range * std::sin(bearing)) +
         cam.p_BC_m.head<2>();
}

std::optional<Eigen::Vector2d> UpperNode::goal_in_body() const {
  if (poses_.size() > 0 && goal_est_W_) {
    const TrunkPose& p = poses_.latest();
    return Eigen::Rotation2Dd(-yaw()) * (*goal_est_W_ - p.p_WB_m.head<2>());
  }
  return camera_goal_in_body();  // no mission point: the camera alone
}

std::vector<Eigen::Vector2d> UpperNode::obstacles_in_body() const {
  std::vector<Eigen::Vector2d> out;
  if (poses_.size() == 0) {
    return out;
  }
  const TrunkPose& p = poses_.latest();
  const double yaw = std::atan2(2.0 * (p.q_WB.w() * p.q_WB.z() + p.q_WB.x() * p.q_WB.y()),
                                1.0 - 2.0 * (p.q_WB.y() * p.q_WB.y() + p.q_WB.z() * p.q_WB.z()));
  const Eigen::Rotation2Dd R(-yaw);
  const double ground = p.p_WB_m.z() - config_.standing_height_m;
  const ElevationMap& map = mapper_.map();
  // Map cells higher than a step above the ground under the robot, every other cell.
  for (int i = 0; i < map.cells(); i += 2) {
    for (int j = 0; j < map.cells(); j += 2) {
      if (map.state(i, j) == CellState::kObserved &&
          static_cast<double>(map.cell(i, j).height_m) > ground + config_.obstacle_height_m) {
        const Eigen::Vector2d w(map.origin_x_m() + (i + 0.5) * map.resolution_m(),
                                map.origin_y_m() + (j + 0.5) * map.resolution_m());
        out.push_back(R * (w - p.p_WB_m.head<2>()));
      }
    }
  }
  return out;
}

UpperCommand UpperNode::command(double dt) {
  UpperCommand c;
  ++stats_.commands;
  if (poses_.size() == 0) {
    return c;  // no state from the RM48 yet: stand still
  }
  const TrunkPose& p = poses_.latest();
  for (int k = 0; k < 3; ++k)
    c.trunk_position_m[static_cast<size_t>(k)] = static_cast<float>(p.p_WB_m[k]);
  std::optional<Eigen::Vector2d> goal = goal_in_body();
  if (last_state_.t_s - first_state_s_ < config_.start_delay_s) {
    goal.reset();  // still standing up: no walking command yet
  }
  if (goal && config_.use_planner && goal_est_W_) {
    // The field follows a carrot on the planned path (nav/grid_planner.h).
    if (stats_.commands % static_cast<uint64_t>(config_.plan_every_commands) == 1 || !plan_.found) {
      plan_ = planner_.plan(p.p_WB_m.head<2>(), *goal_est_W_);
      ++stats_.plans;
      stats_.plans_failed += !plan_.found;
    }
    nav_.set_escape_enabled(!plan_.found);
    if (plan_.found && !plan_.carrot_is_goal) {
      Eigen::Vector2d d = plan_.carrot - p.p_WB_m.head<2>();
      const double n = d.norm();
      // A carrot never nearer than the lookahead: the field must not read it as the goal.
      d = n > 1e-6 ? Eigen::Vector2d(d * std::max(1.0, config_.planner.lookahead_m / n))
                   : Eigen::Vector2d(*goal);
      goal = Eigen::Rotation2Dd(-yaw()) * d;
    }
  }
  if (goal) {
    const NavCommand n = nav_.update(*goal, obstacles_in_body(), dt);
    nav_cmd_ = n;
    c.forward_velocity_mps = static_cast<float>(n.forward_mps);
    c.turning_rate_radps = static_cast<float>(n.turn_radps);
  }
  // Footholds: re-planned when the map has changed (each fused scan, 10 Hz). They are world
  // points for the coming step, so the last plan stands between map updates (a query on the MLS
  // surface costs ~0.3 ms a foot: with every 30 Hz command it would be 3.6 % of a core).
  if (stats_.scans != footholds_at_scans_) {
    footholds_at_scans_ = stats_.scans;
    have_footholds_ = plan_footholds(p, static_cast<double>(c.forward_velocity_mps), &footholds_);
  }
  // All four or none (zeros): the RM48's foothold controller keeps its own plan otherwise.
  if (have_footholds_) {
    if (config_.send_footholds)
      c.foothold_m = footholds_;
    ++stats_.footholds;
  }
  return c;
}

bool UpperNode::plan_footholds(const TrunkPose& p, double forward_mps,
                               std::array<float, 12>* out) const {
  // Each foot's position half a step ahead, moved to the cheapest place near it.
  Eigen::Isometry3d T_WB = Eigen::Isometry3d::Identity();
  T_WB.translate(p.p_WB_m);
  T_WB.rotate(p.q_WB);
  const double ahead = forward_mps * config_.step_period_s;
  for (size_t leg = 0; leg < 4; ++leg) {
    const Eigen::Vector3d f_B(static_cast<double>(last_state_.foot_position_m[3 * leg]) + ahead,
                              last_state_.foot_position_m[3 * leg + 1],
                              last_state_.foot_position_m[3 * leg + 2]);
    const Eigen::Vector3d f_W = T_WB * f_B;
    const double ref_m = p.p_WB_m.z() - config_.standing_height_m;
    const Foothold h =
        config_.foothold_on_surface
            ? best_foothold_on_surface(mapper_.map(), config_.foothold, config_.surface, f_W.x(),
                                       f_W.y(), ref_m)
            : best_foothold(mapper_.map(), config_.foothold, f_W.x(), f_W.y(), ref_m);
    if (!h.found) {
      return false;
    }
    (*out)[3 * leg] = static_cast<float>(h.x_m);
    (*out)[3 * leg + 1] = static_cast<float>(h.y_m);
    (*out)[3 * leg + 2] = static_cast<float>(h.z_m);
  }
  return true;
}

}  // namespace bluefoot::upper
