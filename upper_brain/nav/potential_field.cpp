#include "nav/potential_field.h"

#include <algorithm>
#include <cmath>

namespace bluefoot::upper {

namespace {
constexpr int kSectors = 36;

double wrap(double a) {
  return std::atan2(std::sin(a), std::cos(a));
}
}  // namespace

PotentialField::PotentialField(const PotentialFieldModel& model) : m_(model) {}

void PotentialField::reset() {
  force_.setZero();
  heading_ = 0.0;
  time_s_ = 0.0;
  best_dist_ = 1e9;
  best_time_ = 0.0;
  escaping_ = false;
}

void PotentialField::set_escape_enabled(bool on) {
  if (on && !escape_enabled_) {
    best_dist_ = 1e9;  // progress is measured afresh from here
    best_time_ = time_s_;
  }
  if (!on) {
    escaping_ = false;
  }
  escape_enabled_ = on;
}

NavCommand PotentialField::update(const Eigen::Vector2d& goal,
                                  const std::vector<Eigen::Vector2d>& obs, double dt) {
  NavCommand cmd;
  time_s_ += dt;
  const double dg = goal.norm();
  if (!std::isfinite(dg)) {
    return cmd;  // no goal: stand still
  }
  if (dg < m_.goal_tolerance_m) {
    cmd.at_goal = true;
    return cmd;
  }
  // Nearest obstacle point per sector (clearance distance from the robot's outline).
  std::array<double, kSectors> near;
  std::array<Eigen::Vector2d, kSectors> dir;
  near.fill(INFINITY);
  for (const Eigen::Vector2d& p : obs) {
    const double r = p.norm();
    if (!std::isfinite(r) || r < 1e-6) {
      continue;
    }
    int s = static_cast<int>(std::floor((std::atan2(p.y(), p.x()) + M_PI) / (2 * M_PI) * kSectors));
    s = std::clamp(s, 0, kSectors - 1);
    if (r < near[static_cast<size_t>(s)]) {
      near[static_cast<size_t>(s)] = r;
      dir[static_cast<size_t>(s)] = p / r;
    }
  }
  double nearest_r = INFINITY;
  Eigen::Vector2d nearest_dir = Eigen::Vector2d::UnitX();
  for (size_t s = 0; s < near.size(); ++s) {
    if (near[s] < nearest_r) {
      nearest_r = near[s];
      nearest_dir = dir[s];
    }
  }
  const Eigen::Vector2d ug = goal / dg;
  // Conic near the goal (constant pull below attract_floor_m), so GNRON-scaled repulsion can
  // never balance it there; linear, then saturated, farther out.
  Eigen::Vector2d f_att =
      m_.k_attract * std::clamp(dg, m_.attract_floor_m, m_.attract_saturation_m) * ug;
  Eigen::Vector2d f_rep = Eigen::Vector2d::Zero();
  double min_clear = INFINITY;
  // GNRON: repulsion times (d_goal / influence)^2, capped at 1, vanishes at the goal.
  const double goal_factor = std::min(1.0, (dg / m_.influence_m) * (dg / m_.influence_m));
  // Contiguous sectors whose ranges differ by less than kClusterJump form one obstacle; each
  // obstacle repels from its nearest point only (Khatib's formulation per obstacle).
  constexpr double kClusterJump = 0.15;
  int start = 0;  // begin the sweep at a sector boundary between obstacles (or at 0)
  for (int s = 0; s < kSectors; ++s) {
    const double a = near[static_cast<size_t>((s + kSectors - 1) % kSectors)];
    const double b = near[static_cast<size_t>(s)];
    if (!(std::isfinite(a) && std::isfinite(b) && std::abs(a - b) < kClusterJump)) {
      start = s;
      break;
    }
  }
  double best = INFINITY;
  Eigen::Vector2d best_dir = Eigen::Vector2d::Zero();
  const auto flush = [&] {
    if (std::isfinite(best)) {
      const double rho = std::max(best - m_.robot_radius_m, 0.01);
      min_clear = std::min(min_clear, rho);
      if (rho < m_.influence_m) {
        // Capped: beside a gap the nearest points jump between sectors as the robot turns, and an
        // unbounded 1/rho^3 push turns those jumps into oscillation.
        const double mag = std::min(
            m_.max_repulse, m_.k_repulse * (1.0 / rho - 1.0 / m_.influence_m) / (rho * rho));
        f_rep -= goal_factor * mag * best_dir;
      }
    }
    best = INFINITY;
  };
  for (int k = 0; k < kSectors; ++k) {
    const size_t s = static_cast<size_t>((start + k) % kSectors);
    const size_t prev = static_cast<size_t>((start + k + kSectors - 1) % kSectors);
    const bool joined = k > 0 && std::isfinite(near[s]) && std::isfinite(near[prev]) &&
                        std::abs(near[s] - near[prev]) < kClusterJump;
    if (!joined) {
      flush();
    }
    if (near[s] < best) {
      best = near[s];
      best_dir = dir[s];
    }
  }
  flush();
  // Narrow passages: if the straight corridor of the robot's width toward the goal (up to the
  // goal, at most 1 m) holds no obstacle point, the obstacles beside it only centre the robot:
  // the part of their push that opposes the goal direction is dropped, so two posts of a gap
  // wider than the robot cannot stop it (the balance that traps a plain field).
  const double reach = std::min(dg, 1.0);
  bool corridor_free = true;
  for (const Eigen::Vector2d& p : obs) {
    if (!p.allFinite())
      continue;
    const double along = p.dot(ug);
    const double across = std::abs(ug.x() * p.y() - ug.y() * p.x());
    if (along > 0.0 && along < reach + m_.robot_radius_m && across < m_.robot_radius_m + 0.02) {
      corridor_free = false;
      break;
    }
  }
  if (corridor_free) {
    const double back = f_rep.dot(ug);
    if (back < 0.0) {
      f_rep -= back * ug;
    }
  }
  force_ = f_att + f_rep;
  // Local minimum: no progress toward the goal for stall_window_s.
  if (dg < best_dist_ - m_.stall_progress_m) {
    best_dist_ = dg;
    best_time_ = time_s_;
  }
  if (!escape_enabled_) {
    best_time_ = time_s_;
  }
  if (!escaping_ && escape_enabled_ && time_s_ - best_time_ > m_.stall_window_s) {
    escaping_ = true;
    escape_dist_ = dg;
    escape_start_s_ = time_s_;
    // Follow the boundary on the side toward which the goal leans.
    escape_side_ = ug.y() >= 0.0 ? 1 : -1;
  }
  Eigen::Vector2d want = force_;
  if (escaping_) {
    if (dg < escape_dist_ - 2.0 * m_.stall_progress_m) {
      escaping_ = false;  // closer than where we got stuck: the field works again
      best_dist_ = dg;
      best_time_ = time_s_;
    } else if (std::isfinite(nearest_r)) {
      // Follow the boundary of the nearest obstacle at follow distance: the tangent, plus a pull
      // toward (or push from) the wall proportional to the distance error.
      const Eigen::Vector2d n = -nearest_dir;  // away from the obstacle
      const Eigen::Vector2d t(-escape_side_ * n.y(), escape_side_ * n.x());
      const double follow = m_.robot_radius_m + 0.5 * m_.influence_m;
      want = t + std::clamp(3.0 * (follow - nearest_r), -1.0, 1.0) * n;
    } else {
      want = f_att;  // nothing in sight: head for the goal, still in escape mode
    }
    if (time_s_ - escape_start_s_ > m_.escape_timeout_s) {
      escaping_ = false;  // the escape itself is not working: start over with the other side
      best_time_ = time_s_;
      escape_side_ = -escape_side_;
    }
  }
  cmd.escaping = escaping_;
  // Heading low-pass (oscillation), turn rate limit.
  const double target = std::atan2(want.y(), want.x());
  const double alpha = dt / (m_.heading_filter_s + dt);
  heading_ = wrap(heading_ + alpha * wrap(target - heading_));
  cmd.turn_radps = std::clamp(2.0 * heading_, -m_.max_turn_radps, m_.max_turn_radps);
  const double align = std::max(0.0, std::cos(heading_));
  const double slow = std::min(1.0, dg / m_.slow_radius_m);
  const double clear =
      std::isfinite(min_clear) ? std::clamp(min_clear / m_.influence_m, 0.2, 1.0) : 1.0;
  cmd.forward_mps = m_.max_speed_mps * align * align * slow * clear;
  return cmd;
}

}  // namespace bluefoot::upper
