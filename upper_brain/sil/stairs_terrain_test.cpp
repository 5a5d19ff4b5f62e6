// The terrain pipeline end to end on the simulator's stairs, in process and deterministic: the
// simulator's ray-cast URG model (sim/sensors/lidar_sensor) measures each beam at its own instant
// of the sweep from a trunk that walks, bobs and pitches; the URG emulator turns each sweep into
// SCIP 2.0 bytes, the upper brain's parser reads them back; the trunk pose reaches the mapper as
// EXI Rm48ToOdroid packets (with attitude noise) through Rm48Link (sil/sil_world.h). The map must
// give the step heights within 5 mm and the edges within one cell (issue 12). The walking gait
// itself is not in this test (no walking controller yet): the trunk follows a scripted walking-like
// motion.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "drivers/scip_parser.h"
#include "lidar_wire/urg_emulator.h"
#include "link/rm48_link.h"
#include "sil/sil_world.h"
#include "terrain/terrain_mapper.h"

namespace bluefoot::upper {
namespace {

constexpr double kStepRad = 2.0 * M_PI / 1024;
constexpr double kRise = 0.02, kRun = 0.15, kStart = 0.3;  // sil_world.cpp's stairs

TEST(StairsTerrainSil, StepHeightsWithin5mmAndEdgesWithinOneCell) {
  ProjectionModel pm;  // the upper brain's idea of the mount: the same as the simulated one
  SilWorldConfig wc;
  wc.T_BS = pm.T_BS();
  SilWorld world(wc);
  lidar_wire::UrgEmulator urg(lidar_wire::UrgGeometry{}, false);
  const std::string md = "MD0044072501000\n";
  urg.receive(reinterpret_cast<const uint8_t*>(md.data()), md.size());
  std::vector<uint8_t> bytes(4096);
  urg.transmit(bytes.data(), bytes.size());  // the MD acknowledgement
  ScipParser parser;
  Rm48Link link;
  PoseHistory poses;
  TerrainMapper mapper(pm, ElevationMapConfig{});
  std::vector<StateSample> states;
  std::vector<float> ranges(682);
  uint8_t seq = 0;
  const double sweep_s = 0.1 / 1024;
  for (int k = 0; k < 100; ++k) {  // 10 s, 80 cm
    const double t0 = 0.1 * k;
    // The RM48's state packets at 100 Hz over the sweep.
    for (int j = 0; j < 10; ++j) {
      const double t = t0 + 0.01 * j;
      const StateSample s = world.state(t);
      uint8_t frame[256];
      const size_t n = Rm48Link::encode_state(s, seq++, frame, sizeof frame);
      states.clear();
      link.receive(frame, n, t, &states);
      for (const StateSample& st : states) {
        poses.add(
            trunk_pose_from_rpy(st.orientation_rad.data(), st.trunk_position_m.data(), st.t_s));
      }
    }
    // The sweep: beam i at t0 + i * 0.1 / 1024 s (the URG's mirror turns at 600 rpm).
    world.sweep(t0, &ranges);
    urg.sweep(ranges.data(), ranges.size(), static_cast<uint32_t>(1000 * t0));
    const size_t nb = urg.transmit(bytes.data(), bytes.size());
    for (size_t b = 0; b < nb; ++b) {
      if (parser.push(bytes[b]) == ScipParser::Event::kScan) {
        const ScipScan& sc = parser.scan();
        std::vector<float> r(sc.values.size());
        for (size_t i = 0; i < r.size(); ++i) {
          r[i] = sc.values[i] >= 20 ? static_cast<float>(sc.values[i]) * 1e-3f : 0.0f;
        }
        mapper.add_scan(poses, ScanView{r.data(), r.size(), (sc.start_step - 384) * kStepRad,
                                        kStepRad, t0, sweep_s});
      }
    }
  }
  EXPECT_EQ(parser.counters().errors(), 0u);
  EXPECT_EQ(mapper.stats().scans, 100u);
  const ElevationMap& map = mapper.map();
  // Step heights from the planes PCL finds.
  const auto planes = segment_planes(map, 6, 150);
  ASSERT_GE(planes.size(), 4u);
  std::vector<double> levels;
  for (const auto& p : planes) {
    levels.push_back(p.height_m);
    std::printf("plane %.4f m, %zu cells, x %.3f..%.3f\n", p.height_m, p.inliers, p.x_min_m,
                p.x_max_m);
  }
  for (int s = 0; s <= 3; ++s) {
    double best = 1.0;
    for (double h : levels)
      best = std::min(best, std::abs(h - s * kRise));
    EXPECT_LT(best, 0.005) << "level " << s;
  }
  // Edges: along the centre line, where the mapped height crosses the middle of each riser.
  int observed = 0;
  for (int e = 0; e < 3; ++e) {
    const double edge_x = kStart + e * kRun;
    const double mid = (e + 0.5) * kRise;
    double found = NAN;
    for (double x = edge_x - 0.05; x < edge_x + 0.05; x += 0.01) {
      int i, j, i2, j2;
      if (!map.index_of(x, 0.0, &i, &j) || !map.index_of(x + 0.01, 0.0, &i2, &j2))
        continue;
      if (map.state(i, j) != CellState::kObserved || map.state(i2, j2) != CellState::kObserved)
        continue;
      if (static_cast<double>(map.cell(i, j).height_m) < mid &&
          static_cast<double>(map.cell(i2, j2).height_m) >= mid) {
        found = map.origin_x_m() + (i2)*map.resolution_m();  // left border of the higher cell
        break;
      }
    }
    ASSERT_TRUE(std::isfinite(found)) << "edge " << e;
    EXPECT_LE(std::abs(found - edge_x), 0.01 + 1e-9) << "edge " << e << " at " << found;
    ++observed;
  }
  EXPECT_EQ(observed, 3);
  EXPECT_TRUE(write_map_png(map, ::testing::TempDir() + "/stairs_map.png"));
}

}  // namespace
}  // namespace bluefoot::upper
