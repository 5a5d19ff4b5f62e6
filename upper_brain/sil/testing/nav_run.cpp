#include "sil/testing/nav_run.h"

#include <string>

#include "run/simulation.h"
#include "scenario/scenario.h"

namespace bluefoot::upper {

NavRun run_nav(const char* scenario_dir, uint64_t seed, double duration_s) {
  sim::Scenario sc = sim::load_scenario(std::string(scenario_dir) + "/nav_random.yaml");
  sc.seed = seed;
  if (duration_s > 0.0) {
    sc.duration_s = duration_s;
  }
  bool reached = false;
  sim::RunOptions opt;
  opt.stop = [&reached] { return reached; };
  sim::Simulation s(sc, opt);
  OdroidSil odroid(s, OdroidSilConfig{});
  NavMetrics metrics(s);
  s.harness().add_post_step([&](int64_t) { reached = metrics.reached(); });
  const sim::RunSummary r = s.run();
  NavRun out;
  out.nav = metrics.figures();
  out.up = odroid.stats();
  out.falls = r.metrics.falls;
  out.boxes = s.scenario().world.obstacles.size();
  return out;
}

}  // namespace bluefoot::upper
