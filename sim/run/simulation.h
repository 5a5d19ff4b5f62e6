// One run of a scenario, in process: the ODE world, the sensors at their rates, the SIL harness
// with its simulated processors and links (LCM memq://), the test controller, the LCM event log
// and the metrics. Deterministic: no wall clock reaches the simulation (wall time is measured
// only for the summary and the benchmark).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include "control/stand_controller.h"
#include "harness/sil_harness.h"
#include "run/metrics.h"
#include "run/servo_bus_endpoint.h"
#include "scenario/scenario.h"
#include "sensors/battery_model.h"
#include "sensors/imu_sensor.h"
#include "sensors/lidar_sensor.h"
#include "support/event_log.h"
#include "world/world.h"

namespace bluefoot::sim {

struct RunOptions {
  std::string log_path;  ///< LCM event log to write ("" = none)
  bool sensors = true;   ///< IMU, LIDARs, joint feedback, battery
  bool publish = true;   ///< truth and sensor messages on LCM (and so in the log)
  /// Called every simulated second with (sim time, duration), for progress displays.
  std::function<void(double, double)> progress;
};

/// Who turns the half-duplex servo bus around (the direction pin kServoBusTxEnable).
enum class ServoBusTurnaround : uint8_t {
  kApplication,  ///< the application writes the pin through hal::Gpio
  kUartDriver,   ///< the UART does, as the TM4C driver's `half_duplex` mode (HostUart)
};

struct RunSummary {
  bluefoot::lcmt_run_metrics metrics;
  int64_t steps = 0;
  int64_t log_events = 0;
  double wall_time_s = 0.0;
  double physics_wall_s = 0.0;   ///< inside World::step()
  double sensors_wall_s = 0.0;   ///< IMU, LIDAR, battery, feedback
  double publish_wall_s = 0.0;   ///< LCM encode, publish, handle, log write
  uint8_t ik_status = 0;         ///< IkStatus bits seen by the test controller
  int64_t standing_samples = 0;  ///< metric samples while standing (0: run ended before)
};

class Simulation {
 public:
  Simulation(const Scenario& scenario, const RunOptions& options);
  ~Simulation();
  /// Runs to the scenario's duration.
  RunSummary run();
  /// One 1 ms step (for tests and the benchmark).
  void step();

  World& world() { return *world_; }
  SilHarness& harness() { return *harness_; }
  lcm::LCM& lcm() { return *lcm_; }
  const Scenario& scenario() const { return scenario_; }
  RunMetrics& metrics() { return *metrics_; }
  int64_t now_us() const { return stamp_us_; }

  /// Wires a simulated lower brain (TM4C) board to the robot: every tick its foot-contact inputs
  /// follow the feet, its ADC pins read the two battery nets through the board divider, and its
  /// leg power outputs (kLegPower1..4) switch the servo power of the legs.
  void wire_lower_brain(SimProcessor& p);
  /// Wires a simulated motion brain (RM48) board: its IMU gets a new sample at the IMU rate.
  void wire_motion_brain(SimProcessor& p);
  /// Puts the 16 simulated AX-12A servos (ids 1..16 = joints 0..15) on `p`'s servo-bus UART at
  /// 1 Mbps (Table 2): from then on only goal positions sent over the bus move the joints (the
  /// test controller stops), and each servo holds torque only after its Torque Enable is written.
  /// The bus is half duplex: `p`'s kServoBusTxEnable pin must be in transmit while it sends and
  /// in receive, only after tx_complete(), for the replies, or bytes are lost (counted in
  /// lcmt_link_stats, link/half_duplex.h). `turnaround` says who drives the pin.
  ServoBusEndpoint& wire_servo_bus(
      SimProcessor& p, const LineConfig& config,
      ServoBusTurnaround turnaround = ServoBusTurnaround::kApplication);

 private:
  void place_robot();
  void run_sensors(int64_t t_us);
  void publish_truth(int64_t t_us);

  Scenario scenario_;
  RunOptions options_;
  const RobotModel& model_;
  std::unique_ptr<lcm::LCM> lcm_;
  int64_t stamp_us_ = 0;
  std::unique_ptr<EventLogWriter> log_;
  std::unique_ptr<World> world_;
  std::unique_ptr<SilHarness> harness_;
  std::unique_ptr<StandController> controller_;
  std::unique_ptr<ImuSensor> imu_;
  std::vector<std::unique_ptr<LidarSensor>> lidars_;
  std::unique_ptr<BatteryModel> battery_;
  std::unique_ptr<RunMetrics> metrics_;
  int64_t step_us_ = 1000;
  int64_t goal_period_us_ = 20000;
  int64_t imu_period_us_ = 10000;
  int64_t feedback_period_us_ = 20000;
  int64_t truth_period_us_ = 10000;
  int64_t k_ = 0;
  uint8_t ik_status_ = 0;
  std::array<bool, kLegCount> leg_power_{{true, true, true, true}};
  hal::ImuSample last_imu_{};
  std::vector<ports::host::HostBoard*> imu_boards_;
  std::unique_ptr<ServoBusEndpoint> servo_bus_;
  LcmUartReceiver* servo_bus_master_rx_ = nullptr;
  LcmUartSender* servo_bus_master_tx_ = nullptr;
  SimProcessor* servo_bus_master_ = nullptr;
  RunSummary summary_;
};

}  // namespace bluefoot::sim
