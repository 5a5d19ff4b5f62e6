// The simulated world the upper brain sees in SIL without the walking robot: the simulator's ODE
// terrain (stairs, boxes) and its ray-cast URG model, cast beam by beam at the instants of the
// sweep from a scripted trunk that walks forward with a gait-like bob and pitch. Used by
// `bluefoot_upper --sil` and the stairs test. When the walking robot lands, its trunk replaces
// the script (the scripted motion is the only stand-in here).
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "link/rm48_link.h"

namespace bluefoot::sim {
class World;
class LidarSensor;
}  // namespace bluefoot::sim

namespace bluefoot::upper {

struct SilWorldConfig {
  bool stairs = true;  ///< else flat ground with two boxes
  double start_x_m = -0.35;
  double speed_mps = 0.08;
  double lidar_noise_m = 0.003;
  Eigen::Isometry3d T_BS = Eigen::Isometry3d::Identity();  ///< LIDAR mount on the trunk
  uint64_t seed = 1;
};

class SilWorld {
 public:
  explicit SilWorld(const SilWorldConfig& config);
  ~SilWorld();
  /// The scripted trunk pose at time t.
  Eigen::Isometry3d trunk(double t_s) const;
  /// The RM48's state packet at t (true pose, seeded attitude noise).
  StateSample state(double t_s);
  /// One URG sweep starting at t0: ranges of steps 44..725 (m, 0 = no return).
  void sweep(double t0_s, std::vector<float>* ranges);
  /// `n` planar beams of the PLDS model (0.06..4 m) from the sensor at T_BS, beam k at
  /// `angle0_rad + k increment_rad` about the sensor's z axis, cast at `t0_s + k dt_s` (the XV-11's
  /// head turning while the trunk moves). Ranges in m, 0 = no return.
  void cast_planar(double t0_s, double dt_s, double angle0_rad, double increment_rad, size_t n,
                   float* ranges);
  /// Ground height under (x, y) (for metrics).
  double ground_height(double x_m, double y_m) const;

 private:
  SilWorldConfig config_;
  std::unique_ptr<sim::World> world_;
  std::vector<std::unique_ptr<sim::LidarSensor>> beams_;
  std::unique_ptr<sim::LidarSensor> planar_;  ///< one beam, turned per cast
  uint64_t noise_state_;
};

}  // namespace bluefoot::upper
