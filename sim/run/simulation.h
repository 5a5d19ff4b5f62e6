// One run of a scenario, in process: the ODE world, the sensors at their rates, the SIL harness
// with its simulated processors and links (LCM memq://), the test controller, the LCM event log
// and the metrics. Deterministic: no wall clock reaches the simulation (wall time is measured
// only for the summary and the benchmark).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include "control/stand_controller.h"
#include "harness/sil_harness.h"
#include "run/metrics.h"
#include "run/servo_bus_endpoint.h"
#include "run/sim_messages.h"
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
  /// Polled before every step: true ends the run there (a signal, issue 14). The summary then
  /// covers the steps done and says interrupted; the log holds everything up to that step.
  std::function<bool()> stop;
  /// Multi-process (sim/run/lockstep_sim.h): the processors this process steps (null: all). The
  /// others get a proxy board here, and RemoteProcessors runs their part of each tick.
  std::function<bool(const std::string& processor)> processor_is_local;
  /// A lockstep node: the harness's lines on this LCM (udpm) instead of the simulator's own
  /// memq://; the world is never stepped there, its devices (the servos) stay silent.
  lcm::LCM* node_lcm = nullptr;
};

/// Multi-process: what the processors stepped in other processes do in tick()'s phases.
class RemoteProcessors {
 public:
  virtual ~RemoteProcessors() = default;
  /// Phase 4, after the local processors stepped: the remote ones step and pump their lines;
  /// what their applications published is on this process's bus when it returns.
  virtual void step(int64_t t_us) = 0;
  /// Phase 5 instead of the harness's: every line's bytes of this step, in the order of the
  /// in-process senders (the local ones pumped, the nodes' messages handed on in their place).
  virtual void pump_lines(int64_t t_us) = 0;
  /// Phase 10 when the servo bus master is remote: the bus over [t, t + step).
  virtual void exchange_servo_bus(int64_t t_us) = 0;
  /// Phase 12: LINK_STATS of every line, wherever its ends are (instead of the harness's).
  virtual void publish_link_stats(int64_t t_us) = 0;
  /// Bytes the receiving UART of `channel` lost, wherever it is.
  virtual int64_t rx_overruns(const std::string& channel) = 0;
};

/// Who turns the half-duplex servo bus around (the direction pin kServoBusTxEnable).
enum class ServoBusTurnaround : uint8_t {
  kApplication,  ///< the application writes the pin through hal::Gpio
  kUartDriver,   ///< the UART does, as the TM4C driver's `half_duplex` mode (HostUart)
};

/// A run that started but cannot go on: the world diverged, or the log cannot be written. The
/// message names the scenario file, the simulated time and the likely cause (or the log's path);
/// the log written until then has been flushed.
class SimulationError : public std::runtime_error {
 public:
  enum class Kind { kDiverged, kLog, kLockstep };
  SimulationError(Kind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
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
  bool interrupted = false;      ///< RunOptions::stop ended the run before its duration
};

/// One run. tick() is the whole simulation step and lists its phases in order (read it top to
/// bottom, like MuJoCo's mj_step); docs/architecture.md shows the same list.
class FirmwareRig;

class Simulation {
 public:
  /// Periods that are not rates of the robot model: the battery message (10 Hz, the rate a
  /// battery gauge is read at) and the run metrics and link statistics (1 Hz, for progress).
  static constexpr int64_t kBatteryPeriod_us = 100000;
  static constexpr int64_t kRunMetricsPeriod_us = 1000000;

  /// Throws ScenarioError for a scenario the world refuses (an obstacle or the terrain inside the
  /// robot's start, a duration out of range) and SimulationError(kLog) for a log that cannot be
  /// opened: both before anything runs.
  Simulation(const Scenario& scenario, const RunOptions& options);
  ~Simulation();
  /// Runs to the scenario's duration, or until RunOptions::stop says stop. Throws
  /// SimulationError when the world diverges or a log write fails (no summary then).
  RunSummary run();
  /// One physics step (1 ms) of everything: see the phases in simulation.cpp.
  void tick();

  World& world() { return *world_; }
  SilHarness& harness() { return *harness_; }
  lcm::LCM& lcm() { return *lcm_; }
  const Scenario& scenario() const { return scenario_; }
  RunMetrics& metrics() { return *metrics_; }
  const BatteryModel& battery() const { return *battery_; }
  /// The motion brain rig of a `type: firmware` scenario (nullptr for `type: stand`).
  FirmwareRig* firmware() { return firmware_.get(); }
  int64_t now_us() const { return stamp_us_; }
  /// Multi-process: the processors not local here (set before run(), outlives it).
  void set_remote(RemoteProcessors* remote) { remote_ = remote; }
  /// The emulated servos and their bus master (nullptr until wire_servo_bus()).
  ServoBusEndpoint* servo_bus() { return servo_bus_.get(); }
  SimProcessor* servo_bus_master() { return servo_bus_master_; }

  // --- wiring simulated processors to the robot (extension points) ---
  // A processor is added with harness().add_processor(name, period) and its application bound to
  // its `step`; the calls below say which of the robot's signals its board sees. They only record
  // the board: what happens when is in tick()'s phases write_board_inputs(), read_board_outputs()
  // and exchange_servo_bus(), so the order of these calls does not matter.

  /// A simulated lower brain (TM4C) board: every tick its foot-contact inputs follow the feet,
  /// its ADC pins read the two battery nets through the board divider, and its leg power outputs
  /// (kLegPower1..4) switch the servo power of the legs (from the next physics step).
  void wire_lower_brain(SimProcessor& p);
  /// A simulated motion brain (RM48) board: its IMU gets a new sample at the IMU rate.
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
  // The phases of tick(), in order.
  void command_test_controller(int64_t t_us);
  void write_board_inputs();
  void step_firmware_processors();
  void step_physics();
  void sample_sensors(int64_t t_us);
  void publish_samples(int64_t t_us);
  void read_board_outputs();
  void exchange_servo_bus(int64_t t_us);
  void publish_run_status(int64_t t_us);

  void place_robot();
  void check_start_clear() const;
  [[noreturn]] void fail_diverged();
  void check_log();

  /// What sample_sensors() took in this tick, for publish_samples().
  struct TickSamples {
    bool imu = false;
    hal::ImuSample imu_sample{};
    std::vector<const std::vector<float>*> lidar_ranges;  ///< per LIDAR; nullptr: not due
    bool joint_feedback = false;
    JointFeedbackSample joint_feedback_sample;
    bool battery = false;
  };

  Scenario scenario_;
  RunOptions options_;
  const RobotModel& model_;
  std::unique_ptr<lcm::LCM> lcm_;
  int64_t stamp_us_ = 0;  ///< time at the end of the current physics step (log stamps)
  std::unique_ptr<EventLogWriter> log_;
  std::unique_ptr<World> world_;
  std::unique_ptr<SilHarness> harness_;
  std::unique_ptr<StandController> controller_;
  std::unique_ptr<FirmwareRig> firmware_;
  std::unique_ptr<ImuSensor> imu_;
  std::vector<std::unique_ptr<LidarSensor>> lidars_;
  std::unique_ptr<BatteryModel> battery_;
  std::unique_ptr<RunMetrics> metrics_;
  int64_t step_us_ = 1000;
  int64_t goal_period_us_ = 20000;
  int64_t imu_period_us_ = 10000;
  int64_t feedback_period_us_ = 20000;
  int64_t truth_period_us_ = 10000;
  std::vector<int64_t> lidar_period_us_;
  uint8_t ik_status_ = 0;
  std::array<bool, kLegCount> leg_power_{{true, true, true, true}};
  TickSamples samples_;
  std::vector<ports::host::HostBoard*> lower_brain_boards_;
  std::vector<ports::host::HostBoard*> motion_brain_boards_;
  std::unique_ptr<ServoBusEndpoint> servo_bus_;
  LcmUartReceiver* servo_bus_master_rx_ = nullptr;
  LcmUartSender* servo_bus_master_tx_ = nullptr;
  SimProcessor* servo_bus_master_ = nullptr;
  RemoteProcessors* remote_ = nullptr;
  RunSummary summary_;
};

}  // namespace bluefoot::sim
