#include "run/simulation.h"

#include <chrono>
#include <cmath>

#include "firmware/firmware_rig.h"
#include "link/table2_links.h"
#include "run/servo_bus_substeps.h"
#include "support/rng.h"

namespace bluefoot::sim {

namespace {

using Clock = std::chrono::steady_clock;  // wall time for the summary only, never in the sim

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

int64_t period_us(double rate_hz, int64_t step_us) {
  const int64_t p = static_cast<int64_t>(std::llround(1e6 / rate_hz));
  // A multiple of the physics step, at least one step.
  return std::max<int64_t>(step_us, (p / step_us) * step_us);
}

}  // namespace

Simulation::Simulation(const Scenario& scenario, const RunOptions& options)
    : scenario_(scenario), options_(options), model_(bluefoot_default_model()) {
  if (!(scenario_.duration_s >= kMinDuration_s && scenario_.duration_s <= kMaxDuration_s)) {
    // (A Scenario built in code: the parser and the overrides refuse these already.)
    throw ScenarioError(scenario_.source + ": key 'duration_s': expected a number (s) in [" +
                        std::to_string(kMinDuration_s) + ", " + std::to_string(kMaxDuration_s) +
                        "], got " + std::to_string(scenario_.duration_s));
  }
  lcm_ = std::make_unique<lcm::LCM>("memq://");
  if (!options_.log_path.empty()) {
    log_ = std::make_unique<EventLogWriter>(*lcm_, options_.log_path, &stamp_us_);
    if (!log_->ok()) {
      throw SimulationError(
          SimulationError::Kind::kLog,
          options_.log_path + ": cannot open the log for writing: " + log_->error());
    }
  }
  scenario_.world.gravity_mps2 = static_cast<double>(model_.gravity_mps2);
  scenario_.world.physics.step_s = 1.0 / static_cast<double>(model_.rates.simulator_hz);
  step_us_ = static_cast<int64_t>(std::llround(scenario_.world.physics.step_s * 1e6));
  scenario_.world.terrain.seed = derive_seed(scenario_.seed, "terrain");
  if (scenario_.goal_xy_m) {  // `random_boxes:` (nav_*): the seed picks the world
    const std::vector<BoxObstacle> boxes =
        random_boxes(scenario_.random_boxes, scenario_.seed, scenario_.start_xyz_m.head<2>(),
                     *scenario_.goal_xy_m, scenario_.world.obstacles);
    scenario_.world.obstacles.insert(scenario_.world.obstacles.end(), boxes.begin(), boxes.end());
  }
  world_ = std::make_unique<World>(model_, scenario_.world);
  harness_ = std::make_unique<SilHarness>(options_.node_lcm != nullptr ? *options_.node_lcm : *lcm_,
                                          step_us_);
  harness_->set_local_filter(options_.processor_is_local);
  controller_ = std::make_unique<StandController>(model_, scenario_.controller);
  goal_period_us_ = period_us(static_cast<double>(model_.rates.servo_command_hz), step_us_);
  const double imu_hz = scenario_.imu.rate_hz > 0.0 ? scenario_.imu.rate_hz
                                                    : static_cast<double>(model_.rates.rm48_hz);
  imu_period_us_ = period_us(imu_hz, step_us_);
  const double fb_hz = scenario_.feedback_rate_hz > 0.0
                           ? scenario_.feedback_rate_hz
                           : static_cast<double>(model_.rates.servo_command_hz);
  feedback_period_us_ = period_us(fb_hz, step_us_);
  truth_period_us_ = period_us(scenario_.truth_rate_hz, step_us_);
  imu_ = std::make_unique<ImuSensor>(scenario_.imu, derive_seed(scenario_.seed, "imu"));
  for (size_t i = 0; i < scenario_.lidars.size(); ++i) {
    const std::string stream = "lidar" + std::to_string(i);
    lidars_.push_back(std::make_unique<LidarSensor>(scenario_.lidars[i],
                                                    derive_seed(scenario_.seed, stream.c_str())));
    lidar_period_us_.push_back(period_us(scenario_.lidars[i].rate_hz, step_us_));
  }
  samples_.lidar_ranges.assign(lidars_.size(), nullptr);
  battery_ = std::make_unique<BatteryModel>(scenario_.battery, model_.servo);
  place_robot();
  check_start_clear();
  const Eigen::Matrix3d base = world_->terrain().base_rotation();
  const Eigen::Vector3d heading = base * Eigen::Vector3d(std::cos(scenario_.start_yaw_rad),
                                                         std::sin(scenario_.start_yaw_rad), 0);
  metrics_ = std::make_unique<RunMetrics>(*world_, heading,
                                          0.5 * static_cast<double>(model_.standing_height_m));
  // Controller `type: firmware`: the motion brain and the lower brain in SIL
  // (sim/firmware/firmware_rig.h) add their processors, links and hooks; the test controller then
  // sends nothing. `type: lower_brain` (the name of the lower brain's own chain before the motion
  // brain ran there) is the same rig.
  if (scenario_.controller_type == "firmware" || scenario_.controller_type == "lower_brain") {
    firmware_ = std::make_unique<FirmwareRig>(*this);
  }
}

Simulation::~Simulation() = default;

void Simulation::check_start_clear() const {
  const std::vector<std::string> hits = world_->start_overlaps();
  if (hits.empty()) {
    return;
  }
  // ODE cannot separate bodies that start inside each other: it flings them apart or fails.
  const std::string& what = hits.front();
  const bool terrain = what == "terrain";
  throw ScenarioError(
      scenario_.source + ": key '" + (terrain ? std::string("terrain") : what) + "': expected " +
      (terrain ? "terrain clear of the robot at its start (a step or stairs under it, a rough "
                 "patch without a flat start, or a sitting height below the trunk's)"
               : "an obstacle clear of the robot at its start") +
      ", got one the robot stands inside (start_xyz_m [" +
      std::to_string(scenario_.start_xyz_m.x()) + ", " + std::to_string(scenario_.start_xyz_m.y()) +
      ", " + std::to_string(scenario_.start_xyz_m.z()) + "])");
}

void Simulation::fail_diverged() {
  const Divergence& d = world_->divergence();
  std::string cause;
  const double t = d.time_s;
  for (const Disturbance& x : scenario_.world.disturbances) {
    const double end = x.time_s + std::max(x.duration_s, scenario_.world.physics.step_s);
    if (t >= x.time_s - 1e-9 && t <= end + 0.2) {
      cause = "the disturbance at " + std::to_string(x.time_s) + " s (force " +
              std::to_string(x.force_W_N.norm()) + " N, impulse " +
              std::to_string(x.impulse_W_Ns.norm()) + " N s) is more than the solver resolves";
      break;
    }
  }
  if (cause.empty() && d.what.rfind("ODE", 0) == 0) {
    cause = "ODE could not solve the step";
  }
  if (cause.empty()) {
    const std::string m = World::last_ode_message();
    cause = m.empty() ? "an unstable physics setting (physics.contact_cfm, contact_erp, "
                        "armature_kgm2) or a terrain the contacts cannot hold"
                      : "ODE warned: " + m;
  }
  std::string log_note;
  if (log_) {
    log_->flush();  // what was written until now stays readable
    log_note = "; the log up to then is in " + options_.log_path;
  }
  throw SimulationError(SimulationError::Kind::kDiverged,
                        scenario_.source + ": the simulation diverged at t = " + std::to_string(t) +
                            " s (" + d.what + "); likely cause: " + cause + log_note);
}

void Simulation::check_log() {
  if (log_ && log_->failed()) {
    throw SimulationError(SimulationError::Kind::kLog,
                          options_.log_path + ": writing the log failed at t = " +
                              std::to_string(world_->time_s()) + " s: " + log_->error());
  }
}

void Simulation::place_robot() {
  // Sitting pose from the controller at t = 0, the trunk at the sitting height above the ground
  // (along its normal), turned with the ground and the start heading. 2 mm of clearance.
  const std::array<double, kJointCount> q = controller_->goals(0.0, &ik_status_);
  const Eigen::Matrix3d base = world_->terrain().base_rotation();
  Eigen::Vector3d p = scenario_.start_xyz_m;
  p.z() = world_->terrain().height_at(p.x(), p.y());
  p += base.col(2) * (scenario_.controller.sit_height_m + 0.002);
  Pose T = Pose::Identity();
  T.translation() = p;
  T.linear() =
      base *
      Eigen::AngleAxisd(scenario_.start_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  world_->place_robot(T, q);
}

// One tick at time t (harness().now_us()), the physics step taking the world to t + step.
// Every phase is one call; a new simulated part gets its own phase here, in its place.
void Simulation::tick() {
  const auto t0 = Clock::now();
  const int64_t t_us = harness_->now_us();
  // 1. The test controller sends goal positions, until a servo bus is wired (then only the bus
  //    moves the joints).
  command_test_controller(t_us);
  // 2. Bytes that have arrived on the simulated lines by t reach the receiving UARTs.
  harness_->deliver_bytes();
  // 3. The robot's signals reach the boards: foot switches, battery ADC pins, the IMU sample of
  //    the last tick. Then the harness's own pre-step hooks (HalDemo, tests).
  write_board_inputs();
  harness_->run_pre_hooks();
  // 4. Every firmware processor due at t steps once: the lower brain, the motion brain, the
  //    upper brain (whatever was added with harness().add_processor()).
  step_firmware_processors();
  // 5. The lines carry the bytes the processors started sending in [t, t + step).
  if (remote_ != nullptr) {
    remote_->pump_lines(t_us);  // multi-process: the nodes' lines too, in their place
  } else {
    harness_->pump_lines();
  }
  // 6. Physics: servo torques, disturbances, contacts, one ODE step to t + step.
  stamp_us_ = t_us + step_us_;
  step_physics();
  if (world_->divergence().diverged) {
    fail_diverged();  // stops the run: nothing below would be physical
  }
  // 7. Sensors are sampled at their rates (the battery integrates every step); nothing is
  //    published yet.
  sample_sensors(stamp_us_);
  // 8. The samples of this tick and the ground truth go on LCM (and so into the log).
  if (options_.publish) {
    publish_samples(stamp_us_);
  }
  // Attitude and height count once the robot stands: the motion brain says when it does.
  metrics_->sample(*world_,
                   firmware_ ? firmware_->standing() : controller_->standing(world_->time_s()));
  // 9. The boards' outputs reach the robot: leg power switches take effect from the next step.
  read_board_outputs();
  // 10. The servo bus: goals that arrived take effect from the next step, present values
  //     follow the joints, status packets released before the next tick go on the line.
  exchange_servo_bus(t_us);
  harness_->run_post_hooks();
  // 11. LCM messages are handled (the log is written), and time advances to t + step.
  harness_->handle_pending_messages();
  check_log();
  harness_->advance();
  // 12. Once a second: run metrics and link statistics.
  publish_run_status(harness_->now_us());
  summary_.publish_wall_s += seconds_since(t0);
}

void Simulation::command_test_controller(int64_t t_us) {
  if (servo_bus_ || firmware_ || t_us % goal_period_us_ != 0) {
    return;
  }
  // Goal positions arrive at the servo bus rate (thesis 4.3: 50 Hz).
  uint8_t status = 0;
  const std::array<double, kJointCount> q = controller_->goals(world_->time_s(), &status);
  ik_status_ = static_cast<uint8_t>(ik_status_ | status);
  for (int k = 0; k < kJointCount; ++k) {
    world_->set_goal(k, q[static_cast<size_t>(k)]);
  }
}

void Simulation::write_board_inputs() {
  const BatteryState& b = battery_->state();
  const double divider = scenario_.battery.adc_divider;
  for (ports::host::HostBoard* board : lower_brain_boards_) {
    for (int leg = 0; leg < kLegCount; ++leg) {
      const auto in =
          static_cast<hal::DigitalIn>(static_cast<int>(hal::DigitalIn::kFootContact1) + leg);
      board->gpio.set_input(in, world_->foot_contact(leg));
    }
    board->adc.set_pin_volts(hal::AnalogIn::kBatteryComputeNet,
                             static_cast<float>(b.net1_volts * divider));
    board->adc.set_pin_volts(hal::AnalogIn::kBatteryMotorNet,
                             static_cast<float>(b.net2_volts * divider));
  }
  if (samples_.imu) {
    for (ports::host::HostBoard* board : motion_brain_boards_) {
      board->imu.set_sample(samples_.imu_sample);
    }
  }
}

void Simulation::step_firmware_processors() {
  harness_->step_processors();
  if (remote_ != nullptr) {
    remote_->step(harness_->now_us());  // multi-process: the nodes step now
  }
}

void Simulation::step_physics() {
  const auto t0 = Clock::now();
  world_->step();
  summary_.physics_wall_s += seconds_since(t0);
}

void Simulation::sample_sensors(int64_t t_us) {
  samples_.imu = false;
  samples_.joint_feedback = false;
  samples_.battery = false;
  std::fill(samples_.lidar_ranges.begin(), samples_.lidar_ranges.end(), nullptr);
  if (!options_.sensors) {
    return;
  }
  const auto t0 = Clock::now();
  std::array<double, kJointCount> tau{};
  for (int k = 0; k < kJointCount; ++k) {
    tau[static_cast<size_t>(k)] = world_->tau(k);
  }
  battery_->step(scenario_.world.physics.step_s, tau, leg_power_);
  samples_.battery = t_us % kBatteryPeriod_us == 0;
  if (scenario_.imu_enabled) {
    imu_->after_step(*world_);  // the accelerometers differentiate every step
    if (t_us % imu_period_us_ == 0) {
      samples_.imu_sample = imu_->sample(*world_, static_cast<uint64_t>(t_us));
      samples_.imu = true;
    }
  }
  for (size_t i = 0; i < lidars_.size(); ++i) {
    if (t_us % lidar_period_us_[i] == 0) {
      LidarSensor& l = *lidars_[i];
      samples_.lidar_ranges[i] =
          &l.scan(world_->environment_space(), l.sensor_pose(world_->trunk_pose()));
    }
  }
  if (t_us % feedback_period_us_ == 0) {
    samples_.joint_feedback_sample = sample_joint_feedback(*world_);
    samples_.joint_feedback = true;
  }
  summary_.sensors_wall_s += seconds_since(t0);
}

void Simulation::publish_samples(int64_t t_us) {
  if (samples_.imu) {
    const bluefoot::lcmt_imu m = imu_message(t_us, samples_.imu_sample);
    lcm_->publish("IMU", &m);
  }
  for (size_t i = 0; i < lidars_.size(); ++i) {
    if (samples_.lidar_ranges[i] != nullptr) {
      const LidarConfig& c = lidars_[i]->config();
      const bluefoot::lcmt_lidar_scan m = lidar_message(t_us, c, *samples_.lidar_ranges[i]);
      lcm_->publish("LIDAR_" + c.model, &m);
    }
  }
  if (samples_.joint_feedback) {
    const bluefoot::lcmt_joint_feedback m =
        joint_feedback_message(t_us, model_.servo, samples_.joint_feedback_sample);
    lcm_->publish("JOINT_FEEDBACK", &m);
  }
  if (samples_.battery) {
    const bluefoot::lcmt_battery m = battery_message(t_us, battery_->state());
    lcm_->publish("BATTERY", &m);
  }
  if (t_us % truth_period_us_ == 0) {
    const bluefoot::lcmt_sim_truth m = truth_message(t_us, *world_);
    lcm_->publish("SIM_TRUTH", &m);
  }
}

void Simulation::read_board_outputs() {
  for (ports::host::HostBoard* board : lower_brain_boards_) {
    for (int leg = 0; leg < kLegCount; ++leg) {
      const auto out =
          static_cast<hal::DigitalOut>(static_cast<int>(hal::DigitalOut::kLegPower1) + leg);
      leg_power_[static_cast<size_t>(leg)] = board->gpio.output_state(out);
      world_->set_leg_power(leg, leg_power_[static_cast<size_t>(leg)]);
    }
  }
}

void Simulation::exchange_servo_bus(int64_t t_us) {
  if (!servo_bus_) {
    return;
  }
  Ax12Bus& bus = servo_bus_->bus();
  const double volts = battery_->state().net2_volts;
  for (int k = 0; k < kJointCount; ++k) {
    double q = 0.0;
    if (bus.take_goal(k, q)) {
      world_->set_goal(k, q);
    }
    world_->set_joint_enabled(k, bus.torque_enabled(k));
    bus.set_present(k, world_->q(k), world_->qd(k), world_->tau(k), volts);
  }
  if (!servo_bus_master_->local) {
    if (remote_ != nullptr) {
      remote_->exchange_servo_bus(t_us);  // multi-process: the same sub-steps with the node
    }
  } else if (servo_bus_master_->poll) {
    // A master with work between its steps (the lower brain's poll_bus): at its own pace.
    exchange_servo_bus_substeps(*lcm_, *servo_bus_, *servo_bus_master_tx_, *servo_bus_master_rx_,
                                *servo_bus_master_, t_us, step_us_);
  } else {
    servo_bus_->pump(t_us * 1000, (t_us + step_us_) * 1000);
  }
}

void Simulation::publish_run_status(int64_t t_us) {
  if (!options_.publish || t_us % kRunMetricsPeriod_us != 0) {
    return;
  }
  const bluefoot::lcmt_run_metrics m =
      metrics_->message(stamp_us_, world_->time_s(), scenario_.seed);
  lcm_->publish("RUN_METRICS", &m);
  if (remote_ != nullptr) {
    remote_->publish_link_stats(t_us);  // multi-process: also the lines the nodes send on
  } else {
    harness_->publish_link_stats();
  }
  if (servo_bus_) {
    int64_t overruns = 0;  // of the master's receiver, wherever it is
    if (servo_bus_master_rx_ != nullptr) {
      overruns = static_cast<int64_t>(servo_bus_master_rx_->uart().rx_overruns());
    } else if (remote_ != nullptr) {
      overruns = remote_->rx_overruns(table2_link(hal::UartId::kServoBus).b_to_a);
    }
    const bluefoot::lcmt_link_stats st = servo_bus_->stats(t_us, overruns);
    lcm_->publish("LINK_STATS", &st);
  }
  harness_->handle_pending_messages();
}

void Simulation::wire_lower_brain(SimProcessor& p) {
  lower_brain_boards_.push_back(&p.board);
}

void Simulation::wire_motion_brain(SimProcessor& p) {
  motion_brain_boards_.push_back(&p.board);
}

ServoBusEndpoint& Simulation::wire_servo_bus(SimProcessor& p, const LineConfig& config,
                                             ServoBusTurnaround turnaround) {
  const Table2Link& link = table2_link(hal::UartId::kServoBus);  // TM4C UART2 <-> AX-12 bus
  LineConfig line = config;
  line.seed = derive_seed(scenario_.seed, link.a_to_b);
  const SilHarness::DeviceLink ends =
      harness_->connect_device(link.a_to_b, link.b_to_a, p, hal::UartId::kServoBus, line);
  line.seed = derive_seed(scenario_.seed, link.b_to_a);
  servo_bus_ = std::make_unique<ServoBusEndpoint>(*lcm_, link.a_to_b, link.b_to_a, line,
                                                  model_.servo, p.board.gpio);
  // The direction pin's losses show in both directions' lcmt_link_stats. Where the master is
  // stepped in another process its line ends are there, and the servos' process applies the
  // gate before the bytes cross (sim/run/lockstep_sim.h); on a lockstep node the servos here
  // are silent, so their wire decides nothing.
  ServoBusEndpoint* ep = servo_bus_.get();
  if (ends.to_device != nullptr) {
    ends.to_device->set_half_duplex_counters(&servo_bus_->wire().to_devices());
  }
  if (ends.from_device != nullptr && options_.node_lcm == nullptr) {
    ends.from_device->set_gate([ep](const LineByte& b) { return ep->reaches_master(b); });
  }
  servo_bus_master_rx_ = ends.from_device;
  servo_bus_master_tx_ = ends.to_device;
  servo_bus_master_ = &p;
  if (turnaround == ServoBusTurnaround::kUartDriver) {
    p.board.uart_at(hal::UartId::kServoBus)
        .set_half_duplex(&p.board.gpio, hal::DigitalOut::kServoBusTxEnable);
  }
  for (int k = 0; k < kJointCount; ++k) {
    world_->set_joint_enabled(k, false);  // AX-12A power-up default: Torque Enable 0
  }
  return *servo_bus_;
}

RunSummary Simulation::run() {
  const auto t0 = Clock::now();
  const int64_t steps = static_cast<int64_t>(std::llround(scenario_.duration_s * 1e6)) / step_us_;
  int64_t done = 0;
  for (; done < steps; ++done) {
    if (options_.stop && options_.stop()) {
      summary_.interrupted = true;
      break;
    }
    tick();
    if (options_.progress && harness_->now_us() % kRunMetricsPeriod_us == 0) {
      options_.progress(world_->time_s(), scenario_.duration_s);
    }
  }
  summary_.metrics = metrics_->message(stamp_us_, world_->time_s(), scenario_.seed);
  summary_.standing_samples = metrics_->active_samples();
  lcm_->publish("RUN_METRICS", &summary_.metrics);
  harness_->handle_pending_messages();
  if (log_) {
    log_->flush();  // a full disk shows here at the latest
  }
  check_log();
  summary_.steps = done;
  summary_.log_events = log_ ? log_->events() : 0;
  summary_.wall_time_s = seconds_since(t0);
  // publish_wall_s so far covers whole ticks; take the physics and sensors out.
  summary_.publish_wall_s -= summary_.physics_wall_s + summary_.sensors_wall_s;
  summary_.ik_status = ik_status_;
  return summary_;
}

}  // namespace bluefoot::sim
