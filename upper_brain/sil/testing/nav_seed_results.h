// The ten-seed navigation check is split so that ctest can spread its walking runs over the
// cores: each seed is its own test (nav_seeds_test.cpp) and writes one line here; the summary
// test (nav_seeds_summary_test.cpp, a ctest fixture that needs all ten) reads and deletes them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace bluefoot::upper {

struct NavSeedResult {
  uint64_t seed = 0;
  bool reached = false;
  double spl = 0.0;
};

std::string nav_seed_result_path(const std::string& dir, uint64_t seed);
/// false when the file cannot be written.
bool write_nav_seed_result(const std::string& dir, const NavSeedResult& r);
/// nullopt when the file is missing or malformed.
std::optional<NavSeedResult> read_nav_seed_result(const std::string& dir, uint64_t seed);

}  // namespace bluefoot::upper
