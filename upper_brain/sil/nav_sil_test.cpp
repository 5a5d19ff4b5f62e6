// The upper brain in the walking simulation: the real motion brain trots, the ODROID runs
// UpperNode on the simulated links (URG SCIP bytes, EXI to the RM48), on nav_random's seeded box
// worlds. Ten seeds here (the 50 of the issue: tools/bluefoot bench nav, docs/upper_brain.md).
#include <gtest/gtest.h>

#include <string>

#include "run/simulation.h"
#include "scenario/scenario.h"
#include "sil/nav_metrics.h"
#include "sil/odroid_sil.h"

namespace bluefoot::upper {
namespace {

struct NavRun {
  NavFigures nav;
  OdroidSilStats up;
  int falls = 0;
  uint32_t odroid_packets = 0;
  size_t boxes = 0;
};

NavRun run_nav(uint64_t seed, double duration_s = 0.0) {
  sim::Scenario sc = sim::load_scenario(std::string(BLUEFOOT_SCENARIO_DIR) + "/nav_random.yaml");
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

TEST(NavSil, TenSeedsReachTheGoalThroughRandomBoxes) {
  int reached = 0;
  double spl = 0.0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const NavRun r = run_nav(seed);
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_EQ(r.falls, 0);
    EXPECT_EQ(r.boxes, 5u);
    ASSERT_TRUE(r.nav.have_shortest);
    // The upper brain saw the world through its drivers: SCIP scans, EXI states, no errors.
    EXPECT_GT(r.up.urg_scans, 100u);
    EXPECT_EQ(r.up.urg_parser_errors, 0u);
    EXPECT_EQ(r.up.link_rejected, 0u);
    EXPECT_GT(r.up.link_states, 1000u);
    reached += r.nav.goal_reached;
    spl += r.nav.spl;
    if (r.nav.goal_reached) {
      EXPECT_LE(r.nav.final_distance_m, 0.15);
      EXPECT_GE(r.nav.path_length_m, r.nav.shortest_path_m);  // nobody beats the grid search
    }
  }
  EXPECT_GE(reached, 9);        // the goal: at least 90 %
  EXPECT_GE(spl / 10.0, 0.55);  // measured 0.72 (docs/upper_brain.md): a regression shows
}

TEST(NavSil, SameSeedSameRun) {
  const NavRun a = run_nav(3, 12.0), b = run_nav(3, 12.0);
  EXPECT_EQ(a.nav.path_length_m, b.nav.path_length_m);
  EXPECT_EQ(a.up.pose_x_m, b.up.pose_x_m);
  EXPECT_EQ(a.up.pose_y_m, b.up.pose_y_m);
  EXPECT_EQ(a.up.scans, b.up.scans);
  EXPECT_EQ(a.up.detections, b.up.detections);
  EXPECT_GT(a.nav.path_length_m, 0.1);  // it walked
}

}  // namespace
}  // namespace bluefoot::upper
