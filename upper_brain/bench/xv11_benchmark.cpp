// The XV-11 parser on one full turn (90 packets, 1980 bytes; tools/bluefoot bench upper).
#include <benchmark/benchmark.h>

#include <vector>

#include "drivers/xv11_parser.h"
#include "lidar_wire/xv11_emulator.h"

namespace bluefoot::upper {
namespace {

void BM_Xv11ParseTurn(benchmark::State& state) {
  std::vector<float> ranges(360);
  for (size_t i = 0; i < ranges.size(); ++i) {
    ranges[i] = 0.3f + 0.01f * static_cast<float>(i % 300);
  }
  lidar_wire::Xv11Reading readings[lidar_wire::kXv11ReadingsPerTurn];
  lidar_wire::xv11_readings_from_ranges(ranges.data(), ranges.size(), {}, readings);
  std::vector<uint8_t> turn(lidar_wire::kXv11PacketsPerTurn * lidar_wire::kXv11PacketBytes);
  lidar_wire::xv11_turn(readings, 300.0, turn.data());
  Xv11Parser p;
  size_t turns = 0;
  for (auto _ : state) {
    for (uint8_t b : turn) {
      turns += p.push(b) ? 1 : 0;
    }
  }
  benchmark::DoNotOptimize(turns);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(turn.size()));
}
BENCHMARK(BM_Xv11ParseTurn)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace bluefoot::upper
