// Google Benchmark of the simulator on the standing scenario: one 1 ms step of the physics alone
// (World::step, per stepper) and of everything (physics, sensors, harness, LCM, log); and the
// exact step of the robot in the air, to show what its constraint rows alone cost.
#include <benchmark/benchmark.h>

#include <cstdio>

#include "run/simulation.h"

namespace bluefoot::sim {
namespace {

Scenario standing() {
  return load_scenario(std::string(BLUEFOOT_SCENARIO_DIR) + "/stand_flat.yaml");
}

// The robot standing (after 3 s of settling), then timed steps.
void physics_steps(benchmark::State& state, bool sticking_feet) {
  Scenario s = standing();
  s.world.physics.quickstep = state.range(0) > 0;
  s.world.physics.iterations = static_cast<int>(state.range(0));
  s.world.physics.sticking_feet = sticking_feet;
  RunOptions o;
  o.sensors = false;
  o.publish = false;
  Simulation sim(s, o);
  for (int i = 0; i < 3000; ++i) {
    sim.tick();
  }
  World& w = sim.world();
  for (auto _ : state) {
    w.step();
  }
  state.counters["contacts"] = w.contact_count();
  state.counters["redone_steps"] = static_cast<double>(w.redone_steps());
}

void BM_PhysicsStep(benchmark::State& state) {
  physics_steps(state, true);
}
BENCHMARK(BM_PhysicsStep)
    ->Arg(0)
    ->Arg(20)
    ->Arg(10)
    ->ArgName("quickstep_iterations")
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(1.0);

// The exact stepper with ODE's LCP contacts on every step (no sticking feet): the cost before.
void BM_PhysicsStepLcpContacts(benchmark::State& state) {
  physics_steps(state, false);
}
BENCHMARK(BM_PhysicsStepLcpContacts)
    ->Arg(0)
    ->ArgName("quickstep_iterations")
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(1.0);

// Where the exact step's time goes: the robot in the air at zero gravity (no contacts), with the
// 16 servo rows (arg 1) or limp (arg 0: only the 16 x 5 hinge rows), so that the cost of the
// constraint rows alone is seen without the contacts.
void BM_ExactStepInTheAir(benchmark::State& state) {
  WorldConfig cfg;
  cfg.gravity_mps2 = 0.0;
  World w(bluefoot_default_model(), cfg);
  std::array<double, kJointCount> q{};
  for (int k = 0; k < kJointCount; ++k) {
    q[static_cast<size_t>(k)] = bluefoot_default_model().standing_q_rad[k % kJointsPerLeg];
    w.set_joint_enabled(k, state.range(0) > 0);
  }
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(0, 0, 5.0);
  w.place_robot(T, q);
  for (auto _ : state) {
    w.step();
  }
  state.counters["contacts"] = w.contact_count();
}
BENCHMARK(BM_ExactStepInTheAir)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("servo_rows")
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(1.0);

void BM_FullStep(benchmark::State& state) {
  Scenario s = standing();
  s.world.physics.quickstep = state.range(0) > 0;
  s.world.physics.iterations = static_cast<int>(state.range(0));
  RunOptions o;
  o.log_path = "/dev/null";
  Simulation sim(s, o);
  for (int i = 0; i < 3000; ++i) {
    sim.tick();
  }
  for (auto _ : state) {
    sim.tick();
  }
}
BENCHMARK(BM_FullStep)
    ->Arg(0)
    ->Arg(20)
    ->Arg(10)
    ->ArgName("quickstep_iterations")
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(1.0);

}  // namespace
}  // namespace bluefoot::sim

BENCHMARK_MAIN();
