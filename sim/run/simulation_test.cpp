#include "run/simulation.h"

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

TEST(Disturbance, APushMovesTheTrunkAndItRecovers) {
  Scenario s = scenario("stand_push");
  s.duration_s = 8.0;
  RunOptions o;
  o.sensors = false;
  Simulation sim(s, o);
  double vy_peak = 0.0;
  for (int i = 0; i < 8000; ++i) {
    sim.step();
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
    sim.step();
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
