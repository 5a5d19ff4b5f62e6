// What the ODROID is wired to in the walking simulation (sim/run/simulation.h), in process and
// inside the simulator's tick: an "odroid" processor stepping at the upper brain's period, the
// RM48's USB-serial link in both directions (Table 2: UART_RM48_TO_ODROID, UART_ODROID_TO_RM48,
// the FTDI's 1 ms USB frame included), and the Hokuyo URG-04LX on its own simulated line speaking
// SCIP 2.0 byte for byte (sim/sensors/lidar_wire's UrgEmulator), its ranges ray-cast by the
// simulator's LIDAR model beam by beam at the instant the mirror passes each step, from the
// walking robot's true trunk pose. The camera is rendered by the upper brain's side (it needs
// OpenCV) from true_trunk().
//
// Only simulator types behind this header: the simulator's libraries carry the firmware's
// EIGEN_NO_MALLOC, which must not reach the PCL and OpenCV code of the upper brain.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Geometry>
#include <lcm/lcm-cpp.hpp>

#include "drivers/serial_port.h"

namespace bluefoot::sim {
class Simulation;
}

namespace bluefoot::upper {

struct OdroidDevicesConfig {
  int64_t period_us = 10000;  ///< the upper brain's step (its RM48 reads; 100 Hz, thesis 3.1.1)
  Eigen::Isometry3d T_BS = Eigen::Isometry3d::Identity();  ///< URG mount on the trunk
  double lidar_noise_m = 0.01;  ///< URG-04LX: +-10 mm to 1 m (datasheet, docs/upper_brain.md)
  double lidar_dropout = 0.0;
  /// The URG's USB link (CDC-ACM, full speed): about 1 MB/s of bulk data and a 1 ms frame.
  uint32_t urg_line_bps = 10000000;
  int64_t urg_latency_ns = 1000000;
  double urg_clock_offset_ms = 5.0e6;  ///< the sensor's own counter is not robot time
};

struct OdroidDevicesStats {
  uint64_t sweeps = 0;          ///< completed URG sweeps handed to the emulator
  uint64_t urg_bytes_out = 0;   ///< SCIP bytes the emulator sent
  uint64_t urg_bytes_in = 0;    ///< command bytes it received
  uint64_t rm48_bytes_in = 0;   ///< bytes read from the RM48 link
  uint64_t rm48_bytes_out = 0;  ///< bytes written to it
  uint64_t rm48_refused = 0;    ///< bytes the UART's transmit ring could not take
};

class OdroidCrossing;

struct SceneObstacle {
  Eigen::Vector3d centre_m, size_m;
};

class OdroidDevices {
 public:
  /// Adds the odroid processor and its links to `sim` (a `type: firmware` run: the motion brain
  /// is the RM48 end). `step` is the upper brain's period, called at simulated time t_s.
  OdroidDevices(sim::Simulation& sim, const OdroidDevicesConfig& config,
                std::function<void(double t_s)> step);
  ~OdroidDevices();

  /// The ODROID's end of the URG's line.
  SerialPort& urg_port();
  /// Simulated time.
  const Clock& clock() const;
  /// Bytes the RM48 sent that have arrived; bytes to it (false if the UART ring refused some).
  size_t read_rm48(uint8_t* out, size_t cap);
  bool write_rm48(const uint8_t* data, size_t n);

  /// For the camera renderer: the true trunk pose, the scene's boxes, the goal.
  Eigen::Isometry3d true_trunk() const;
  std::vector<SceneObstacle> obstacles() const;
  bool has_goal() const;
  Eigen::Vector2d goal_xy_m() const;
  Eigen::Vector3d start_xyz_m() const;
  double start_yaw_rad() const;
  double ground_height_m(double x_m, double y_m) const;
  const OdroidDevicesStats& stats() const;
  /// The run's LCM (memq://: its messages go into the run's log).
  lcm::LCM& lcm();
  /// Multi-process (odroid_crossing.h): from now on the URG's line and the camera's exposures
  /// cross on `net`. `simulator`: this process runs the world and the URG (the odroid processor
  /// is a node's); otherwise it is the odroid node. Call once, before the run.
  OdroidCrossing& cross(lcm::LCM& net, bool simulator);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bluefoot::upper
