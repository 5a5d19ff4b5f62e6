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
