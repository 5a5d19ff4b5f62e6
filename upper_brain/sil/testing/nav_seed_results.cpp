#include "sil/testing/nav_seed_results.h"

#include <cstdio>
#include <fstream>

namespace bluefoot::upper {

std::string nav_seed_result_path(const std::string& dir, uint64_t seed) {
  return dir + "/nav_seed_" + std::to_string(seed) + ".txt";
}

bool write_nav_seed_result(const std::string& dir, const NavSeedResult& r) {
  std::ofstream f(nav_seed_result_path(dir, r.seed), std::ios::trunc);
  f.precision(17);
  f << r.seed << ' ' << (r.reached ? 1 : 0) << ' ' << r.spl << '\n';
  return static_cast<bool>(f);
}

std::optional<NavSeedResult> read_nav_seed_result(const std::string& dir, uint64_t seed) {
  std::ifstream f(nav_seed_result_path(dir, seed));
  NavSeedResult r;
  int reached = -1;
  if (!(f >> r.seed >> reached >> r.spl) || r.seed != seed || (reached != 0 && reached != 1)) {
    return std::nullopt;
  }
  r.reached = reached == 1;
  return r;
}

}  // namespace bluefoot::upper
