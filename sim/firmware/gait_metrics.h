// Gait figures of a run from the simulator's truth (sim --json): the gait detected from the
// foot contacts, the touch-down phase of each leg relative to the front-left one, duty factor,
// stride frequency, forward and lateral speed in the trunk's heading, yaw rate, and the energy
// the servo net drew from the battery model with the cost of transport. Measured over a window
// (by default the last half of the run), sampled once per physics step.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sensors/battery_model.h"
#include "world/world.h"

namespace bluefoot::sim {

struct GaitFigures {
  std::string gait;  ///< "trot", "walk", "pace", "bound", "stand", "irregular"
  std::array<double, kLegCount> phase_offsets{};  ///< FL, RL, RR, FR, in [0, 1); FL = 0
  bool have_phases = false;                       ///< false: fewer than two front-left strides
  double duty_factor = 0.0;                       ///< mean over legs of the time in contact
  double stride_frequency_hz = 0.0;               ///< front-left touch-downs per second
  double forward_speed_mps = 0.0;                 ///< mean velocity along the trunk's heading
  double lateral_speed_mps = 0.0;                 ///< mean velocity across it
  double path_length_m = 0.0;                     ///< horizontal distance travelled
  double mean_yaw_rate_radps = 0.0;               ///< yaw change / time
  double energy_J = 0.0;                          ///< servo net (net 2) electrical energy
  double energy_total_J = 0.0;                    ///< both nets
  double cost_of_transport = 0.0;  ///< energy_J / (m g path_length); 0 when no travel
  double window_s = 0.0;           ///< length of the window
  double stance_slip_mps = 0.0;    ///< mean horizontal foot speed while in contact
};

class GaitMetrics {
 public:
  /// Measures from `window_start_s` on; `mass_kg` the robot's mass for the cost of transport.
  GaitMetrics(double window_start_s, double mass_kg, double gravity_mps2);
  /// One physics step of `dt_s` ending at the world's time.
  void sample(const World& world, const BatteryState& battery, double dt_s);
  GaitFigures figures() const;

 private:
  double start_s_, mass_kg_, g_;
  std::array<std::vector<double>, kLegCount> touch_downs_;
  std::array<bool, kLegCount> contact_{};
  std::array<double, kLegCount> air_s_{};
  std::array<double, kLegCount> contact_s_{};
  double t_s_ = 0.0;
  double window_s_ = 0.0;
  double fwd_m_ = 0.0, lat_m_ = 0.0, path_m_ = 0.0;
  double yaw0_ = 0.0, yaw_ = 0.0, last_yaw_raw_ = 0.0;
  bool started_ = false;
  double e2_J_ = 0.0, etot_J_ = 0.0;
  std::array<Eigen::Vector3d, kLegCount> foot_prev_{};
  bool have_feet_ = false;
  double slip_m_ = 0.0, slip_s_ = 0.0;
};

/// The gait named by phase offsets and duty factor (tolerance 0.1 of a stride).
std::string classify_gait(const std::array<double, kLegCount>& offsets, double duty);

}  // namespace bluefoot::sim
