// Planar LIDARs by ray casting against the world's terrain and obstacles (ODE rays): the Hokuyo
// URG-04LX (682 beams, 0.3515625 deg apart over 240 deg, 10 Hz, 0.02-4.095 m;
// docs/hardware_facts.md 6) and the Piccolo/PLDS (360 beams, 1 deg, 5 Hz, 4 m). Each frame is cast
// at one instant (the robot moves about 8 mm during a real 100 ms URG sweep at 0.08 m/s; that skew
// is not modelled).
#pragma once

#include <string>
#include <vector>

#include <ode/ode.h>

#include <Eigen/Geometry>

#include "support/rng.h"
#include "world/link_frames.h"

namespace bluefoot::sim {

struct LidarConfig {
  std::string model = "urg04lx";  ///< "urg04lx" or "plds"
  int beams = 682;
  double angle_min_rad = -340.0 * 0.3515625 * M_PI / 180.0;  ///< URG step 44 relative to 384
  double angle_increment_rad = 0.3515625 * M_PI / 180.0;
  double rate_hz = 10.0;
  double range_min_m = 0.02;
  double range_max_m = 4.095;   ///< the thesis's 5.6 m is the URG's extended mode (docs)
  double noise_std_m = 0.0;     ///< Gaussian range noise
  double dropout = 0.0;         ///< probability that a beam returns nothing
  double resolution_m = 0.001;  ///< range quantisation (URG: 1 mm)
  Eigen::Vector3d mount_B_m{0.06, 0.0, 0.14};  ///< sensor origin in the trunk frame, m
  double mount_yaw_rad = 0.0;
};

/// Defaults of the two sensors of thesis 2.3.1.
LidarConfig urg04lx_config();
LidarConfig plds_config();

class LidarSensor {
 public:
  LidarSensor(const LidarConfig& config, uint64_t seed);
  ~LidarSensor();
  LidarSensor(const LidarSensor&) = delete;
  LidarSensor& operator=(const LidarSensor&) = delete;

  /// Casts every beam from sensor pose `T_WS` (x forward, z up) against `space`. Ranges in m,
  /// 0 for no return, a dropout or a range outside [range_min, range_max].
  const std::vector<float>& scan(dSpaceID space, const Pose& T_WS);
  /// The sensor's pose for trunk pose `T_WB`.
  Pose sensor_pose(const Pose& T_WB) const;
  const LidarConfig& config() const { return config_; }

 private:
  static void ray_callback(void* data, dGeomID a, dGeomID b);

  LidarConfig config_;
  Rng rng_;
  dGeomID ray_;
  double hit_depth_ = 0.0;
  bool hit_ = false;
  std::vector<float> ranges_;
};

}  // namespace bluefoot::sim
