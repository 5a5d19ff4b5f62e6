#include "run/simulation.h"

#include <chrono>
#include <cmath>

#include "bluefoot/lcmt_battery.hpp"
#include "bluefoot/lcmt_imu.hpp"
#include "bluefoot/lcmt_joint_feedback.hpp"
#include "bluefoot/lcmt_lidar_scan.hpp"
#include "bluefoot/lcmt_sim_truth.hpp"
#include "link/table2_links.h"
#include "run/servo_bus_substeps.h"
#include "support/rng.h"
#include "world/servo_model.h"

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

StandControllerConfig controller_config(const ControllerConfig& c) {
  StandControllerConfig s;
  s.sit_s = c.sit_s;
  s.rise_s = c.rise_s;
  s.sit_height_m = c.sit_height_m;
  s.stand_height_m = c.stand_height_m;
  s.foot_radius_m = c.foot_radius_m;
  return s;
}

}  // namespace

Simulation::Simulation(const Scenario& scenario, const RunOptions& options)
    : scenario_(scenario), options_(options), model_(bluefoot_default_model()) {
  lcm_ = std::make_unique<lcm::LCM>("memq://");
  if (!options_.log_path.empty()) {
    log_ = std::make_unique<EventLogWriter>(*lcm_, options_.log_path, &stamp_us_);
  }
  scenario_.world.gravity_mps2 = static_cast<double>(model_.gravity_mps2);
  scenario_.world.physics.step_s = 1.0 / static_cast<double>(model_.rates.simulator_hz);
  step_us_ = static_cast<int64_t>(std::llround(scenario_.world.physics.step_s * 1e6));
  scenario_.world.terrain.seed = derive_seed(scenario_.seed, "terrain");
  world_ = std::make_unique<World>(model_, scenario_.world);
  harness_ = std::make_unique<SilHarness>(*lcm_, step_us_);
  controller_ = std::make_unique<StandController>(model_, controller_config(scenario_.controller));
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
  }
  battery_ = std::make_unique<BatteryModel>(scenario_.battery, model_.servo);
  place_robot();
  const Eigen::Matrix3d base = world_->terrain().base_rotation();
  const Eigen::Vector3d heading = base * Eigen::Vector3d(std::cos(scenario_.start_yaw_rad),
                                                         std::sin(scenario_.start_yaw_rad), 0);
  metrics_ = std::make_unique<RunMetrics>(*world_, heading,
                                          0.5 * static_cast<double>(model_.standing_height_m));
  // The physics and the sensors run after the processors in each harness tick.
  harness_->add_post_step([this](int64_t t_us) {
    stamp_us_ = t_us + step_us_;
    const auto t0 = Clock::now();
    world_->step();
    summary_.physics_wall_s += seconds_since(t0);
    run_sensors(stamp_us_);
    if (options_.publish) {
      publish_truth(stamp_us_);
    }
    metrics_->sample(*world_, controller_->standing(world_->time_s()));
  });
}

Simulation::~Simulation() = default;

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

void Simulation::run_sensors(int64_t t_us) {
  if (!options_.sensors) {
    return;
  }
  const auto t0 = Clock::now();
  std::array<double, kJointCount> tau{};
  for (int k = 0; k < kJointCount; ++k) {
    tau[static_cast<size_t>(k)] = world_->tau(k);
  }
  battery_->step(scenario_.world.physics.step_s, tau, leg_power_);
  if (scenario_.imu_enabled) {
    imu_->after_step(*world_);
    if (t_us % imu_period_us_ == 0) {
      const hal::ImuSample s = imu_->sample(*world_, static_cast<uint64_t>(t_us));
      for (ports::host::HostBoard* b : imu_boards_) {
        b->imu.set_sample(s);
      }
      if (options_.publish) {
        bluefoot::lcmt_imu m;
        m.utime = t_us;
        for (int i = 0; i < 3; ++i) {
          m.gyro_radps[i] = s.gyro_radps[i];
          m.accel1_mps2[i] = s.accel1_mps2[i];
          m.accel2_mps2[i] = s.accel2_mps2[i];
          m.mag_T[i] = s.mag_T[i];
        }
        lcm_->publish("IMU", &m);
      }
    }
  }
  for (size_t i = 0; i < lidars_.size(); ++i) {
    LidarSensor& l = *lidars_[i];
    if (t_us % period_us(l.config().rate_hz, step_us_) != 0) {
      continue;
    }
    const std::vector<float>& r =
        l.scan(world_->environment_space(), l.sensor_pose(world_->trunk_pose()));
    if (options_.publish) {
      bluefoot::lcmt_lidar_scan m;
      m.utime = t_us;
      m.sensor = l.config().model;
      m.angle_min_rad = static_cast<float>(l.config().angle_min_rad);
      m.angle_increment_rad = static_cast<float>(l.config().angle_increment_rad);
      m.range_min_m = static_cast<float>(l.config().range_min_m);
      m.range_max_m = static_cast<float>(l.config().range_max_m);
      m.num_ranges = static_cast<int32_t>(r.size());
      m.ranges_m = r;
      lcm_->publish("LIDAR_" + l.config().model, &m);
    }
  }
  if (t_us % feedback_period_us_ == 0 && options_.publish) {
    bluefoot::lcmt_joint_feedback m;
    m.utime = t_us;
    for (int k = 0; k < kJointCount; ++k) {
      const int32_t steps = servo_steps_from_rad(model_.servo, world_->q(k));
      const int16_t load = servo_load_raw(model_.servo, world_->tau(k));
      m.position_steps[k] = static_cast<int16_t>(steps);
      m.load_raw[k] = load;
      m.position_rad[k] = static_cast<float>(servo_rad_from_steps(model_.servo, steps));
      m.load_Nm[k] = static_cast<float>(servo_load_Nm_from_raw(model_.servo, load));
    }
    lcm_->publish("JOINT_FEEDBACK", &m);
  }
  if (t_us % 100000 == 0 && options_.publish) {
    const BatteryState& b = battery_->state();
    bluefoot::lcmt_battery m;
    m.utime = t_us;
    m.net1_volts = static_cast<float>(b.net1_volts);
    m.net2_volts = static_cast<float>(b.net2_volts);
    m.net1_current_A = static_cast<float>(b.net1_current_A);
    m.net2_current_A = static_cast<float>(b.net2_current_A);
    m.net1_charge_Ah = static_cast<float>(b.net1_charge_Ah);
    m.net2_charge_Ah = static_cast<float>(b.net2_charge_Ah);
    lcm_->publish("BATTERY", &m);
  }
  summary_.sensors_wall_s += seconds_since(t0);
}

void Simulation::publish_truth(int64_t t_us) {
  if (t_us % truth_period_us_ != 0) {
    return;
  }
  const Pose T = world_->trunk_pose();
  bluefoot::lcmt_sim_truth m;
  m.utime = t_us;
  const Eigen::Quaterniond qt(T.linear());
  const Eigen::Vector3d rpy = rpy_from_rotation(T.linear());
  const Eigen::Vector3d v = world_->trunk_velocity_W();
  const Eigen::Vector3d w_B = T.linear().transpose() * world_->trunk_angular_velocity_W();
  for (int i = 0; i < 3; ++i) {
    m.p_WB_m[i] = T.translation()[i];
    m.rpy_rad[i] = rpy[i];
    m.v_WB_mps[i] = v[i];
    m.w_WB_B_radps[i] = w_B[i];
    m.total_contact_force_W_N[i] = static_cast<float>(world_->total_contact_force_W()[i]);
  }
  m.q_WB[0] = qt.w();
  m.q_WB[1] = qt.x();
  m.q_WB[2] = qt.y();
  m.q_WB[3] = qt.z();
  for (int k = 0; k < kJointCount; ++k) {
    m.q_rad[k] = static_cast<float>(world_->q(k));
    m.qd_radps[k] = static_cast<float>(world_->qd(k));
    m.tau_Nm[k] = static_cast<float>(world_->tau(k));
    m.q_ref_rad[k] = static_cast<float>(world_->q_ref(k));
  }
  for (int leg = 0; leg < kLegCount; ++leg) {
    m.foot_contact[leg] = world_->foot_contact(leg);
    const Eigen::Vector3d f = world_->foot_force_W(leg);
    for (int i = 0; i < 3; ++i) {
      m.foot_force_W_N[leg][i] = static_cast<float>(f[i]);
    }
  }
  lcm_->publish("SIM_TRUTH", &m);
}

void Simulation::step() {
  const int64_t t_us = harness_->now_us();
  if (!servo_bus_ && t_us % goal_period_us_ == 0) {
    // Goal positions arrive at the servo bus rate (thesis 4.3: 50 Hz).
    uint8_t status = 0;
    const std::array<double, kJointCount> q = controller_->goals(world_->time_s(), &status);
    ik_status_ = static_cast<uint8_t>(ik_status_ | status);
    for (int k = 0; k < kJointCount; ++k) {
      world_->set_goal(k, q[static_cast<size_t>(k)]);
    }
  }
  const auto t0 = Clock::now();
  harness_->step();
  summary_.publish_wall_s += seconds_since(t0);
  if (options_.publish && harness_->now_us() % 1000000 == 0) {
    const bluefoot::lcmt_run_metrics m =
        metrics_->message(stamp_us_, world_->time_s(), scenario_.seed);
    lcm_->publish("RUN_METRICS", &m);
    harness_->publish_link_stats();
    if (servo_bus_) {
      const bluefoot::lcmt_link_stats st = servo_bus_->stats(
          harness_->now_us(), static_cast<int64_t>(servo_bus_master_rx_->uart().rx_overruns()));
      lcm_->publish("LINK_STATS", &st);
    }
    harness_->handle_pending_messages();
  }
  ++k_;
}

void Simulation::wire_lower_brain(SimProcessor& p) {
  ports::host::HostBoard* board = &p.board;
  harness_->add_pre_step([this, board](int64_t) {
    for (int leg = 0; leg < kLegCount; ++leg) {
      const auto in =
          static_cast<hal::DigitalIn>(static_cast<int>(hal::DigitalIn::kFootContact1) + leg);
      board->gpio.set_input(in, world_->foot_contact(leg));
    }
    const BatteryState& b = battery_->state();
    const double k = scenario_.battery.adc_divider;
    board->adc.set_pin_volts(hal::AnalogIn::kBatteryComputeNet,
                             static_cast<float>(b.net1_volts * k));
    board->adc.set_pin_volts(hal::AnalogIn::kBatteryMotorNet, static_cast<float>(b.net2_volts * k));
  });
  // The power switches take effect from the next physics step.
  harness_->add_post_step([this, board](int64_t) {
    for (int leg = 0; leg < kLegCount; ++leg) {
      const auto out =
          static_cast<hal::DigitalOut>(static_cast<int>(hal::DigitalOut::kLegPower1) + leg);
      leg_power_[static_cast<size_t>(leg)] = board->gpio.output_state(out);
      world_->set_leg_power(leg, leg_power_[static_cast<size_t>(leg)]);
    }
  });
}

void Simulation::wire_motion_brain(SimProcessor& p) {
  imu_boards_.push_back(&p.board);
}

ServoBusEndpoint& Simulation::wire_servo_bus(SimProcessor& p, const LineConfig& config,
                                             ServoBusTurnaround turnaround) {
  const auto& link = kTable2Links[1];  // TM4C UART2 <-> AX-12 network
  LineConfig line = config;
  line.seed = derive_seed(scenario_.seed, link.a_to_b);
  const SilHarness::DeviceLink ends =
      harness_->connect_device(link.a_to_b, link.b_to_a, p, hal::UartId::kServoBus, line);
  line.seed = derive_seed(scenario_.seed, link.b_to_a);
  servo_bus_ = std::make_unique<ServoBusEndpoint>(*lcm_, link.a_to_b, link.b_to_a, line,
                                                  model_.servo, p.board.gpio);
  // The direction pin's losses show in both directions' lcmt_link_stats.
  ends.to_device->set_half_duplex_counters(&servo_bus_->wire().to_devices());
  ServoBusEndpoint* ep = servo_bus_.get();
  ends.from_device->set_gate([ep](const LineByte& b) { return ep->reaches_master(b); });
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
  // After the physics of each tick: goals that arrived take effect from the next step, present
  // values follow the joints, status packets released before the next tick go on the line.
  harness_->add_post_step([this](int64_t t_us) {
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
    if (servo_bus_master_->poll) {
      exchange_servo_bus_substeps(*lcm_, *servo_bus_, *servo_bus_master_tx_, *servo_bus_master_rx_,
                                  *servo_bus_master_, t_us, step_us_);
    } else {
      servo_bus_->pump(t_us * 1000, (t_us + step_us_) * 1000);
    }
  });
  return *servo_bus_;
}

RunSummary Simulation::run() {
  const auto t0 = Clock::now();
  const int64_t steps = static_cast<int64_t>(std::llround(scenario_.duration_s * 1e6)) / step_us_;
  for (int64_t i = 0; i < steps; ++i) {
    step();
    if (options_.progress && harness_->now_us() % 1000000 == 0) {
      options_.progress(world_->time_s(), scenario_.duration_s);
    }
  }
  summary_.metrics = metrics_->message(stamp_us_, world_->time_s(), scenario_.seed);
  summary_.standing_samples = metrics_->active_samples();
  lcm_->publish("RUN_METRICS", &summary_.metrics);
  harness_->handle_pending_messages();
  summary_.steps = steps;
  summary_.log_events = log_ ? log_->events() : 0;
  summary_.wall_time_s = seconds_since(t0);
  // publish_wall_s so far covers the whole harness tick; take the physics and sensors out.
  summary_.publish_wall_s -= summary_.physics_wall_s + summary_.sensors_wall_s;
  summary_.ik_status = ik_status_;
  return summary_;
}

}  // namespace bluefoot::sim
