// Host time of one full 10 ms step of the motion brain while trotting (tools/bluefoot bench
// gait): the same scripted peer as the on-target test (scripted_peer.h). Google Benchmark.
#include <benchmark/benchmark.h>

#include "scripted_peer.h"

namespace {

void BM_MotionBrainStepTrot(benchmark::State& state) {
  bluefoot::apps::peer::ScriptedPeer peer;
  bluefoot::apps::MotionBrainApp app(peer.hal(), bluefoot::bluefoot_default_model(),
                                     bluefoot::apps::kMotionBrainDefaults);
  peer.script("walk vx=0.10 gait=trot");
  for (int i = 0; i < 400; ++i)
    peer.period(app);
  if (app.state() != bluefoot::apps::MotionState::kWalk) {
    state.SkipWithError("the application does not walk");
    return;
  }
  for (auto _ : state) {
    peer.period(app);
  }
}
BENCHMARK(BM_MotionBrainStepTrot);

}  // namespace

BENCHMARK_MAIN();
