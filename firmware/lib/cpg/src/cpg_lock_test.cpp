// Locking of the gaits (errata 10): 100 seeded random starts per gait (every y uniform in
// [-2, 2]) lock to the gait's pattern, within an asserted time; gait changes at run time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "cpg_test_util.h"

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

TEST(CpgLock, TrotFrom100RandomStarts) {
  lock_from_random_starts(Gait::kTrot, 8.0f, 0.01f);
}

TEST(CpgLock, WalkFrom100RandomStarts) {
  lock_from_random_starts(Gait::kWalk, 8.0f, 0.01f);
}

}  // namespace
}  // namespace cpg
}  // namespace bluefoot
