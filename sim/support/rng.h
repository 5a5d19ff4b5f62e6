// Seeded randomness for the simulator. std::mt19937_64 is fully specified by the standard, and
// the distributions here are written out (not std::normal_distribution, whose algorithm is the
// library's choice), so a seed gives the same numbers everywhere.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace bluefoot::sim {

class Rng {
 public:
  explicit Rng(uint64_t seed) : gen_(seed) {}
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }
  /// Standard normal (Box-Muller, both values used).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = uniform();
    while (u1 <= 0.0) {
      u1 = uniform();
    }
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * M_PI * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * M_PI * u2);
  }
  /// Number of failures before the first success of a Bernoulli(p) sequence, p in (0, 1].
  uint64_t geometric(double p) {
    if (p >= 1.0) {
      return 0;
    }
    double u = uniform();
    while (u <= 0.0) {
      u = uniform();
    }
    const double k = std::floor(std::log(u) / std::log1p(-p));
    return k > 1e18 ? static_cast<uint64_t>(1e18) : static_cast<uint64_t>(k);
  }
  uint64_t next_u64() { return gen_(); }

 private:
  std::mt19937_64 gen_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// A seed for one named stream derived from the run seed (so adding a stream changes no other).
uint64_t derive_seed(uint64_t run_seed, const char* stream_name);

}  // namespace bluefoot::sim
