#include "sil/nav_metrics.h"

#include <algorithm>
#include <cmath>

#include "run/simulation.h"
#include "scenario/free_path.h"

namespace bluefoot::upper {

NavMetrics::NavMetrics(sim::Simulation& sim, const NavMetricsConfig& config)
    : sim_(sim), config_(config) {
  const sim::Scenario& sc = sim.scenario();
  goal_ = sc.goal_xy_m.value_or(Eigen::Vector2d::Zero());
  last_ = sc.start_xyz_m.head<2>();
  f_.final_distance_m = f_.min_distance_m = (goal_ - last_).norm();
  sim::FreePathConfig fp;
  fp.footprint_radius_m = config_.footprint_radius_m;
  fp.min_m = last_.cwiseMin(goal_) - Eigen::Vector2d::Constant(1.5);
  fp.max_m = last_.cwiseMax(goal_) + Eigen::Vector2d::Constant(1.5);
  const sim::FreePath p = shortest_free_path(sc.world.obstacles, last_, goal_, fp);
  f_.have_shortest = p.found;
  f_.shortest_path_m = p.found ? std::max(0.0, p.length_m - config_.success_radius_m) : 0.0;
  sim.harness().add_post_step([this](int64_t) { sample(); });
}

void NavMetrics::sample() {
  if (f_.goal_reached) {
    return;
  }
  const Eigen::Vector2d p = sim_.world().trunk_pose().translation().head<2>();
  const double t = sim_.world().time_s();
  const double d = (goal_ - p).norm();
  f_.final_distance_m = d;
  f_.min_distance_m = std::min(f_.min_distance_m, d);
  const bool fallen = sim_.metrics().falls > 0;
  const bool arrived = d <= config_.success_radius_m && !fallen;
  if (t + 1e-9 >= next_sample_s_ || arrived) {
    f_.path_length_m += (p - last_).norm();
    last_ = p;
    next_sample_s_ += config_.sample_period_s;
  }
  if (arrived) {
    f_.goal_reached = true;
    f_.time_to_goal_s = t;
    const double l = f_.shortest_path_m;
    const double m = std::max(f_.path_length_m, l);
    f_.spl = !f_.have_shortest ? 0.0 : (m > 0.0 ? l / m : 1.0);
  }
}

}  // namespace bluefoot::upper
