#include "firmware/gait_metrics.h"

#include <cmath>

#include "bluefoot/kinematics/kinematics.h"
#include "run/metrics.h"

namespace bluefoot::sim {

namespace {

constexpr double kTwoPi = 6.283185307179586;
// A touch-down counts after the foot was off the ground this long: a foot that loses contact
// for a moment in its stance (the trunk swaying off it, a bounce) makes no step.
constexpr double kMinAirS = 0.1;  // a swing lasts at least 0.2 s (2.5 Hz, duty 0.5)

double circ_dist(double a, double b) {
  double d = std::fmod(std::fabs(a - b), 1.0);
  return d > 0.5 ? 1.0 - d : d;
}

}  // namespace

std::string classify_gait(const std::array<double, kLegCount>& o, double duty) {
  const double tol = 0.1;
  auto near = [&](int leg, double v) { return circ_dist(o[leg], v) < tol; };
  // Order FL, RL, RR, FR.
  if (near(2, 0.0) && near(1, 0.5) && near(3, 0.5))
    return "trot";
  if (near(1, 0.0) && near(2, 0.5) && near(3, 0.5))
    return "pace";
  if (near(3, 0.0) && near(1, 0.5) && near(2, 0.5))
    return "bound";
  // Four-beat: every leg a quarter stride from another, the pairs of a diagonal half apart.
  bool quarters = true;
  for (int i = 1; i < kLegCount; ++i) {
    quarters = quarters && (near(i, 0.25) || near(i, 0.5) || near(i, 0.75));
  }
  if (quarters && duty > 0.55 && circ_dist(o[1], o[3]) > 0.15 && circ_dist(o[2], o[1]) > 0.15 &&
      circ_dist(o[2], o[3]) > 0.15) {
    return "walk";
  }
  return "irregular";
}

GaitMetrics::GaitMetrics(double window_start_s, double mass_kg, double gravity_mps2)
    : start_s_(window_start_s), mass_kg_(mass_kg), g_(gravity_mps2) {}

void GaitMetrics::sample(const World& world, const BatteryState& b, double dt_s) {
  t_s_ = world.time_s();
  const bool in_window = t_s_ > start_s_;
  for (int leg = 0; leg < kLegCount; ++leg) {
    const bool c = world.foot_contact(leg);
    if (c && !contact_[static_cast<size_t>(leg)] && air_s_[static_cast<size_t>(leg)] >= kMinAirS &&
        in_window) {
      touch_downs_[static_cast<size_t>(leg)].push_back(t_s_);
    }
    air_s_[static_cast<size_t>(leg)] = c ? 0.0 : air_s_[static_cast<size_t>(leg)] + dt_s;
    contact_[static_cast<size_t>(leg)] = c;
    if (in_window && c)
      contact_s_[static_cast<size_t>(leg)] += dt_s;
  }
  if (!in_window) {
    return;
  }
  const Pose T = world.trunk_pose();
  const Eigen::Vector3d rpy = rpy_from_rotation(T.linear());
  if (!started_) {
    yaw0_ = yaw_ = last_yaw_raw_ = rpy.z();
    started_ = true;
  }
  double dy = rpy.z() - last_yaw_raw_;
  dy -= kTwoPi * std::round(dy / kTwoPi);  // unwrap
  yaw_ += dy;
  last_yaw_raw_ = rpy.z();
  const Eigen::Vector3d v = world.trunk_velocity_W();
  const Eigen::Vector3d x = T.linear().col(0);
  Eigen::Vector2d heading(x.x(), x.y());
  if (heading.norm() > 1e-9)
    heading.normalize();
  const Eigen::Vector2d vh(v.x(), v.y());
  fwd_m_ += vh.dot(heading) * dt_s;
  lat_m_ += (-heading.y() * vh.x() + heading.x() * vh.y()) * dt_s;
  path_m_ += vh.norm() * dt_s;
  // Feet from the forward kinematics of the true joint angles and trunk pose.
  TrunkPoseT<double> tp;
  tp.position_m = T.translation();
  tp.rpy_rad = rpy;
  for (int leg = 0; leg < kLegCount; ++leg) {
    double q[kJointsPerLeg];
    for (int j = 0; j < kJointsPerLeg; ++j)
      q[j] = world.q(kJointsPerLeg * leg + j);
    LegPointsT<double> pts;
    leg_fk_world<double>(world.model(), leg, tp, q, pts);
    const Eigen::Vector3d d = pts.foot_m - foot_prev_[static_cast<size_t>(leg)];
    if (have_feet_ && contact_[static_cast<size_t>(leg)]) {
      slip_m_ += std::hypot(d.x(), d.y());
      slip_s_ += dt_s;
    }
    foot_prev_[static_cast<size_t>(leg)] = pts.foot_m;
  }
  have_feet_ = true;
  e2_J_ += b.net2_volts * b.net2_current_A * dt_s;
  etot_J_ += (b.net1_volts * b.net1_current_A + b.net2_volts * b.net2_current_A) * dt_s;
  window_s_ += dt_s;
}

GaitFigures GaitMetrics::figures() const {
  GaitFigures f;
  f.window_s = window_s_;
  if (window_s_ <= 0.0) {
    f.gait = "stand";
    return f;
  }
  double duty = 0.0;
  for (double c : contact_s_)
    duty += c / window_s_;
  f.duty_factor = duty / kLegCount;
  f.forward_speed_mps = fwd_m_ / window_s_;
  f.lateral_speed_mps = lat_m_ / window_s_;
  f.path_length_m = path_m_;
  f.mean_yaw_rate_radps = (yaw_ - yaw0_) / window_s_;
  f.energy_J = e2_J_;
  f.stance_slip_mps = slip_s_ > 0.0 ? slip_m_ / slip_s_ : 0.0;
  f.energy_total_J = etot_J_;
  f.cost_of_transport = path_m_ > 0.01 ? e2_J_ / (mass_kg_ * g_ * path_m_) : 0.0;
  const std::vector<double>& fl = touch_downs_[0];
  if (fl.size() < 3) {
    f.gait = fl.empty() ? "stand" : "irregular";
    return f;
  }
  f.stride_frequency_hz = static_cast<double>(fl.size() - 1) / (fl.back() - fl.front());
  // Each leg's touch-downs as phases of the front-left stride they fall in, averaged on the
  // circle (a mean of angles, so 0.98 and 0.02 average to 0, not 0.5).
  f.phase_offsets[0] = 0.0;
  bool all = true;
  for (int leg = 1; leg < kLegCount; ++leg) {
    double sx = 0.0, sy = 0.0;
    int n = 0;
    size_t k = 0;
    for (double t : touch_downs_[static_cast<size_t>(leg)]) {
      while (k + 1 < fl.size() && fl[k + 1] <= t)
        ++k;
      if (t < fl[k] || k + 1 >= fl.size())
        continue;
      const double ph = (t - fl[k]) / (fl[k + 1] - fl[k]);
      sx += std::cos(kTwoPi * ph);
      sy += std::sin(kTwoPi * ph);
      ++n;
    }
    if (n == 0) {
      all = false;
      continue;
    }
    double m = std::atan2(sy, sx) / kTwoPi;
    if (m < 0.0)
      m += 1.0;
    if (m >= 1.0)
      m -= 1.0;
    f.phase_offsets[static_cast<size_t>(leg)] = m;
  }
  f.have_phases = all;
  f.gait = all ? classify_gait(f.phase_offsets, f.duty_factor) : "irregular";
  return f;
}

}  // namespace bluefoot::sim
