#include "sensors/lidar_sensor.h"

#include <cmath>

namespace bluefoot::sim {

LidarConfig urg04lx_config() {
  return LidarConfig{};
}

LidarConfig plds_config() {
  LidarConfig c;
  c.model = "plds";
  c.beams = 360;
  c.angle_min_rad = 0.0;
  c.angle_increment_rad = M_PI / 180.0;
  c.rate_hz = 5.0;
  c.range_min_m = 0.06;
  c.range_max_m = 4.0;
  c.mount_B_m = Eigen::Vector3d(0.0, 0.0, 0.14);  // laser head over the trunk centre (2.2.1)
  return c;
}

LidarSensor::LidarSensor(const LidarConfig& config, uint64_t seed)
    : config_(config), rng_(seed), ray_(dCreateRay(nullptr, config.range_max_m)) {
  dGeomRaySetClosestHit(ray_, 1);
  ranges_.resize(static_cast<size_t>(config_.beams));
}

LidarSensor::~LidarSensor() {
  dGeomDestroy(ray_);
}

Pose LidarSensor::sensor_pose(const Pose& T_WB) const {
  Pose T_BS = Pose::Identity();
  T_BS.translate(config_.mount_B_m);
  T_BS.rotate(Eigen::AngleAxisd(config_.mount_yaw_rad, Eigen::Vector3d::UnitZ()));
  return T_WB * T_BS;
}

void LidarSensor::ray_callback(void* data, dGeomID a, dGeomID b) {
  LidarSensor* s = static_cast<LidarSensor*>(data);
  if (dGeomIsSpace(b)) {
    dSpaceCollide2(a, b, data, &LidarSensor::ray_callback);
    return;
  }
  dContactGeom c;
  if (dCollide(a, b, 1, &c, sizeof(dContactGeom)) > 0) {
    if (!s->hit_ || c.depth < s->hit_depth_) {
      s->hit_depth_ = c.depth;  // for a ray, depth is the distance from its start
      s->hit_ = true;
    }
  }
}

const std::vector<float>& LidarSensor::scan(dSpaceID space, const Pose& T_WS) {
  const Eigen::Vector3d p = T_WS.translation();
  for (int i = 0; i < config_.beams; ++i) {
    const double ang = config_.angle_min_rad + i * config_.angle_increment_rad;
    const Eigen::Vector3d d = T_WS.linear() * Eigen::Vector3d(std::cos(ang), std::sin(ang), 0.0);
    dGeomRaySet(ray_, p.x(), p.y(), p.z(), d.x(), d.y(), d.z());
    hit_ = false;
    dSpaceCollide2(ray_, reinterpret_cast<dGeomID>(space), this, &LidarSensor::ray_callback);
    double r = hit_ ? hit_depth_ : 0.0;
    if (r > 0.0 && config_.noise_std_m > 0.0) {
      r += config_.noise_std_m * rng_.normal();
    }
    if (config_.dropout > 0.0 && rng_.uniform() < config_.dropout) {
      r = 0.0;
    }
    if (r < config_.range_min_m || r > config_.range_max_m) {
      r = 0.0;
    }
    if (r > 0.0 && config_.resolution_m > 0.0) {
      r = config_.resolution_m * std::round(r / config_.resolution_m);
    }
    ranges_[static_cast<size_t>(i)] = static_cast<float>(r);
  }
  return ranges_;
}

}  // namespace bluefoot::sim
