#include "run/simulation.h"
#include "world/servo_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

namespace bluefoot::sim {
namespace {

Scenario scenario(const char* name) {
  return load_scenario(std::string(BLUEFOOT_SCENARIO_DIR) + "/" + name + ".yaml");
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string temp_path(const char* name) {
  return ::testing::TempDir() + "/" + name;
}

void expect_stands(const Scenario& s) {
  RunOptions o;
  Simulation sim(s, o);
  const RunSummary r = sim.run();
  const auto& m = r.metrics;
  EXPECT_NEAR(m.sim_time_s, 60.0, 1e-9);
  EXPECT_EQ(m.falls, 0);
  EXPECT_EQ(r.ik_status, 0);
  // Standing height 0.145 m less the servos' compliance under load.
  EXPECT_GT(m.min_trunk_height_m, 0.135);
  EXPECT_LT(m.peak_roll_rad, 0.02);
  EXPECT_LT(m.peak_pitch_rad, 0.02);
  // No creep: less than 5 mm of travel over the minute.
  EXPECT_LT(std::fabs(m.distance_m), 0.005);
  EXPECT_LT(std::fabs(m.lateral_drift_m), 0.005);
  for (int leg = 0; leg < kLegCount; ++leg) {
    EXPECT_TRUE(sim.world().foot_contact(leg)) << leg;
  }
}

TEST(Standing, SixtySecondsOnFlatGround) {
  expect_stands(scenario("stand_flat"));
}

TEST(Standing, SixtySecondsOnATenDegreeSlopeWithFriction08) {
  const Scenario s = scenario("stand_slope10");
  ASSERT_NEAR(s.world.terrain.slope_rad, 10.0 * M_PI / 180.0, 1e-12);
  ASSERT_EQ(s.world.physics.friction, 0.8);
  expect_stands(s);
}

TEST(Determinism, SameScenarioAndSeedGiveByteIdenticalLogs) {
  Scenario s = scenario("stand_flat");
  s.duration_s = 3.0;
  RunOptions o;
  std::string logs[3];
  for (int i = 0; i < 3; ++i) {
    o.log_path = temp_path(("det" + std::to_string(i) + ".lcmlog").c_str());
    if (i == 2) {
      s.seed = 99;  // other noise in the sensors
    }
    Simulation sim(s, o);
    const RunSummary r = sim.run();
    EXPECT_GT(r.log_events, 300);
  }
  for (int i = 0; i < 3; ++i) {
    logs[i] = read_file(temp_path(("det" + std::to_string(i) + ".lcmlog").c_str()));
  }
  ASSERT_GT(logs[0].size(), 10000u);
  EXPECT_TRUE(logs[0] == logs[1]);
  EXPECT_FALSE(logs[0] == logs[2]);
}

// Issue 14: a stop request ends the run at a step boundary; what is logged up to there is exactly
// what a run of that length logs (the summary message included), so nothing is cut or lost.
TEST(Stop, AStoppedRunLogsWhatARunOfThatLengthLogs) {
  Scenario s = scenario("stand_flat");
  s.duration_s = 300.0;
  RunOptions o;
  o.log_path = temp_path("stopped.lcmlog");
  int polls = 0;
  o.stop = [&polls] { return ++polls > 1500; };
  RunSummary stopped;
  {
    Simulation sim(s, o);
    stopped = sim.run();
  }
  EXPECT_TRUE(stopped.interrupted);
  EXPECT_EQ(stopped.steps, 1500);
  EXPECT_NEAR(stopped.metrics.sim_time_s, 1.5, 1e-9);
  s.duration_s = 1.5;
  o.log_path = temp_path("full.lcmlog");
  o.stop = nullptr;
  RunSummary full;
  {
    Simulation sim(s, o);
    full = sim.run();
  }
  EXPECT_FALSE(full.interrupted);
  EXPECT_EQ(full.steps, 1500);
  EXPECT_EQ(full.log_events, stopped.log_events);
  const std::string a = read_file(temp_path("stopped.lcmlog"));
  ASSERT_GT(a.size(), 10000u);
  EXPECT_TRUE(a == read_file(temp_path("full.lcmlog")));
}

TEST(Disturbance, APushMovesTheTrunkAndItRecovers) {
  Scenario s = scenario("stand_push");
  s.duration_s = 8.0;
  RunOptions o;
  o.sensors = false;
  Simulation sim(s, o);
  double vy_peak = 0.0;
  for (int i = 0; i < 8000; ++i) {
    sim.tick();
    vy_peak = std::max(vy_peak, sim.world().trunk_velocity_W().y());
  }
  // 5 N for 0.1 s on 1.9 kg: up to about 0.26 m/s if the legs did not resist; clearly moving.
  EXPECT_GT(vy_peak, 0.01);
  EXPECT_EQ(sim.metrics().falls, 0);
  EXPECT_LT(sim.world().trunk_velocity_W().norm(), 0.01);
}

}  // namespace
}  // namespace bluefoot::sim

namespace bluefoot::sim {
namespace {

TEST(SilWiring, BoardsSeeTheRobotAndSwitchItsPower) {
  Scenario s = scenario("stand_flat");
  s.duration_s = 4.0;
  RunOptions o;
  Simulation sim(s, o);
  SimProcessor& tm4c = sim.harness().add_processor("tm4c", 20000);
  SimProcessor& rm48 = sim.harness().add_processor("rm48", 10000);
  sim.wire_lower_brain(tm4c);
  sim.wire_motion_brain(rm48);
  hal::Hal lb = tm4c.board.hal();
  hal::Hal mb = rm48.board.hal();
  int contacts_at_2s = -1;
  float adc_motor = 0.0f;
  tm4c.step = [&] {
    const uint64_t t = lb.clock->now_us();
    for (int leg = 0; leg < kLegCount; ++leg) {
      const auto out =
          static_cast<hal::DigitalOut>(static_cast<int>(hal::DigitalOut::kLegPower1) + leg);
      lb.gpio->write(out, !(leg == 0 && t >= 3000000));  // leg 1 off from 3 s
    }
    if (t == 2000000) {
      contacts_at_2s = 0;
      for (int leg = 0; leg < kLegCount; ++leg) {
        const auto in =
            static_cast<hal::DigitalIn>(static_cast<int>(hal::DigitalIn::kFootContact1) + leg);
        contacts_at_2s += lb.gpio->read(in) ? 1 : 0;
      }
      adc_motor = lb.adc->read_pin_volts(hal::AnalogIn::kBatteryMotorNet);
    }
  };
  int imu_samples = 0;
  float accel_z = 0.0f;
  rm48.step = [&] {
    hal::ImuSample smp{};
    while (mb.imu->read_sample(smp)) {
      ++imu_samples;
      accel_z = smp.accel1_mps2[2];
    }
  };
  for (int i = 0; i < 3500; ++i) {
    sim.tick();
  }
  EXPECT_EQ(contacts_at_2s, 4);
  EXPECT_NEAR(adc_motor, 12.6f * 0.25f, 0.05f);  // full pack, small sag, board divider 0.25
  EXPECT_NEAR(imu_samples, 350, 2);              // 100 Hz into a 100 Hz loop
  EXPECT_NEAR(accel_z, 9.81f, 0.3f);
  // Leg 1 limp since 3 s: its servos give no torque beyond gearbox friction.
  for (int j = 0; j < kJointsPerLeg; ++j) {
    EXPECT_LT(std::fabs(sim.world().tau(j)), 0.05) << j;
  }
  EXPECT_GT(std::fabs(sim.world().tau(kJointsPerLeg + 1)), 0.05);  // leg 2 still holding
}

}  // namespace
}  // namespace bluefoot::sim

namespace bluefoot::sim {
namespace {

std::vector<uint8_t> ax12_packet(uint8_t id, uint8_t instr, const std::vector<uint8_t>& params) {
  std::vector<uint8_t> p;
  p.reserve(params.size() + 6);
  for (uint8_t b :
       {uint8_t{0xFF}, uint8_t{0xFF}, id, static_cast<uint8_t>(params.size() + 2), instr}) {
    p.push_back(b);
  }
  for (uint8_t b : params) {
    p.push_back(b);
  }
  p.push_back(Ax12Bus::checksum(p.data() + 2, p.size() - 2));
  return p;
}

// Status packets of servo 3 (FF FF 03 04 00 lo hi chk) read from the bus: counted, the last
// position kept; anything else is skipped a byte at a time, as a real master resyncs.
struct PositionReplies {
  int ok = 0;
  int last_pos = -1;
  std::vector<uint8_t> rx;
  void drain(hal::Uart* bus) {
    uint8_t buf[64];
    for (size_t n; (n = bus->read(buf, sizeof(buf))) > 0;) {
      rx.insert(rx.end(), buf, buf + n);
    }
    while (rx.size() >= 8) {
      if (rx[0] == 0xFF && rx[1] == 0xFF && rx[2] == 3 && rx[3] == 4 &&
          Ax12Bus::checksum(rx.data() + 2, 5) == rx[7]) {
        last_pos = rx[5] | (rx[6] << 8);
        ++ok;
        rx.erase(rx.begin(), rx.begin() + 8);
      } else {
        rx.erase(rx.begin());
      }
    }
  }
};

// One bus period of the stand-up master: torque on (first period only), a SYNC_WRITE of the
// stand controller's goals at time t_s, and a READ of servo 3's present position.
void send_stand_period(hal::Uart* bus, const RobotModel& m, const StandController& stand,
                       double t_s, bool first) {
  if (first) {
    const auto on = ax12_packet(Ax12Bus::kBroadcastId, 0x03, {24, 1});
    bus->write(on.data(), on.size());
  }
  std::vector<uint8_t> sync = {30, 2};
  const auto q = stand.goals(t_s);
  for (int k = 0; k < kJointCount; ++k) {
    const int steps = servo_steps_from_rad(m.servo, q[static_cast<size_t>(k)]);
    sync.insert(sync.end(), {static_cast<uint8_t>(k + 1), static_cast<uint8_t>(steps & 0xFF),
                             static_cast<uint8_t>(steps >> 8)});
  }
  const auto goals = ax12_packet(Ax12Bus::kBroadcastId, 0x83, sync);
  bus->write(goals.data(), goals.size());
  const auto read = ax12_packet(3, 0x02, {36, 2});
  bus->write(read.data(), read.size());
}

// Keeps every lcmt_link_stats published on LINK_STATS.
struct StatsTap {
  std::vector<bluefoot::lcmt_link_stats> all;
  void on(const lcm::ReceiveBuffer*, const std::string&, const bluefoot::lcmt_link_stats* m) {
    all.push_back(*m);
  }
};

// A bus master on a simulated TM4C, as the lower brain drives the half-duplex bus through the HAL:
// every 20 ms the direction pin to transmit, torque on (first time), a SYNC_WRITE of the stand-up
// controller's goals and a READ of servo 3's present position; on its next 1 ms tick, once
// tx_complete() says the last stop bit has left, the pin back to receive for the status packet
// (due 500 us after the request, 1.14 ms after the start). The robot must stand up on the bus
// alone and the wire must lose nothing.
TEST(ServoBus, ARobotStandsOnGoalsSentOverTheSimulatedAx12Bus) {
  Scenario s = scenario("stand_flat");
  RunOptions o;
  o.sensors = false;
  Simulation sim(s, o);
  SimProcessor& tm4c = sim.harness().add_processor("tm4c", 1000);
  LineConfig line;
  line.baud_bps = 1000000;
  ServoBusEndpoint& ep = sim.wire_servo_bus(tm4c, line);
  const hal::Hal h = tm4c.board.hal();
  hal::Uart* bus = h.uart_for(hal::UartId::kServoBus);
  ASSERT_NE(bus, nullptr);
  const RobotModel& m = bluefoot_default_model();
  const StandController stand(m, stand_config_from());
  PositionReplies replies;
  int turnarounds = 0;
  StatsTap tap;
  lcm::Subscription* sub = sim.lcm().subscribe("LINK_STATS", &StatsTap::on, &tap);
  tm4c.step = [&] {
    replies.drain(bus);
    const uint64_t now_us = h.clock->now_us();
    if (h.gpio->output_state(hal::DigitalOut::kServoBusTxEnable)) {
      if (bus->tx_complete()) {
        h.gpio->write(hal::DigitalOut::kServoBusTxEnable, false);
        ++turnarounds;
      }
      return;
    }
    if (now_us % 20000 != 0) {
      return;
    }
    h.gpio->write(hal::DigitalOut::kServoBusTxEnable, true);  // before the first start bit
    send_stand_period(bus, m, stand, static_cast<double>(now_us) * 1e-6, now_us == 0);
  };
  for (int i = 0; i < 3000; ++i) {
    sim.tick();
  }
  sim.lcm().unsubscribe(sub);
  EXPECT_NEAR(sim.world().trunk_pose().translation().z(), m.standing_height_m, 0.005);
  EXPECT_EQ(turnarounds, 150);
  EXPECT_GT(replies.ok, 140);  // one answer per 20 ms period
  EXPECT_EQ(replies.last_pos, servo_steps_from_rad(m.servo, sim.world().q(2)));
  EXPECT_EQ(ep.bus().counters().bad_checksum, 0);
  EXPECT_GE(ep.bus().counters().goals, 16 * 149);
  // Both directions of the servo bus in LINK_STATS (once a second), with nothing lost.
  int seen = 0;
  for (const auto& st : tap.all) {
    if (st.link == "UART_TM4C_TO_SERVOS" || st.link == "UART_SERVOS_TO_TM4C") {
      ++seen;
      EXPECT_GT(st.bytes_sent, 0) << st.link;
      EXPECT_EQ(st.bytes_blocked, 0) << st.link;
      EXPECT_EQ(st.bytes_truncated, 0) << st.link;
      EXPECT_EQ(st.collisions, 0) << st.link;
    }
  }
  EXPECT_EQ(seen, 6);  // 3 s, two directions
}

// The lower brain's way on the chip: the UART driver turns the bus around (Tm4cUart half_duplex,
// here HostUart::set_half_duplex), the application only writes packets, on a 20 ms tick.
TEST(ServoBus, ARobotStandsWhenTheUartDriverTurnsTheBusAround) {
  Scenario s = scenario("stand_flat");
  RunOptions o;
  o.sensors = false;
  Simulation sim(s, o);
  SimProcessor& tm4c = sim.harness().add_processor("tm4c", 20000);
  LineConfig line;
  line.baud_bps = 1000000;
  ServoBusEndpoint& ep = sim.wire_servo_bus(tm4c, line, ServoBusTurnaround::kUartDriver);
  const hal::Hal h = tm4c.board.hal();
  hal::Uart* bus = h.uart_for(hal::UartId::kServoBus);
  const RobotModel& m = bluefoot_default_model();
  const StandController stand(m, stand_config_from());
  PositionReplies replies;
  tm4c.step = [&] {
    replies.drain(bus);
    send_stand_period(bus, m, stand, static_cast<double>(h.clock->now_us()) * 1e-6,
                      tm4c.steps == 0);
  };
  for (int i = 0; i < 3000; ++i) {
    sim.tick();
  }
  EXPECT_NEAR(sim.world().trunk_pose().translation().z(), m.standing_height_m, 0.005);
  EXPECT_GT(replies.ok, 140);
  EXPECT_EQ(tm4c.board.gpio.toggles(hal::DigitalOut::kServoBusTxEnable), 300u);
  EXPECT_EQ(ep.wire().to_devices().blocked + ep.wire().to_devices().truncated, 0);
  EXPECT_EQ(ep.wire().to_master().blocked + ep.wire().to_master().collisions, 0);
  EXPECT_EQ(tm4c.board.gpio.edges_lost(), 0u);
}

// The same master forgetting the turn-around: its requests reach the servos, every reply is lost
// at its disabled receiver, and LINK_STATS counts each lost byte.
TEST(ServoBus, APinLeftInTransmitLosesEveryReplyAndLinkStatsCountsThem) {
  Scenario s = scenario("stand_flat");
  RunOptions o;
  o.sensors = false;
  Simulation sim(s, o);
  SimProcessor& tm4c = sim.harness().add_processor("tm4c", 1000);
  LineConfig line;
  line.baud_bps = 1000000;
  ServoBusEndpoint& ep = sim.wire_servo_bus(tm4c, line);
  const hal::Hal h = tm4c.board.hal();
  hal::Uart* bus = h.uart_for(hal::UartId::kServoBus);
  size_t received = 0;
  StatsTap tap;
  lcm::Subscription* sub = sim.lcm().subscribe("LINK_STATS", &StatsTap::on, &tap);
  tm4c.step = [&] {
    uint8_t buf[64];
    received += bus->read(buf, sizeof(buf));
    if (h.clock->now_us() % 20000 == 0) {
      h.gpio->write(hal::DigitalOut::kServoBusTxEnable, true);
      const auto read = ax12_packet(3, 0x02, {36, 2});
      bus->write(read.data(), read.size());
    }
  };
  for (int i = 0; i < 1000; ++i) {
    sim.tick();
  }
  sim.lcm().unsubscribe(sub);
  bluefoot::lcmt_link_stats last{};
  for (const auto& st : tap.all) {
    if (st.link == "UART_SERVOS_TO_TM4C") {
      last = st;
    }
  }
  EXPECT_EQ(received, 0u);
  EXPECT_EQ(ep.bus().counters().responses, 50);
  EXPECT_EQ(last.bytes_sent, 50 * 8);
  EXPECT_EQ(last.bytes_blocked, 50 * 8);
}

}  // namespace
}  // namespace bluefoot::sim
