// Given footholds (given_foothold.h): the Table 8 convention and frame change, the adoption rule,
// and the walk controller's swings landing on adopted footholds (and only on those).
#include "bluefoot/apps/motion_brain/given_foothold.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "bluefoot/apps/motion_brain/walk_controller.h"

namespace bluefoot::apps {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

TEST(GivenFoothold, ZerosAreNoneNonFiniteIsCountedPointsTurnIntoTheWalkFrame) {
  const float trunk_o[3] = {1.0f, 2.0f, 0.1f};
  const Vec3f body_w(0.5f, -0.25f, 0.0f);
  Vec3f p(9.0f, 9.0f, 9.0f);
  const float zero[3] = {0.0f, 0.0f, 0.0f};
  EXPECT_EQ(given_foothold_to_walk(zero, trunk_o, 0.3f, body_w, 0.1f, &p), GivenStatus::kNone);
  const float nan_x[3] = {kNan, 2.0f, 0.0f};
  EXPECT_EQ(given_foothold_to_walk(nan_x, trunk_o, 0.3f, body_w, 0.1f, &p),
            GivenStatus::kNonFinite);
  const float inf_z[3] = {1.0f, 2.0f, kInf};
  EXPECT_EQ(given_foothold_to_walk(inf_z, trunk_o, 0.3f, body_w, 0.1f, &p),
            GivenStatus::kNonFinite);
  const float huge[3] = {3e38f, -3e38f, 0.0f};
  const float far_trunk[3] = {-3e38f, 3e38f, 0.0f};  // the difference overflows
  EXPECT_EQ(given_foothold_to_walk(huge, far_trunk, 0.0f, body_w, 0.0f, &p),
            GivenStatus::kNonFinite);
  const float f[3] = {1.2f, 2.1f, -0.01f};
  const float bad_trunk[3] = {1.0f, kNan, 0.1f};
  EXPECT_EQ(given_foothold_to_walk(f, bad_trunk, 0.3f, body_w, 0.1f, &p), GivenStatus::kNonFinite);
  EXPECT_EQ(given_foothold_to_walk(f, trunk_o, kNan, body_w, 0.1f, &p), GivenStatus::kNonFinite);
  // O_0 heading 0.3 rad, W heading 0.3 + pi/2: (0.2, 0.1) ahead-left in O_0 is (-0.1, 0.2) in W.
  ASSERT_EQ(given_foothold_to_walk(f, trunk_o, 0.3f, body_w, 0.3f + 1.5707963f, &p),
            GivenStatus::kPoint);
  EXPECT_NEAR(p.x(), 0.5f - 0.1f, 1e-5f);
  EXPECT_NEAR(p.y(), -0.25f + 0.2f, 1e-5f);
  EXPECT_EQ(p.z(), 0.0f);  // heights are not taken: the plane of W
}

struct Judge {
  const RobotModel& model = bluefoot_default_model();
  AdoptionLimits lim{0.3f, 0.05f, 0.0f};
  TrunkPose trunk;
  Vec3f own;
  Judge() {
    lim.gamma_rad = model.gait.ankle_gamma_rad;
    trunk.position_m = Vec3f(0.0f, 0.0f, 0.1f - model.foot.radius_m);
    WalkController w(model, kMotionBrainDefaults);
    own = w.nominal_foot(0, 0.1f) + trunk.position_m;  // leg 0 (FL) on the plane z = 0
  }
  FootholdVerdict operator()(const Vec3f& given, float age_s, bool valid = true) const {
    GivenFoothold g;
    g.valid = valid;
    g.p_walk_m = given;
    g.age_s = age_s;
    return judge_given_foothold(model, 0, g, given, own, trunk, lim);
  }
};

TEST(GivenFoothold, AdoptionRuleFreshNearAndReachableElseTheReason) {
  const Judge j;
  ASSERT_NEAR(j.own.z(), 0.0f, 1e-6f);
  const Vec3f d(0.012f, 0.015f, 0.0f);
  EXPECT_EQ(j(j.own + d, 0.1f), FootholdVerdict::kAdopted);
  EXPECT_EQ(j(j.own + d, 0.1f, false), FootholdVerdict::kNone);
  EXPECT_EQ(j(j.own + d, 0.31f), FootholdVerdict::kStale);
  EXPECT_EQ(j(j.own + d, kNan), FootholdVerdict::kStale);
  EXPECT_EQ(j(j.own + Vec3f(0.04f, 0.04f, 0.0f), 0.0f), FootholdVerdict::kFar);  // 5.7 cm
  EXPECT_EQ(j(Vec3f(kNan, 0.0f, 0.0f), 0.0f), FootholdVerdict::kFar);            // never adopted
  // The height given does not matter (the plane's is used): 1 m up is still the own height.
  EXPECT_EQ(j(j.own + Vec3f(0.0f, 0.0f, 1.0f), 0.0f), FootholdVerdict::kAdopted);
  // Within the offset but beyond the leg: a trunk planned 20 cm away.
  Judge far = j;
  far.trunk.position_m.x() -= 0.2f;
  EXPECT_EQ(far(j.own + d, 0.1f), FootholdVerdict::kUnreachable);
}

// The trot of the walk controller (CPG, foothold and ZMP controllers) at 0.1 m/s, with or
// without footholds given at the touch-downs of a first run moved by `offset`; returns each
// touch-down point in W per leg (the foot target's xy at the first stance step).
struct Trot {
  std::vector<Vec3f> touchdowns[kLegCount];
  int verdicts[5] = {0, 0, 0, 0, 0};
  bool finite = true;
};

Trot trot(const Trot* given, const Vec3f& offset, float age_s = 0.05f, bool nan = false) {
  const RobotModel& model = bluefoot_default_model();
  WalkController w(model, kMotionBrainDefaults);
  w.start(GaitKind::kTrot);
  WalkInput in{};
  in.command = BodyTwist{0.1f, 0.0f, 0.0f};
  in.gait = GaitKind::kTrot;
  in.height_m = kMotionBrainDefaults.motion_brain.stand_height_m;
  in.q_rad = nullptr;
  Trot r;
  bool was_swing[kLegCount] = {false, false, false, false};
  for (int k = 0; k < 400; ++k) {  // 4 s
    for (int i = 0; i < kLegCount && given != nullptr; ++i) {
      const size_t n = r.touchdowns[i].size();
      in.given[i].valid = n < given->touchdowns[i].size();
      if (in.given[i].valid) {
        in.given[i].p_walk_m = given->touchdowns[i][n] + offset;
        if (nan)
          in.given[i].p_walk_m.x() = kNan;
      }
      in.given[i].age_s = age_s;
    }
    WalkOutput out;
    w.update(in, 0.01f, out);
    for (int i = 0; i < kLegCount; ++i) {
      ++r.verdicts[static_cast<int>(out.verdict[i])];
      const bool swing = w.foothold_state().swing[i];
      if (was_swing[i] && !swing)
        r.touchdowns[i].push_back(out.foot_m[i] + w.foothold_state().origin_m);
      was_swing[i] = swing;
    }
    for (int q = 0; q < kJointCount; ++q)
      r.finite = r.finite && std::isfinite(out.q_rad[q]);
  }
  return r;
}

TEST(GivenFoothold, TrotLandsOnAdoptedFootholdsAndIgnoresRejectedOnes) {
  const Trot base = trot(nullptr, Vec3f::Zero());
  ASSERT_GE(base.touchdowns[0].size(), 4u);
  EXPECT_EQ(base.verdicts[static_cast<int>(FootholdVerdict::kNone)], 400 * kLegCount);
  // 1.5 cm outward-left and 1 cm forward: every swing adopts its given foothold and lands there.
  const Vec3f d(0.01f, 0.015f, 0.0f);
  const Trot moved = trot(&base, d);
  int landed = 0;
  for (int i = 0; i < kLegCount; ++i) {
    ASSERT_EQ(moved.touchdowns[i].size(), base.touchdowns[i].size()) << i;
    for (size_t n = 0; n < moved.touchdowns[i].size(); ++n) {
      const Vec3f e = moved.touchdowns[i][n] - (base.touchdowns[i][n] + d);
      // The given point is where the swing's attractor (eq. 5.8) is pulled to; the foot ends
      // its swing 1.1-2.2 mm short of it (measured: the attractor's lag, the same as on the own
      // foothold).
      EXPECT_LT(std::hypot(e.x(), e.y()), 2.5e-3f) << "leg " << i << " step " << n;
      ++landed;
    }
  }
  EXPECT_EQ(moved.verdicts[static_cast<int>(FootholdVerdict::kAdopted)], landed);
  EXPECT_TRUE(moved.finite);
  // Far (6 cm), stale (0.5 s old) and NaN: counted at every lift-off, the trot is the first one.
  const Trot far = trot(&base, Vec3f(0.0f, 0.06f, 0.0f));
  const Trot stale = trot(&base, d, 0.5f);
  const Trot nan = trot(&base, d, 0.05f, true);
  EXPECT_EQ(far.verdicts[static_cast<int>(FootholdVerdict::kFar)], landed);
  EXPECT_EQ(stale.verdicts[static_cast<int>(FootholdVerdict::kStale)], landed);
  EXPECT_EQ(nan.verdicts[static_cast<int>(FootholdVerdict::kFar)], landed);
  for (const Trot* t : {&far, &stale, &nan}) {
    EXPECT_TRUE(t->finite);
    for (int i = 0; i < kLegCount; ++i) {
      ASSERT_EQ(t->touchdowns[i].size(), base.touchdowns[i].size());
      for (size_t n = 0; n < base.touchdowns[i].size(); ++n)
        EXPECT_EQ(t->touchdowns[i][n], base.touchdowns[i][n]) << i << " " << n;
    }
  }
}

}  // namespace
}  // namespace bluefoot::apps
