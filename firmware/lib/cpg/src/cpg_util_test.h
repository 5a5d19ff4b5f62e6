// Test helpers: run the CPG from a seeded random state and measure its locking.
#pragma once

#include <random>
#include <vector>

#include "bluefoot/cpg/cpg.h"
#include "bluefoot/cpg/cpg_lock.h"
#include "bluefoot/cpg/cpg_model.h"

namespace bluefoot {
namespace cpg {
namespace test {

inline const CpgModel& default_model() {
  static const CpgModel m = cpg_default_model(bluefoot_default_model());
  return m;
}

/// Every y drawn uniformly in [-2, 2] from seed (std::mt19937_64, the CLI draws the same way).
template <typename T>
void random_state(std::uint64_t seed, CpgStateT<T>& s) {
  cpg_reset(cpg_model_cast<T>(default_model()), s, Gait::kTrot, T(0));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < kLegs; ++i) {
    s.y1[i] = static_cast<T>(u(rng));
    s.y2[i] = static_cast<T>(u(rng));
  }
}

template <typename T>
struct Run {
  std::vector<T> phases;  // n x kLegs
  int n = 0;
  T dt = T(0.01);
  CpgStateT<T> final_state{};
  CpgOutputT<T> last{};
};

/// Runs `model` from `s` for duration_s at dt with `in`; records every sample's phases.
template <typename T>
Run<T> run(const CpgModelT<T>& model, CpgStateT<T> s, CpgInputT<T> in, T duration_s, T dt) {
  Run<T> r;
  r.dt = dt;
  r.n = static_cast<int>(duration_s / dt + T(0.5));
  r.phases.resize(static_cast<size_t>(r.n) * kLegs);
  for (int k = 0; k < r.n; ++k) {
    cpg_update(model, s, in, dt, r.last);
    for (int i = 0; i < kLegs; ++i) {
      r.phases[static_cast<size_t>(k) * kLegs + i] = r.last.phase[i];
    }
  }
  r.final_state = s;
  return r;
}

template <typename T>
LockResultT<T> analyse(const Run<T>& r, int first_sample, T period_s, T tolerance) {
  const int n = r.n - first_sample;
  std::vector<T> work(static_cast<size_t>(n) * kLegs);
  const int window = static_cast<int>(period_s / r.dt + T(0.5));
  return cpg_lock_analysis<T>(
      reinterpret_cast<const T(*)[kLegs]>(r.phases.data() + first_sample * kLegs), n, r.dt, window,
      tolerance, reinterpret_cast<T(*)[kLegs]>(work.data()));
}

}  // namespace test
}  // namespace cpg
}  // namespace bluefoot
