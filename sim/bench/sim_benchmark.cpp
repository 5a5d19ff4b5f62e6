// Google Benchmark of the simulator on the standing scenario: one 1 ms step of the physics alone
// (World::step, per stepper) and of everything (physics, sensors, harness, LCM, log).
#include <benchmark/benchmark.h>

#include <cstdio>

#include "run/simulation.h"

namespace bluefoot::sim {
namespace {

Scenario standing() {
  return load_scenario(std::string(BLUEFOOT_SCENARIO_DIR) + "/stand_flat.yaml");
}

// The robot standing (after 3 s of settling), then timed steps.
void BM_PhysicsStep(benchmark::State& state) {
  Scenario s = standing();
  s.world.physics.quickstep = state.range(0) > 0;
  s.world.physics.iterations = static_cast<int>(state.range(0));
  RunOptions o;
  o.sensors = false;
  o.publish = false;
  Simulation sim(s, o);
  for (int i = 0; i < 3000; ++i) {
    sim.step();
  }
  World& w = sim.world();
  for (auto _ : state) {
    w.step();
  }
  state.counters["contacts"] = w.contact_count();
}
BENCHMARK(BM_PhysicsStep)
    ->Arg(0)
    ->Arg(20)
    ->Arg(10)
    ->ArgName("quickstep_iterations")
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
    sim.step();
  }
  for (auto _ : state) {
    sim.step();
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
