// A run that cannot go on ends with an error that names the file, the time and the cause, keeps
// the log written so far, and never aborts (issue 13): a start inside an obstacle or the
// terrain, a world that diverges, ODE's own error handlers, a log that cannot be opened or
// written, an IK that cannot reach the stand-up pose.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include "bluefoot/kinematics/types.h"
#include "run/simulation.h"

namespace bluefoot::sim {
namespace {

Scenario from_text(const std::string& text) {
  return parse_scenario(text, "case.yaml");
}

std::string construct_error(const Scenario& s, const RunOptions& o = RunOptions{}) {
  try {
    Simulation sim(s, o);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(RunFailures, AnObstacleOrTerrainInsideTheRobotsStartIsRefused) {
  std::string e =
      construct_error(from_text("obstacles: [{size_m: [0.3, 0.3, 0.3], position_m: [0, 0, 0.1]}]"));
  EXPECT_NE(e.find("case.yaml: key 'obstacles[0]': expected an obstacle clear of the robot"),
            std::string::npos)
      << e;
  e = construct_error(
      from_text("obstacles: [{size_m: [0.1, 0.1, 0.1], position_m: [2, 0, 0.05]},\n"
                "            {size_m: [0.05, 0.05, 0.5], position_m: [0.15, 0.15, 0.25]}]"));
  EXPECT_NE(e.find("'obstacles[1]'"), std::string::npos) << e;
  e = construct_error(
      from_text("terrain: {type: stairs, distance_m: 0, stairs_rise_m: 0.2, stairs_run_m: 0.02}"));
  EXPECT_NE(e.find("case.yaml: key 'terrain': expected terrain clear of the robot"),
            std::string::npos)
      << e;
  // Clear starts still run: an obstacle a metre away, stairs half a metre ahead.
  EXPECT_EQ(
      construct_error(from_text("obstacles: [{size_m: [0.3, 0.3, 0.3], position_m: [1, 0, 0.15]}]\n"
                                "terrain: {type: stairs, distance_m: 0.5, stairs_rise_m: 0.02}")),
      "");
}

TEST(RunFailures, ADivergingWorldStopsWithFileTimeAndCauseAndKeepsTheLog) {
  // A push no scenario may write (the parser caps them at 100 N): the guard must still hold.
  Scenario s = from_text("name: blowup\n");
  s.duration_s = 1.0;
  Disturbance d;
  d.time_s = 0.2;
  d.duration_s = 0.01;
  d.force_W_N = Eigen::Vector3d(1e12, 0, 0);
  s.world.disturbances.push_back(d);
  const std::string log = ::testing::TempDir() + "/diverged.lcmlog";
  RunOptions o;
  o.log_path = log;
  std::string what;
  int64_t events = 0;
  {
    Simulation sim(s, o);
    try {
      sim.run();
      ADD_FAILURE() << "the run finished";
    } catch (const SimulationError& e) {
      EXPECT_EQ(e.kind(), SimulationError::Kind::kDiverged);
      what = e.what();
    }
    EXPECT_TRUE(sim.world().divergence().diverged);
    EXPECT_NEAR(sim.world().divergence().time_s, 0.2, 0.011);
  }
  EXPECT_EQ(what.rfind("case.yaml: the simulation diverged at t = 0.2", 0), 0U) << what;
  EXPECT_NE(what.find("likely cause: the disturbance at 0.2"), std::string::npos) << what;
  EXPECT_NE(what.find(log), std::string::npos) << what;
  // The log up to the failure is complete and readable.
  lcm::LogFile f(log, "r");
  ASSERT_TRUE(f.good());
  int64_t last = 0;
  for (const lcm::LogEvent* ev = f.readNextEvent(); ev != nullptr; ev = f.readNextEvent()) {
    ++events;
    last = ev->timestamp;
  }
  EXPECT_GE(events, 50);    // 0.2 s: IMU and truth at 100 Hz, feedback 50 Hz, battery 10 Hz
  EXPECT_GE(last, 190000);  // messages up to just before 0.2 s
}

TEST(RunFailures, OdesErrorAndDebugHandlersThrowInsteadOfAborting) {
  World w(bluefoot_default_model(), WorldConfig{});  // installs the handlers
  EXPECT_THROW(dError(7, "forced error %d", 1), OdeFailure);
  try {
    dDebug(3, "forced assertion %s", "x");
    ADD_FAILURE();
  } catch (const OdeFailure& e) {
    EXPECT_NE(std::string(e.what()).find("forced assertion x"), std::string::npos) << e.what();
  }
  dMessage(5, "a warning %d", 2);  // kept, not printed, not fatal
  EXPECT_NE(World::last_ode_message().find("a warning 2"), std::string::npos);
}

TEST(RunFailures, ALogThatCannotBeOpenedIsAnErrorBeforeTheRun) {
  RunOptions o;
  o.log_path = "/nonexistent/dir/x.lcmlog";
  try {
    Simulation sim(from_text("name: x\n"), o);
    ADD_FAILURE();
  } catch (const SimulationError& e) {
    EXPECT_EQ(e.kind(), SimulationError::Kind::kLog);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.lcmlog: cannot open the log"),
              std::string::npos)
        << e.what();
  }
}

TEST(RunFailures, AFailedLogWriteEndsTheRunNamingThePath) {
  Scenario s = from_text("name: x\n");
  s.duration_s = 2.0;
  RunOptions o;
  o.log_path = "/dev/full";
  Simulation sim(s, o);
  try {
    sim.run();
    ADD_FAILURE() << "a full disk went unnoticed";
  } catch (const SimulationError& e) {
    EXPECT_EQ(e.kind(), SimulationError::Kind::kLog);
    EXPECT_NE(std::string(e.what()).find("/dev/full: writing the log failed at t = "),
              std::string::npos)
        << e.what();
  }
}

TEST(RunFailures, AnUnreachableStandUpIsReportedInTheSummary) {
  // The stand controller's own IK (the default controller is the motion brain).
  Scenario s = from_text("controller: {type: stand, stand_height_m: 0.3}\n");
  s.duration_s = 3.0;
  RunOptions o;
  o.sensors = false;
  Simulation sim(s, o);
  const RunSummary r = sim.run();
  EXPECT_NE(r.ik_status & bluefoot::kIkOutOfReach, 0);
  Scenario ok = from_text("name: x\ncontroller: {type: stand}\n");
  ok.duration_s = 3.0;
  Simulation sim_ok(ok, o);
  EXPECT_EQ(sim_ok.run().ik_status, 0);
}

}  // namespace
}  // namespace bluefoot::sim
