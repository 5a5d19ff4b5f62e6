// The XV-11 path of bluefoot_upper end to end in virtual time (deterministic): the SIL XV-11
// (each reading ray-cast at its instant from the scripted walking trunk, encoded by the packet
// encoder) on a simulated serial line, the real Xv11Driver behind the program's LidarSource, the
// 360 deg turns projected with the pose per beam into the map. The map must hold the stairs'
// treads at their heights and the box on the side where it stands (a head turning the other way
// than the program assumes would mirror it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "app/lidar_source.h"
#include "drivers/testing/virtual_port.h"
#include "sil/sil_world.h"
#include "sil/xv11_sil_device.h"
#include "terrain/pcl_terrain.h"
#include "terrain/terrain_mapper.h"

namespace bluefoot::upper {
namespace {

struct Xv11Run {
  ElevationMap map;
  size_t scans = 0, points = 0, no_pose = 0;
  uint64_t parser_errors = 0, opens = 0;
};

Xv11Run run_xv11(bool stairs, double duration_s) {
  const ProjectionModel pm = xv11_projection(ProjectionModel{});
  SilWorldConfig wc;
  wc.stairs = stairs;
  wc.T_BS = pm.T_BS();
  SilWorld world(wc);
  Xv11SilDevice device(world);
  testing::ManualClock clock;
  testing::VirtualDevicePort port(
      clock,
      [&](const std::vector<uint8_t>&, double now, std::vector<uint8_t>* out) {
        device.step(now, out);
      },
      [] { return 0.001; });  // the FTDI's USB frame
  LidarSource lidar(LidarKind::kXv11, port, clock, 10);
  PoseHistory poses;
  TerrainMapper mapper(pm, ElevationMapConfig{});
  Xv11Run r;
  double next_state = 0.0;
  ScanView scan;
  while (clock.now_s() < duration_s) {
    while (next_state <= clock.now_s()) {  // the RM48's state packets at 100 Hz
      const StateSample s = world.state(next_state);
      poses.add(trunk_pose_from_rpy(s.orientation_rad.data(), s.trunk_position_m.data(), s.t_s));
      next_state += 0.01;
    }
    if (lidar.poll(&scan)) {
      mapper.add_scan(poses, scan);
      ++r.scans;
    }
  }
  r.map = mapper.map();
  r.points = mapper.stats().projection.projected;
  r.no_pose = mapper.stats().projection.no_pose;
  r.parser_errors = lidar.parser_errors();
  r.opens = lidar.opens();
  return r;
}

TEST(Xv11TerrainSil, TheTurnsMapTheStairsAtTheirHeights) {
  const Xv11Run r = run_xv11(true, 10.0);
  EXPECT_GE(r.scans, 45u);  // 5 turns a second, the first two for the time fit
  EXPECT_EQ(r.parser_errors, 0u);
  EXPECT_EQ(r.opens, 1u);
  std::vector<double> err;
  SilWorld truth(SilWorldConfig{});
  for (int i = 0; i < r.map.cells(); ++i) {
    for (int j = 0; j < r.map.cells(); ++j) {
      if (r.map.state(i, j) != CellState::kObserved)
        continue;
      const double x = r.map.origin_x_m() + (i + 0.5) * r.map.resolution_m();
      const double y = r.map.origin_y_m() + (j + 0.5) * r.map.resolution_m();
      // Away from the risers at 0.30, 0.45, 0.60 m (a cell straddling one holds either height).
      if (std::abs(std::fmod(x - 0.3 + 1.5, 0.15) - 0.075) < 0.06)
        err.push_back(
            std::abs(static_cast<double>(r.map.cell(i, j).height_m) - truth.ground_height(x, y)));
    }
  }
  ASSERT_GT(err.size(), 1000u);
  std::sort(err.begin(), err.end());
  const double p95 = err[err.size() * 95 / 100];
  const auto planes = segment_planes(r.map, 6, 150);
  std::printf(
      "XV-11 on the stairs: %zu turns, %zu points, %zu cells off the risers, height error "
      "median %.1f mm, 95th %% %.1f mm; %zu planes\n",
      r.scans, r.points, err.size(), 1e3 * err[err.size() / 2], 1e3 * p95, planes.size());
  EXPECT_LT(p95, 0.01);
  for (int s = 0; s <= 2; ++s) {
    double best = 1.0;
    for (const auto& p : planes)
      best = std::min(best, std::abs(p.height_m - 0.02 * s));
    EXPECT_LT(best, 0.005) << "level " << s;
  }
}

TEST(Xv11TerrainSil, TheBoxIsWhereItStandsNotMirrored) {
  // SilWorld's boxes world: a 0.2 x 0.3 x 0.1 m box at (0.6, 0.25). The tilted turn meets the
  // ground in a line ~0.4 m ahead of the trunk; it sweeps over the box top from t = 7.7 s.
  const Xv11Run r = run_xv11(false, 10.0);
  int box = 0, mirror = 0;
  for (double x = 0.52; x <= 0.68; x += 0.01) {
    for (double y = 0.12; y <= 0.38; y += 0.01) {
      int i, j;
      if (r.map.index_of(x, y, &i, &j) && r.map.state(i, j) == CellState::kObserved)
        box += r.map.cell(i, j).height_m > 0.07f;
      if (r.map.index_of(x, -y, &i, &j) && r.map.state(i, j) == CellState::kObserved)
        mirror += r.map.cell(i, j).height_m > 0.07f;
    }
  }
  std::printf("XV-11 boxes: %zu turns, box cells seen high %d, at its mirror image %d\n", r.scans,
              box, mirror);
  EXPECT_GT(box, 20);
  EXPECT_EQ(mirror, 0);
}

}  // namespace
}  // namespace bluefoot::upper
