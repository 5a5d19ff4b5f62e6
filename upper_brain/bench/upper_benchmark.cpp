// Per-call costs of the upper brain (tools/bluefoot bench upper prints them as a table): the SCIP
// parser on a full URG scan, scan projection, one URG scan fused into the map (projection, PCL
// outlier removal, scrolling, fusion), a foothold query, the map message, goal detection and
// tracking on 640 x 480 frames, and the renderer that makes those frames in SIL.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "drivers/scip_parser.h"
#include "lidar_wire/urg_emulator.h"
#include "nav/foothold_cost.h"
#include "terrain/terrain_mapper.h"
#include "vision/goal_tracker.h"
#include "vision/scene_renderer.h"

namespace bluefoot::upper {
namespace {

constexpr double kStep = 2.0 * M_PI / 1024;

std::vector<float> stairs_ranges(const ProjectionModel& m, const TrunkPose& p) {
  // Ray-march a staircase (2 cm risers every 15 cm from x = 0.3 m) from the tilted sensor.
  Eigen::Isometry3d T_WB = Eigen::Isometry3d::Identity();
  T_WB.translate(p.p_WB_m);
  T_WB.rotate(p.q_WB);
  const Eigen::Isometry3d T_WS = T_WB * m.T_BS();
  std::vector<float> r(682, 0.0f);
  for (int i = 0; i < 682; ++i) {
    const double a = (44 + i - 384) * kStep;
    const Eigen::Vector3d d = T_WS.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
    for (double t = 0.02; t < 4.0; t += 0.002) {
      const Eigen::Vector3d q = T_WS.translation() + t * d;
      const double h =
          q.x() < 0.3 ? 0.0 : std::min(0.06, 0.02 * (1 + std::floor((q.x() - 0.3) / 0.15)));
      if (q.z() <= h) {
        r[static_cast<size_t>(i)] = static_cast<float>(t);
        break;
      }
    }
  }
  return r;
}

TrunkPose walking(double t) {
  TrunkPose p;
  p.t_s = t;
  p.p_WB_m = Eigen::Vector3d(0.08 * t, 0.0, 0.12 + 0.004 * std::sin(2 * M_PI * 1.5 * t));
  p.q_WB = Eigen::AngleAxisd(0.03 * std::sin(2 * M_PI * 1.5 * t), Eigen::Vector3d::UnitY()) *
           Eigen::Quaterniond::Identity();
  return p;
}

void BM_ScipParseFullScan(benchmark::State& state) {
  lidar_wire::UrgEmulator e(lidar_wire::UrgGeometry{}, false);
  const std::string md = "MD0044072501000\n";
  e.receive(reinterpret_cast<const uint8_t*>(md.data()), md.size());
  std::vector<float> r(682, 1.5f);
  e.sweep(r.data(), r.size(), 1);
  std::vector<uint8_t> bytes(e.pending());
  e.transmit(bytes.data(), bytes.size());
  ScipParser p;
  for (auto _ : state) {
    for (uint8_t b : bytes)
      benchmark::DoNotOptimize(p.push(b));
  }
  state.counters["bytes"] = static_cast<double>(bytes.size());
}
BENCHMARK(BM_ScipParseFullScan)->Unit(benchmark::kMicrosecond);

struct Walk {
  ProjectionModel model;
  PoseHistory poses{1024};
  std::vector<std::vector<float>> scans;
  Walk() {
    for (int k = 0; k <= 1000; ++k)
      poses.add(walking(0.01 * k));  // 10 s at 100 Hz
    for (int s = 0; s < 90; ++s)
      scans.push_back(stairs_ranges(model, walking(0.1 * s + 0.05)));
  }
  ScanView view(size_t s) const {
    return ScanView{
        scans[s].data(), 682, (44 - 384) * kStep, kStep, 0.1 * static_cast<double>(s) + 0.05,
        0.1 / 1024};
  }
};

void BM_ScanProjection(benchmark::State& state) {
  static const Walk w;
  std::vector<TerrainPoint> pts;
  pts.reserve(2048);
  size_t s = 0;
  for (auto _ : state) {
    project_scan(w.model, w.poses, w.view(s), &pts);
    s = (s + 1) % w.scans.size();
  }
}
BENCHMARK(BM_ScanProjection)->Unit(benchmark::kMicrosecond);

// One URG scan into the map: projection with per-beam poses, PCL outlier removal, scrolling,
// per-cell fusion. The budget: 2 ms on one core.
void BM_FuseUrgScan(benchmark::State& state) {
  static const Walk w;
  TerrainMapper tm(w.model, ElevationMapConfig{});
  size_t s = 0;
  for (auto _ : state) {
    tm.add_scan(w.poses, w.view(s));
    s = (s + 1) % w.scans.size();
  }
  state.counters["points"] = static_cast<double>(tm.last_points().size());
}
BENCHMARK(BM_FuseUrgScan)->Unit(benchmark::kMicrosecond);

const ElevationMap& stairs_map() {
  static const ElevationMap map = [] {
    ElevationMap m;
    m.recentre(0.45, 0.0, 0.0);
    std::vector<TerrainPoint> pts;
    for (int i = 0; i < 150; ++i) {
      for (int j = 0; j < 150; ++j) {
        const float x = static_cast<float>(m.origin_x_m() + (i + 0.5) * 0.01);
        const float y = static_cast<float>(m.origin_y_m() + (j + 0.5) * 0.01);
        pts.push_back({Eigen::Vector3f(x, y, x < 0.3f ? 0.0f : x < 0.45f ? 0.02f : 0.04f), 1e-6f});
      }
    }
    m.fuse(pts);
    return m;
  }();
  return map;
}

void BM_BestFoothold(benchmark::State& state) {
  const ElevationMap& map = stairs_map();
  FootholdModel fm;
  double x = 0.25;
  for (auto _ : state) {
    benchmark::DoNotOptimize(best_foothold(map, fm, x, 0.0, 0.02));
    x = x > 0.6 ? 0.25 : x + 0.013;
  }
}
BENCHMARK(BM_BestFoothold)->Unit(benchmark::kMicrosecond);

void BM_FootholdCost(benchmark::State& state) {
  const ElevationMap& map = stairs_map();
  FootholdModel fm;
  for (auto _ : state)
    benchmark::DoNotOptimize(foothold_cost(map, fm, 0.375, 0.0, 0.02));
}
BENCHMARK(BM_FootholdCost)->Unit(benchmark::kMicrosecond);

void BM_MapMessage(benchmark::State& state) {
  const ElevationMap& map = stairs_map();
  std::vector<uint8_t> buf;
  for (auto _ : state) {
    const auto m = to_message(map, 1);
    buf.resize(static_cast<size_t>(m.getEncodedSize()));
    m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  }
  state.counters["bytes"] = static_cast<double>(buf.size());
}
BENCHMARK(BM_MapMessage)->Unit(benchmark::kMicrosecond);

// 30 recorded frames (rendered once: the robot turning past the goal, lighting varying).
const std::vector<cv::Mat>& frames() {
  static const std::vector<cv::Mat> f = [] {
    std::vector<cv::Mat> v;
    CameraModel cam;
    Scene s;
    s.goal_centre_m = Eigen::Vector3d(1.3, 0.1, 0.06);
    s.boxes.push_back(
        {Eigen::Vector3d(1.6, -0.5, 0.08), Eigen::Vector3d(0.1, 0.1, 0.08), {180, 60, 30}});
    for (int k = 0; k < 30; ++k) {
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.translate(Eigen::Vector3d(0, 0, 0.12));
      T.rotate(Eigen::AngleAxisd(-0.2 + 0.4 * k / 30.0, Eigen::Vector3d::UnitZ()));
      RenderOptions o;
      o.light_gain = 0.5 + k / 29.0;
      o.seed = static_cast<uint64_t>(k);
      cv::Mat img;
      render_scene(s, cam, T, o, &img);
      v.push_back(img);
    }
    return v;
  }();
  return f;
}

void BM_DetectAndTrack640x480(benchmark::State& state) {
  const auto& f = frames();
  GoalColour colour;
  GoalTracker tracker;
  cv::Mat hsv, mask;
  size_t k = 0;
  int found = 0;
  for (auto _ : state) {
    const Detection d = detect_goal(f[k], colour, &hsv, &mask);
    found += d.found;
    benchmark::DoNotOptimize(tracker.update(d));
    k = (k + 1) % f.size();
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["detected"] = static_cast<double>(found) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_DetectAndTrack640x480)->Unit(benchmark::kMillisecond);

void BM_RenderFrame(benchmark::State& state) {
  CameraModel cam;
  Scene s;
  cv::Mat img;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(Eigen::Vector3d(0, 0, 0.12));
  for (auto _ : state)
    render_scene(s, cam, T, RenderOptions{}, &img);
}
BENCHMARK(BM_RenderFrame)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bluefoot::upper

BENCHMARK_MAIN();
