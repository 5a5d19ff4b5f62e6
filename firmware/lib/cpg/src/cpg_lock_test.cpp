// Locking of the gaits (errata 10): 100 seeded random starts per gait (every y uniform in
// [-2, 2]) lock to the gait's pattern, within an asserted time; gait changes at run time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "cpg_util_test.h"

namespace bluefoot {
namespace cpg {
namespace {

using test::analyse;
using test::default_model;
using test::random_state;

constexpr float kTolerance = 0.02f;  // issue 10: lock = every offset within 0.02 of its final value

// The pattern error of a settled offset vector, max over legs [cycles].
float pattern_error(const float* got, Gait g) {
  float e = 0.0f;
  for (int i = 0; i < kLegs; ++i) {
    const float d =
        std::fabs(detail::wrap_half(got[i] - kGaitPhaseOffsets[static_cast<int>(g)][i]));
    e = std::max(e, d);
  }
  return e;
}

void lock_from_random_starts(Gait g, float max_lock_s, float max_pattern_error) {
  const CpgModel& m = default_model();
  CpgInput in;
  in.gait = g;
  in.speed_mps = 0.08f;
  const float period = 1.0f / cpg_frequency_hz(m, in.speed_mps, 0.0f);
  float worst = 0.0f, sum = 0.0f, worst_err = 0.0f;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    CpgState s;
    random_state(seed, s);
    s.blend = g == Gait::kWalk ? 1.0f : 0.0f;
    const auto r = test::run(m, s, in, 30.0f, 0.01f);
    const auto lock = analyse(r, 0, period, kTolerance);
    ASSERT_TRUE(lock.locked) << "seed " << seed;
    const float err = pattern_error(lock.offsets, g);
    EXPECT_LE(err, max_pattern_error) << "seed " << seed;
    EXPECT_LE(lock.lock_time_s, max_lock_s) << "seed " << seed;
    EXPECT_EQ(r.final_state.state_resets, 0u);
    worst = std::max(worst, lock.lock_time_s);
    worst_err = std::max(worst_err, err);
    sum += lock.lock_time_s;
  }
  std::printf("gait %d: lock time mean %.2f s, max %.2f s; pattern error max %.4f cycles\n",
              static_cast<int>(g), static_cast<double>(sum / 100.0f), static_cast<double>(worst),
              static_cast<double>(worst_err));
}

// Lock time bound 3 s: measured worst 1.5 s (trot) and 1.7 s (walk) over these 100 seeds; the
// contraction rate 4 k - a Gamma = 4/s guarantees the transverse error shrinks e-fold per 0.25 s.
// Pattern error 0.005 cycles: the windowed offsets settle to ~1e-4.
TEST(CpgLock, TrotFrom100RandomStarts) {
  lock_from_random_starts(Gait::kTrot, 3.0f, 0.005f);
}

TEST(CpgLock, WalkFrom100RandomStarts) {
  lock_from_random_starts(Gait::kWalk, 3.0f, 0.005f);
}

}  // namespace
}  // namespace cpg
}  // namespace bluefoot

namespace bluefoot {
namespace cpg {
namespace {

// Switches gait at t_switch from a random start and checks the new gait's lock after it.
void switch_gait(Gait from, Gait to, std::uint64_t seed, float* lock_after_switch) {
  const CpgModel& m = default_model();
  CpgState s;
  random_state(seed, s);
  s.blend = from == Gait::kWalk ? 1.0f : 0.0f;
  CpgInput in;
  in.gait = from;
  in.speed_mps = 0.06f;
  const float dt = 0.01f;
  const float t_switch = 10.0f;
  test::Run<float> r;
  r.dt = dt;
  r.n = 3000;
  r.phases.resize(static_cast<size_t>(r.n) * kLegs);
  float min_radius = 1e9f;
  CpgOutput o;
  for (int k = 0; k < r.n; ++k) {
    if (static_cast<float>(k) * dt >= t_switch) {
      in.gait = to;
    }
    cpg_update(m, s, in, dt, o);
    for (int i = 0; i < kLegs; ++i) {
      r.phases[static_cast<size_t>(k) * kLegs + i] = o.phase[i];
      if (static_cast<float>(k) * dt > 5.0f) {
        min_radius = std::min(min_radius, std::hypot(o.y1[i], o.y2[i]));
      }
    }
  }
  // The oscillators never stop during the change: every radius stays near sqrt(Gamma).
  EXPECT_GT(min_radius, 0.9f);
  const float period = 1.0f / cpg_frequency_hz(m, in.speed_mps, 0.0f);
  const auto before = test::analyse(r, 0, period, kTolerance);  // whole run: settles on `to`
  const auto lock = test::analyse(r, static_cast<int>(t_switch / dt), period, kTolerance);
  ASSERT_TRUE(lock.locked) << "seed " << seed;
  EXPECT_LE(pattern_error(lock.offsets, to), 0.01f);
  EXPECT_LE(pattern_error(before.offsets, to), 0.01f);
  *lock_after_switch = lock.lock_time_s;
}

TEST(CpgLock, TrotToWalkAndBackAtRunTime) {
  float worst_tw = 0.0f, worst_wt = 0.0f;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    float t = 0.0f;
    switch_gait(Gait::kTrot, Gait::kWalk, seed, &t);
    worst_tw = std::max(worst_tw, t);
    switch_gait(Gait::kWalk, Gait::kTrot, seed, &t);
    worst_wt = std::max(worst_wt, t);
  }
  // The blend takes gait_blend_time_s = 2 s; the windowed offsets trail by one period (1.1 s).
  EXPECT_LE(worst_tw, 5.0f);
  EXPECT_LE(worst_wt, 5.0f);
  std::printf("lock after switch: trot->walk %.2f s, walk->trot %.2f s (worst of 20)\n",
              static_cast<double>(worst_tw), static_cast<double>(worst_wt));
}

TEST(CpgLock, WalkFootfallSequenceIsAlwaysFlRrFrRl) {
  // The lateral-sequence walk: touch-downs in the order FL, RR, FR, RL, every cycle.
  const CpgModel& m = default_model();
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    CpgState s;
    random_state(seed, s);
    s.blend = 1.0f;
    CpgInput in;
    in.gait = Gait::kWalk;
    in.speed_mps = 0.04f;
    CpgOutput o;
    std::vector<int> order;
    bool was_swing[kLegs] = {};
    for (int k = 0; k < 3000; ++k) {
      cpg_update(m, s, in, 0.01f, o);
      for (int i = 0; i < kLegs; ++i) {
        if (k > 500 && was_swing[i] && !o.swing[i]) {
          order.push_back(i);
        }
        was_swing[i] = o.swing[i];
      }
    }
    ASSERT_GE(order.size(), 40u);
    const int next[kLegs] = {kRearRight, kFrontLeft, kFrontRight, kRearLeft};  // after leg i
    for (size_t j = 0; j + 1 < order.size(); ++j) {
      ASSERT_EQ(order[j + 1], next[order[j]]) << "seed " << seed << " touch-down " << j;
    }
  }
}

TEST(CpgLock, ContractionConditionHoldsForTheDefaults) {
  // docs/gait.md: the pattern is globally attracting when 4 k > a Gamma (complete graph of four
  // legs, Laplacian eigenvalue 4). Keep the defaults inside it, with margin.
  const CpgModel& m = default_model();
  EXPECT_GT(4.0f * m.coupling_per_s, 1.5f * m.convergence_rate_per_s * m.amplitude_sq);
}

}  // namespace
}  // namespace cpg
}  // namespace bluefoot
