// Stair accuracy on the walking robot (issue 12: "on the stairs scenario, step heights within
// 5 mm and edges within one cell, while the robot walks"): scenario stairs_walk, the default
// firmware chain (the motion brain trots, the lower brain drives the emulated servos), the upper
// brain in the loop on its simulated links (URG SCIP bytes, EXI Table 7 states, its own
// commands toward the goal on the top tread), mapping from the state packets' trunk pose.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <array>
#include <string>
#include <vector>

#include "firmware/firmware_rig.h"
#include "run/simulation.h"
#include "scenario/scenario.h"
#include "sil/odroid_sil.h"
#include "sil/stairs_accuracy.h"

namespace bluefoot::upper {
namespace {

TEST(StairsWalkSil, StepHeightsWithin5mmAndEdgesWithinOneCellWhileWalking) {
  sim::Scenario sc = sim::load_scenario(std::string(BLUEFOOT_SCENARIO_DIR) + "/stairs_walk.yaml");
  sim::RunOptions opt;
  sim::Simulation s(sc, opt);
  OdroidSilConfig oc;
  oc.camera = false;  // the goal is the mission point; the ray caster would only cost time
  OdroidSil odroid(s, oc);
  const Eigen::Vector3d start = s.scenario().start_xyz_m;
  // The motion brain's trunk position (Table 7) against the truth, while walking.
  double worst_xy = 0.0, worst_z = 0.0;
  int samples = 0;
  std::vector<std::array<double, 16>> qhist;
  std::array<double, 8> lag_err{};
  std::array<int, 8> lag_n{};
  s.harness().add_post_step([&](int64_t t_us) {
    std::array<double, 16> qt;
    for (int j = 0; j < 16; ++j)
      qt[j] = s.world().q(j);
    qhist.push_back(qt);
    if (t_us % 10000 == 0 && t_us > 3500000 && s.firmware()->app().state() == apps::MotionState::kWalk) {
      const float* fb = s.firmware()->app().joint_feedback();
      for (int d = 0; d < 8; ++d) {
        const size_t idx = qhist.size() - 1 - static_cast<size_t>(d * 10);
        for (int j = 0; j < 16; ++j) {
          const double e = static_cast<double>(fb[j]) - qhist[idx][j];
          lag_err[d] += e * e;
          ++lag_n[d];
        }
      }
    }
    if (t_us % 100000 != 0)
      return;
    const apps::MotionBrainApp& app = s.firmware()->app();
    if (app.state() != apps::MotionState::kWalk)
      return;
    const Eigen::Vector3d t = s.world().trunk_pose().translation() - start;
    const Eigen::Vector3d p = app.odometry().position_m.cast<double>();
    const double exy = std::hypot(p.x() - t.x(), p.y() - t.y());
    const double ez = std::abs(p.z() - (t.z() + start.z()));
    std::printf("t %.1f true %.3f %.3f %.4f odo %.3f %.3f %.4f\n", 1e-6 * static_cast<double>(t_us), t.x(), t.y(),
                t.z() + start.z(), p.x(), p.y(), p.z());
    worst_xy = std::max(worst_xy, exy);
    worst_z = std::max(worst_z, ez);
    ++samples;
  });
  const sim::RunSummary r = s.run();
  for (int d = 0; d < 8; ++d)
    std::printf("lag %d ms rms %.5f\n", d * 10, std::sqrt(lag_err[d] / std::max(1, lag_n[d])));
  std::printf("slip %.4f\n", s.firmware()->gait_figures().stance_slip_mps);
  EXPECT_EQ(r.metrics.falls, 0);
  EXPECT_GT(samples, 10);
  const double walked = (s.world().trunk_pose().translation() - start).x();
  std::printf("walked %.3f m; trunk position error while walking: xy %.4f m, z %.4f m\n", walked,
              worst_xy, worst_z);
  StairsGeometry g;
  g.first_edge_x_m = sc.world.terrain.step_distance_m - start.x();
  g.rise_m = sc.world.terrain.stairs_rise_m;
  g.run_m = sc.world.terrain.stairs_run_m;
  g.steps = sc.world.terrain.stairs_count;
  g.lines_y_m = {-0.04, -0.02, 0.0, 0.02, 0.04};
  const StairsAccuracy a = stairs_accuracy(odroid, g);
  for (double h : a.plane_heights_m)
    std::printf("plane %.4f m\n", h);
  for (size_t e = 0; e < a.edge_error_m.size(); ++e) {
    for (double d : a.edge_error_m[e])
      std::printf("edge %zu error %.4f m\n", e, d);
  }
  EXPECT_TRUE(odroid.write_map(::testing::TempDir() + "/stairs_walk_map.png"));
  EXPECT_LT(a.worst_level_error_m, 0.005);
  EXPECT_EQ(a.edges_missing, 0);
  EXPECT_LE(a.worst_edge_error_m, 0.01 + 1e-9);
}

}  // namespace
}  // namespace bluefoot::upper
