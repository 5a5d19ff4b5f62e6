// Surface reconstruction per window (tools/bluefoot bench upper): MLS normal and curvature of one
// 9 x 9 cm window of a noisy stairs map, without and with the greedy projection mesh. The window
// bounds the cost: at most 81 points whatever the map holds.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "nav/foothold_surface.h"
#include "terrain/surface_patch.h"

namespace bluefoot::upper {
namespace {

const ElevationMap& noisy_stairs() {
  static const ElevationMap map = [] {
    ElevationMap m;
    m.recentre(0.45, 0.0, 0.0);
    std::mt19937 rng(3);
    std::normal_distribution<float> noise(0.0f, 0.001f);
    std::vector<TerrainPoint> pts;
    for (int i = 0; i < m.cells(); ++i) {
      for (int j = 0; j < m.cells(); ++j) {
        const float x = static_cast<float>(m.origin_x_m() + (i + 0.5) * m.resolution_m());
        const float y = static_cast<float>(m.origin_y_m() + (j + 0.5) * m.resolution_m());
        const float h = x < 0.3f ? 0.0f : x < 0.45f ? 0.02f : 0.04f;
        pts.push_back({Eigen::Vector3f(x, y, h + noise(rng)), 1e-6f});
      }
    }
    m.fuse(pts);
    return m;
  }();
  return map;
}

void surface_window(benchmark::State& state, bool mesh) {
  const ElevationMap& map = noisy_stairs();
  SurfaceConfig c;
  c.mesh = mesh;
  double x = 0.25;  // across treads and edges
  size_t triangles = 0, windows = 0;
  for (auto _ : state) {
    const SurfacePatch s = reconstruct_surface(map, x, 0.01, c);
    benchmark::DoNotOptimize(s.normal_W);
    triangles += s.mesh.size();
    ++windows;
    x = x > 0.6 ? 0.25 : x + 0.013;
  }
  state.counters["triangles"] = static_cast<double>(triangles) / static_cast<double>(windows);
}

void BM_SurfaceWindow(benchmark::State& state) {
  surface_window(state, false);
}
BENCHMARK(BM_SurfaceWindow)->Unit(benchmark::kMicrosecond);

void BM_SurfaceWindowMesh(benchmark::State& state) {
  surface_window(state, true);
}
BENCHMARK(BM_SurfaceWindowMesh)->Unit(benchmark::kMicrosecond);

// A foothold query on the MLS surface: every candidate within 4 cm (49 cells) fitted in one
// batched pass, then costed against its fitted plane (nav/foothold_surface.h). Budget 1 ms.
void BM_BestFootholdOnSurface(benchmark::State& state) {
  const ElevationMap& map = noisy_stairs();
  const FootholdModel fm;
  const SurfaceConfig sc;
  double x = 0.25;
  for (auto _ : state) {
    benchmark::DoNotOptimize(best_foothold_on_surface(map, fm, sc, x, 0.0, 0.02));
    x = x > 0.6 ? 0.25 : x + 0.013;
  }
}
BENCHMARK(BM_BestFootholdOnSurface)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace bluefoot::upper
