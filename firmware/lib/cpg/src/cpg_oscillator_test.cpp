// The oscillators of eq. 5.1-5.4: limit cycle (amplitude sqrt(Gamma), period 1/f, duty factor
// beta), the phase convention, float32 against double, and bad inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "cpg_util_test.h"

namespace bluefoot {
namespace cpg {
namespace {

using test::default_model;

// Touch-down instants of leg `leg` (y2 crossing from > 0 to <= 0), linearly interpolated.
template <typename T>
std::vector<double> touchdowns(const CpgModelT<T>& m, CpgStateT<T> s, const CpgInputT<T>& in,
                               double duration, double dt, int leg, double* stance_fraction,
                               double* radius_min, double* radius_max, double after_s) {
  std::vector<double> t, lift;
  CpgOutputT<T> o;
  *radius_min = 1e9;
  *radius_max = 0.0;
  const int n = static_cast<int>(duration / dt + 0.5);
  for (int k = 0; k < n; ++k) {
    const double y2_before = static_cast<double>(s.y2[leg]);
    cpg_update(m, s, in, static_cast<T>(dt), o);
    const double y2 = static_cast<double>(s.y2[leg]);
    const double cross = (k + y2_before / (y2_before - y2)) * dt;
    if (y2_before > 0.0 && y2 <= 0.0) {
      t.push_back(cross);
    } else if (y2_before <= 0.0 && y2 > 0.0) {
      lift.push_back(cross);
    }
    if ((k + 1) * dt >= after_s) {
      const double r = std::hypot(static_cast<double>(s.y1[leg]), y2);
      *radius_min = std::min(*radius_min, r);
      *radius_max = std::max(*radius_max, r);
    }
  }
  // Stance fraction from the interpolated crossings (counting samples would be biased when the
  // period is a whole number of samples): each stance runs from a touch-down to the next
  // lift-off, over the cycles after after_s.
  double stance = 0.0, cycles = 0.0;
  for (size_t j = 0; j + 1 < t.size(); ++j) {
    if (t[j] < after_s) {
      continue;
    }
    for (double l : lift) {
      if (l > t[j]) {
        stance += (l - t[j]) / (t[j + 1] - t[j]);
        cycles += 1.0;
        break;
      }
    }
  }
  *stance_fraction = cycles > 0.0 ? stance / cycles : 0.0;
  return t;
}

void check_limit_cycle(Gait g, double speed, double duty_tol) {
  const CpgModel& m = default_model();
  CpgState s;
  cpg_reset(m, s, g, 0.1f);
  CpgInput in;
  in.gait = g;
  in.speed_mps = static_cast<float>(speed);
  double duty = 0, rmin = 0, rmax = 0;
  const auto td = touchdowns(m, s, in, 40.0, 0.01, 0, &duty, &rmin, &rmax, 10.0);
  ASSERT_GE(td.size(), 20u);
  // Period: mean touch-down interval over the last 10 cycles.
  const double period = (td.back() - td[td.size() - 11]) / 10.0;
  const double f = static_cast<double>(cpg_frequency_hz(m, in.speed_mps, 0.0f));
  // 0.1 %: the 128-cell quadrature of the cycle time (duty_shaping) and RK4 at 2.5 ms.
  EXPECT_NEAR(period, 1.0 / f, 1e-3 / f) << "gait " << static_cast<int>(g);
  // Amplitude sqrt(Gamma) = 1: locked, the coupling vanishes (the time-phase map makes the
  // pulled-to point the leg's own point), so the state is on the Hopf circle to RK4 and
  // quadrature accuracy (1e-3).
  EXPECT_NEAR(rmin, 1.0, 1e-3);
  EXPECT_NEAR(rmax, 1.0, 1e-3);
  const double beta = static_cast<double>(m.duty_factor[static_cast<int>(g)]);
  EXPECT_NEAR(duty, beta, duty_tol) << "gait " << static_cast<int>(g);
}

TEST(CpgOscillator, TrotLimitCycle) {
  // Duty factor 0.5 by symmetry; 0.002: 100 Hz crossing interpolation.
  check_limit_cycle(Gait::kTrot, 0.08, 0.002);
  check_limit_cycle(Gait::kTrot, 0.15, 0.002);
}

TEST(CpgOscillator, WalkLimitCycle) {
  // duty_shaping() corrects eq. 5.4's smooth switch (uncorrected: 0.729 for beta = 0.75);
  // 0.002: 100 Hz crossing interpolation and the 128-cell quadrature.
  check_limit_cycle(Gait::kWalk, 0.04, 0.002);
  check_limit_cycle(Gait::kWalk, 0.08, 0.002);
}

TEST(CpgOscillator, FrequencyFromSpeed) {
  const CpgModel& m = default_model();
  EXPECT_FLOAT_EQ(cpg_frequency_hz(m, 0.0f, 0.0f), m.frequency_min_hz);
  EXPECT_FLOAT_EQ(cpg_frequency_hz(m, 0.1f, 0.0f),
                  m.frequency_min_hz + 0.1f * m.frequency_per_speed_hz_per_mps);
  EXPECT_FLOAT_EQ(cpg_frequency_hz(m, -0.1f, 0.0f), cpg_frequency_hz(m, 0.1f, 0.0f));
  EXPECT_GT(cpg_frequency_hz(m, 0.0f, 0.3f), m.frequency_min_hz);  // turning on the spot steps
  EXPECT_FLOAT_EQ(cpg_frequency_hz(m, 100.0f, 0.0f), m.frequency_max_hz);
  EXPECT_FLOAT_EQ(cpg_frequency_hz(m, std::numeric_limits<float>::infinity(), 0.0f),
                  m.frequency_max_hz);
}

TEST(CpgOscillator, PhaseConvention) {
  // Phase decreases with time (clockwise), swing <=> phase in (0, 0.5), lift-off at 0.5.
  const CpgModel& m = default_model();
  CpgState s;
  cpg_reset(m, s, Gait::kTrot, 0.45f);  // FL in swing, just after lift-off
  CpgInput in;
  in.speed_mps = 0.08f;
  CpgOutput o;
  cpg_update(m, s, in, 0.01f, o);
  EXPECT_TRUE(o.swing[0]);
  EXPECT_LT(o.phase[0], 0.45f);
  EXPECT_GT(o.lift[0], 0.0f);
  EXPECT_LT(o.swing_progress[0], 0.5f);  // early in the swing
  // RL is half a cycle away: in stance.
  EXPECT_FALSE(o.swing[1]);
  EXPECT_EQ(o.lift[1], 0.0f);
  float off[kLegs];
  cpg_phase_offsets(s, off);
  EXPECT_NEAR(off[1], 0.5f, 1e-3f);
  EXPECT_NEAR(off[2], 0.0f, 1e-3f);
}

TEST(CpgOscillator, OffsetsAreTouchdownLags) {
  // In the locked walk the settled offsets equal the touch-down lags behind FL in time, the
  // definition `sim --json` uses from the contacts.
  const CpgModel& m = default_model();
  CpgState s;
  test::random_state(5, s);
  s.blend = 1.0f;
  CpgInput in;
  in.gait = Gait::kWalk;
  in.speed_mps = 0.04f;
  double duty, rmin, rmax;
  std::vector<double> td[kLegs];
  for (int i = 0; i < kLegs; ++i) {
    td[i] = touchdowns(m, s, in, 30.0, 0.01, i, &duty, &rmin, &rmax, 20.0);
  }
  const double period = 1.0 / static_cast<double>(cpg_frequency_hz(m, in.speed_mps, 0.0f));
  const double t_fl = td[0][td[0].size() - 3];
  for (int i = 1; i < kLegs; ++i) {
    double best = 1e9;
    for (double t : td[i]) {
      if (t >= t_fl && t - t_fl < best) {
        best = t - t_fl;
      }
    }
    // 0.01 cycles: 100 Hz crossing interpolation and the residual of the beta = 0.75 lock.
    EXPECT_NEAR(best / period, static_cast<double>(kGaitPhaseOffsets[1][i]), 0.01) << i;
  }
}

TEST(CpgOscillator, FloatMatchesDouble) {
  const CpgModel& mf = default_model();
  const CpgModelT<double> md = cpg_model_cast<double>(mf);
  for (Gait g : {Gait::kTrot, Gait::kWalk}) {
    CpgState sf;
    CpgStateT<double> sd;
    test::random_state(11, sf);
    test::random_state(11, sd);
    sd.blend = g == Gait::kWalk ? 1.0 : 0.0;
    sf.blend = g == Gait::kWalk ? 1.0f : 0.0f;
    CpgInput inf;
    CpgInputT<double> ind;
    inf.gait = ind.gait = g;
    inf.speed_mps = 0.1f;
    ind.speed_mps = 0.1;
    CpgOutput of;
    CpgOutputT<double> od;
    double worst = 0.0;
    for (int k = 0; k < 2000; ++k) {
      cpg_update(mf, sf, inf, 0.01f, of);
      cpg_update(md, sd, ind, 0.01, od);
      for (int i = 0; i < kLegs; ++i) {
        const double d =
            std::fabs(detail::wrap_half(static_cast<double>(of.phase[i]) - od.phase[i]));
        worst = std::max(worst, d);
      }
    }
    // The locked system is contracting, so float32 rounding (~1e-7 per step) does not
    // accumulate: 20 s stay within 1e-4 cycles (measured ~1e-6).
    EXPECT_LT(worst, 1e-4) << "gait " << static_cast<int>(g);
  }
}

TEST(CpgOscillator, BadInputsAreCountedNeverNaN) {
  const CpgModel& m = default_model();
  CpgState s;
  cpg_reset(m, s, Gait::kTrot, 0.0f);
  const CpgState before = s;
  CpgInput in;
  in.speed_mps = 0.08f;
  CpgOutput o;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (float dt : {0.0f, -0.01f, nan, std::numeric_limits<float>::infinity()}) {
    cpg_update(m, s, in, dt, o);
  }
  EXPECT_EQ(s.rejected_inputs, 4u);
  EXPECT_EQ(s.y1[0], before.y1[0]);
  EXPECT_EQ(s.time_s, before.time_s);
  in.speed_mps = nan;
  in.turn_rate_radps = nan;
  in.trunk_rate_radps[0] = nan;
  in.foot_xy_m[2][1] = nan;
  in.reflex_enabled = true;
  in.gait = static_cast<Gait>(7);
  for (int k = 0; k < 100; ++k) {
    cpg_update(m, s, in, 0.01f, o);
  }
  EXPECT_EQ(s.rejected_inputs, 4u + 100u * 5u);
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_TRUE(std::isfinite(o.y1[i]) && std::isfinite(o.y2[i]));
    EXPECT_TRUE(std::isfinite(o.lift[i]) && std::isfinite(o.phase[i]));
  }
  EXPECT_TRUE(std::isfinite(o.frequency_hz));
  EXPECT_EQ(o.frequency_hz, m.frequency_min_hz);  // NaN speed counts as standing still
}

TEST(CpgOscillator, HugeStatesAreBoundedAndStillLock) {
  const CpgModel& m = default_model();
  CpgState s;
  cpg_reset(m, s, Gait::kTrot, 0.0f);
  for (int i = 0; i < kLegs; ++i) {
    s.y1[i] = 1e6f * static_cast<float>(i + 1);
    s.y2[i] = -3e5f;
  }
  CpgInput in;
  in.speed_mps = 0.08f;
  const auto r = test::run(m, s, in, 20.0f, 0.01f);
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_LE(std::hypot(r.final_state.y1[i], r.final_state.y2[i]), m.max_radius);
  }
  const auto lock = test::analyse(r, 0, 1.0f / cpg_frequency_hz(m, 0.08f, 0.0f), 0.02f);
  EXPECT_TRUE(lock.locked);
  EXPECT_NEAR(lock.offsets[1], 0.5f, 0.01f);
  EXPECT_EQ(r.final_state.state_resets, 0u);
}

TEST(CpgOscillator, TheOriginAndTinyStatesStillLock) {
  // The all-zero state is the one the network cannot leave by itself: it restarts the pattern
  // (counted). A tiny but nonzero state grows out of the origin by itself (rate a Gamma).
  const CpgModel& m = default_model();
  CpgInput in;
  in.gait = Gait::kWalk;
  in.speed_mps = 0.08f;
  for (float scale : {0.0f, 1e-4f, 1e-2f}) {
    CpgState s;
    test::random_state(8, s);
    s.blend = 1.0f;
    for (int i = 0; i < kLegs; ++i) {
      s.y1[i] *= scale;
      s.y2[i] *= scale;
    }
    const auto r = test::run(m, s, in, 30.0f, 0.01f);
    const auto lock = test::analyse(r, 0, 1.0f / cpg_frequency_hz(m, 0.08f, 0.0f), 0.02f);
    EXPECT_TRUE(lock.locked) << scale;
    EXPECT_LT(lock.lock_time_s, 8.0f) << scale;
    EXPECT_NEAR(lock.offsets[1], 0.75f, 0.005f) << scale;
    EXPECT_EQ(r.final_state.state_resets, scale < m.min_radius ? 1u : 0u) << scale;
  }
}

}  // namespace
}  // namespace cpg
}  // namespace bluefoot
