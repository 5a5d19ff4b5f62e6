#include "sil/sil_world.h"

#include <cmath>

#include "bluefoot/robot_model/robot_model.h"
#include "sensors/lidar_sensor.h"
#include "world/world.h"

namespace bluefoot::upper {

namespace {
constexpr double kStepRad = 2.0 * M_PI / 1024;
constexpr double kRise = 0.02, kRun = 0.15, kStart = 0.3;
constexpr int kStairs = 3;
}  // namespace

SilWorld::SilWorld(const SilWorldConfig& config) : config_(config), noise_state_(config.seed) {
  sim::WorldConfig wc;
  if (config_.stairs) {
    wc.terrain.type = sim::TerrainConfig::Type::kStairs;
    wc.terrain.step_distance_m = kStart;
    wc.terrain.stairs_count = kStairs;
    wc.terrain.stairs_rise_m = kRise;
    wc.terrain.stairs_run_m = kRun;
  }
  if (!config_.stairs) {
    // Two boxes the robot must walk around (navigation), 10 cm high: more than a step.
    sim::BoxObstacle a;
    const double size[3] = {0.2, 0.3, 0.1}, pa[3] = {0.6, 0.25, 0.05}, pb[3] = {1.2, -0.3, 0.05};
    sim::BoxObstacle b;
    for (int k = 0; k < 3; ++k) {
      a.size_m[k] = b.size_m[k] = size[k];
      a.position_m[k] = pa[k];
      b.position_m[k] = pb[k];
    }
    wc.obstacles = {a, b};
  }
  world_ = std::make_unique<sim::World>(bluefoot_default_model(), wc);
  for (int i = 0; i < 682; ++i) {
    sim::LidarConfig c = sim::urg04lx_config();
    c.beams = 1;
    c.angle_min_rad = (44 + i - 384) * kStepRad;
    c.noise_std_m = config_.lidar_noise_m;
    beams_.push_back(
        std::make_unique<sim::LidarSensor>(c, config_.seed * 1000 + static_cast<uint64_t>(i)));
  }
  sim::LidarConfig p = sim::plds_config();
  p.beams = 1;
  p.angle_min_rad = 0.0;
  p.noise_std_m = config_.lidar_noise_m;
  planar_ = std::make_unique<sim::LidarSensor>(p, config_.seed * 1000 + 999);
}

SilWorld::~SilWorld() = default;

double SilWorld::ground_height(double x, double y) const {
  return world_->terrain().height_at(x, y);
}

Eigen::Isometry3d SilWorld::trunk(double t) const {
  const double x = config_.start_x_m + config_.speed_mps * t;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(
      Eigen::Vector3d(x, 0.0, ground_height(x, 0.0) + 0.12 + 0.004 * std::sin(2 * M_PI * 1.5 * t)));
  T.rotate(Eigen::AngleAxisd(0.03 * std::sin(2 * M_PI * 1.5 * t + 0.5), Eigen::Vector3d::UnitY()));
  T.rotate(Eigen::AngleAxisd(0.02 * std::sin(2 * M_PI * 0.75 * t), Eigen::Vector3d::UnitX()));
  return T;
}

StateSample SilWorld::state(double t) {
  const Eigen::Isometry3d T = trunk(t);
  const Eigen::Vector3d rpy = T.linear().eulerAngles(2, 1, 0).reverse();
  StateSample s;
  s.t_s = t;
  for (int a = 0; a < 3; ++a) {
    // EKF attitude jitter: a uniform +-0.0035 rad (sigma 2 mrad) from a seeded LCG.
    noise_state_ = noise_state_ * 6364136223846793005ull + 1442695040888963407ull;
    const double u = static_cast<double>(noise_state_ >> 11) * 0x1.0p-53 - 0.5;
    s.orientation_rad[static_cast<size_t>(a)] =
        static_cast<float>(rpy[a] + (a < 2 ? 0.007 * u : 0.0));
    s.trunk_position_m[static_cast<size_t>(a)] = static_cast<float>(T.translation()[a]);
  }
  // Standing feet (body frame, legs 1..4 = front-left, rear-left, rear-right, front-right):
  // the scripted trunk carries no legs, so the forward kinematics field holds the stance.
  const float feet[12] = {0.10f,  0.09f,  -0.12f, -0.10f, 0.09f,  -0.12f,
                          -0.10f, -0.09f, -0.12f, 0.10f,  -0.09f, -0.12f};
  for (size_t k = 0; k < 12; ++k)
    s.foot_position_m[k] = feet[k];
  s.foot_contacts = 0x0F;
  return s;
}

void SilWorld::cast_planar(double t0, double dt, double angle0, double increment, size_t n,
                           float* ranges) {
  for (size_t k = 0; k < n; ++k) {
    const double kd = static_cast<double>(k);
    const Eigen::Isometry3d T_WS =
        trunk(t0 + kd * dt) * config_.T_BS *
        Eigen::AngleAxisd(angle0 + kd * increment, Eigen::Vector3d::UnitZ());
    ranges[k] = planar_->scan(world_->environment_space(), T_WS)[0];
  }
}

void SilWorld::sweep(double t0, std::vector<float>* ranges) {
  ranges->resize(beams_.size());
  const double dt = 0.1 / 1024;
  for (size_t i = 0; i < beams_.size(); ++i) {
    const Eigen::Isometry3d T_WS = trunk(t0 + static_cast<double>(i) * dt) * config_.T_BS;
    (*ranges)[i] = beams_[i]->scan(world_->environment_space(), T_WS)[0];
  }
}

}  // namespace bluefoot::upper
