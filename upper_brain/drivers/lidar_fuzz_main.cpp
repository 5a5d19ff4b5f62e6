// upper_lidar_fuzz [--inputs N] [--seed S]: the long fuzz run of both LIDAR parsers; prints a
// table.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "drivers/lidar_fuzz.h"

int main(int argc, char** argv) {
  unsigned long long inputs = 1000000, seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--inputs")) {
      inputs = std::strtoull(argv[i + 1], nullptr, 10);
    } else if (!std::strcmp(argv[i], "--seed")) {
      seed = std::strtoull(argv[i + 1], nullptr, 10);
    } else {
      std::fprintf(stderr, "usage: upper_lidar_fuzz [--inputs N] [--seed S]\n");
      return 2;
    }
  }
  using bluefoot::upper::FuzzReport;
  const FuzzReport s = bluefoot::upper::fuzz_scip(seed, inputs);
  const FuzzReport x = bluefoot::upper::fuzz_xv11(seed + 1, inputs);
  const FuzzReport d = bluefoot::upper::fuzz_xv11_driver(seed + 2, inputs);
  std::printf("| parser | inputs | bytes | malformed | X delivered | Y delivered | rejections |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const auto& [name, r] :
       {std::pair<const char*, FuzzReport>{"SCIP 2.0", s}, {"XV-11", x}, {"XV-11 driver", d}}) {
    std::printf("| %s | %llu | %llu | %llu | %.4f %% | %.4f %% | %llu |\n", name,
                static_cast<unsigned long long>(r.inputs), static_cast<unsigned long long>(r.bytes),
                static_cast<unsigned long long>(r.malformed),
                100.0 * static_cast<double>(r.x_delivered) / static_cast<double>(r.inputs),
                100.0 * static_cast<double>(r.y_delivered) / static_cast<double>(r.inputs),
                static_cast<unsigned long long>(r.parser_errors));
  }
  std::printf("XV-11 driver scans delivered: %llu\n", static_cast<unsigned long long>(d.scans));
  const bool ok = !s.malformed && !x.malformed && !d.malformed && s.y_delivered == s.inputs &&
                  x.y_delivered == x.inputs && d.y_delivered == d.inputs;
  return ok ? 0 : 1;
}
