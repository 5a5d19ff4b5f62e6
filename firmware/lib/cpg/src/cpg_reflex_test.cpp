// The reflexes of eq. 5.2-5.3: the tipping direction from the trunk rates, which legs react,
// and what the reaction does to a swing (shorter, lower).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cpg_util_test.h"

namespace bluefoot {
namespace cpg {
namespace {

using test::default_model;

TEST(CpgReflex, NoDisturbanceChangesNothing) {
  const CpgModel& m = default_model();
  CpgState a, b;
  test::random_state(3, a);
  b = a;
  CpgInput with, without;
  with.speed_mps = without.speed_mps = 0.08f;
  with.reflex_enabled = true;
  with.trunk_rate_radps[0] = with.trunk_rate_ref_radps[0] = 0.3f;  // rate = reference
  with.trunk_rate_radps[1] = with.trunk_rate_ref_radps[1] = -0.2f;
  CpgOutput oa, ob;
  for (int k = 0; k < 300; ++k) {
    cpg_update(m, a, with, 0.01f, oa);
    cpg_update(m, b, without, 0.01f, ob);
    for (int i = 0; i < kLegs; ++i) {
      ASSERT_EQ(oa.reflex[i], 0.0f);
      ASSERT_EQ(a.y1[i], b.y1[i]);  // bit for bit: the normalised reflex is exactly 0
      ASSERT_EQ(a.y2[i], b.y2[i]);
    }
  }
}

TEST(CpgReflex, TheSinkingLegsReact) {
  // Independent check of eq. 5.3's direction (errata resolution 102): for a trunk turning at
  // omega, the hip at r sinks at (omega x r)_z; the legs that sink fastest must get the largest
  // activation, whatever omega.
  const CpgModel& m = default_model();
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<float> u(-1.5f, 1.5f);
  for (int n = 0; n < 200; ++n) {
    CpgInput in;
    in.reflex_enabled = true;
    in.trunk_rate_radps[0] = u(rng);
    in.trunk_rate_radps[1] = u(rng);
    float eps[2], reflex[kLegs];
    cpg_reflex(m, in, eps, reflex);
    float sink[kLegs];
    for (int i = 0; i < kLegs; ++i) {
      const float rx = m.hip_direction_xy[i][0], ry = m.hip_direction_xy[i][1];
      sink[i] = -(in.trunk_rate_radps[0] * ry - in.trunk_rate_radps[1] * rx);  // -(w x r)_z
    }
    for (int i = 0; i < kLegs; ++i) {
      for (int j = 0; j < kLegs; ++j) {
        if (sink[i] > sink[j] + 1e-3f) {
          EXPECT_GE(reflex[i], reflex[j]) << n << ": leg " << i << " sinks faster than " << j;
        }
      }
    }
  }
}

TEST(CpgReflex, RollAndPitchCases) {
  const CpgModel& m = default_model();
  CpgInput in;
  in.reflex_enabled = true;
  float eps[2], reflex[kLegs];
  // Roll rate +x: left side up, right side down: the trunk tips to the right (-y).
  in.trunk_rate_radps[0] = 0.8f;
  cpg_reflex(m, in, eps, reflex);
  EXPECT_FLOAT_EQ(eps[0], 0.0f);
  EXPECT_FLOAT_EQ(eps[1], -0.8f);
  EXPECT_GT(reflex[kRearRight], 0.9f);
  EXPECT_GT(reflex[kFrontRight], 0.9f);
  // The rising side: eq. 5.3 gives T_i = |eps| (1 - cos 45 deg) = 0.23 rad/s, below c.
  EXPECT_LT(reflex[kFrontLeft], 0.1f);
  EXPECT_LT(reflex[kRearLeft], 0.1f);
  // Pitch rate +y: nose down (REP-103): the trunk tips forward (+x).
  in.trunk_rate_radps[0] = 0.0f;
  in.trunk_rate_radps[1] = 0.8f;
  cpg_reflex(m, in, eps, reflex);
  EXPECT_FLOAT_EQ(eps[0], 0.8f);
  EXPECT_GT(reflex[kFrontLeft], 0.9f);
  EXPECT_GT(reflex[kFrontRight], 0.9f);
  EXPECT_LT(reflex[kRearLeft], 0.1f);
  // Below the threshold c: a small tipping rate gives a small activation.
  in.trunk_rate_radps[1] = 0.1f;
  cpg_reflex(m, in, eps, reflex);
  EXPECT_LT(reflex[kFrontLeft], 0.1f);
  // Disabled: nothing.
  in.reflex_enabled = false;
  in.trunk_rate_radps[1] = 2.0f;
  cpg_reflex(m, in, eps, reflex);
  for (float r : reflex) {
    EXPECT_EQ(r, 0.0f);
  }
}

TEST(CpgReflex, FootPositionsOrHipDirections) {
  const CpgModel& m = default_model();
  CpgInput a, b;
  a.reflex_enabled = b.reflex_enabled = true;
  a.trunk_rate_radps[0] = b.trunk_rate_radps[0] = 0.5f;
  a.trunk_rate_radps[1] = b.trunk_rate_radps[1] = -0.3f;
  for (int i = 0; i < kLegs; ++i) {
    b.foot_xy_m[i][0] = 0.22f * m.hip_direction_xy[i][0];  // feet along the hips
    b.foot_xy_m[i][1] = 0.22f * m.hip_direction_xy[i][1];
  }
  float eps[2], ra[kLegs], rb[kLegs];
  cpg_reflex(m, a, eps, ra);
  cpg_reflex(m, b, eps, rb);
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_NEAR(ra[i], rb[i], 1e-6f);
  }
  // A foot moved to the other side of the body reacts like that side.
  b.foot_xy_m[kFrontLeft][1] = -0.15f;
  cpg_reflex(m, b, eps, rb);
  EXPECT_NE(ra[kFrontLeft], rb[kFrontLeft]);
}

// Swing duration and peak lift of leg `leg` over the last 10 s of a 20 s trot.
void swing_stats(const CpgInput& in, int leg, double* swing_s, double* peak_lift) {
  const CpgModel& m = default_model();
  CpgState s;
  cpg_reset(m, s, Gait::kTrot, 0.0f);
  CpgOutput o;
  int swing_samples = 0, swings = 0;
  bool was = false;
  *peak_lift = 0.0;
  for (int k = 0; k < 2000; ++k) {
    cpg_update(m, s, in, 0.01f, o);
    if (k >= 1000) {
      swing_samples += o.swing[leg] ? 1 : 0;
      swings += (o.swing[leg] && !was) ? 1 : 0;
      *peak_lift = std::max(*peak_lift, static_cast<double>(o.lift[leg]));
    }
    was = o.swing[leg];
  }
  *swing_s = swings > 0 ? 0.01 * swing_samples / swings : 0.0;
}

TEST(CpgReflex, ReflexedSwingsAreShorterAndLower) {
  CpgInput calm, tipping;
  calm.speed_mps = tipping.speed_mps = 0.08f;
  tipping.reflex_enabled = true;
  tipping.trunk_rate_radps[0] = 0.8f;  // tipping to the right, toward FR and RR
  double swing_calm, swing_tip, lift_calm, lift_tip;
  swing_stats(calm, kFrontRight, &swing_calm, &lift_calm);
  swing_stats(tipping, kFrontRight, &swing_tip, &lift_tip);
  // Psi_omega = 1 + A_omega psi speeds the swing (the coupling pulls back part of it);
  // Psi_M = 1 - A_mu psi lowers the limit cycle to sqrt(1 - A_mu) = 0.71 of the height.
  EXPECT_LT(swing_tip, 0.9 * swing_calm) << swing_tip << " vs " << swing_calm;
  EXPECT_LT(lift_tip, 0.9 * lift_calm) << lift_tip << " vs " << lift_calm;
  // The left legs, rising, are barely reflexed (psi ~ 0.075, see RollAndPitchCases).
  double swing_fl, lift_fl, swing_fl_calm, lift_fl_calm;
  swing_stats(tipping, kFrontLeft, &swing_fl, &lift_fl);
  swing_stats(calm, kFrontLeft, &swing_fl_calm, &lift_fl_calm);
  EXPECT_GT(lift_fl, 0.9 * lift_fl_calm);
  EXPECT_GT(lift_fl, lift_tip);
}

}  // namespace
}  // namespace cpg
}  // namespace bluefoot
