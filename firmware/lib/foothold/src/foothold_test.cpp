// The foothold controller on its own (eq. 5.7-5.9): the virtual robot against the closed-form
// arc, stance feet fixed, the swing attractor, step height, unexpected touch-downs, external
// footholds, the disturbance side step, slopes and bad inputs.
#include "bluefoot/foothold/foothold.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bluefoot/foothold/foothold_model.h"

namespace bluefoot {
namespace foothold {
namespace {

// Eq. 5.8-5.9 as printed, with the values the expectations below are derived from (omega_n =
// 30 rad/s, a side step of 30 (m/s^2)/(rad/s), 1.8 cm + 0.15 s x speed steps). The table's
// defaults (guide point, no side step, 3 cm steps: docs/gait.md) are what SIL tuned; the
// gait-level tests (foothold_gait_test.cpp) run those.
const FootholdModel& model() {
  static const FootholdModel m = [] {
    FootholdModel r = foothold_default_model(bluefoot_default_model());
    r.attraction_per_s2 = 900.0f;
    r.damping_per_s = 60.0f;
    r.guide_fraction = 0.0f;
    r.disturbance_gain = 30.0f;
    r.step_height_min_m = 0.018f;
    r.step_height_per_speed_s = 0.15f;
    return r;
  }();
  return m;
}

TEST(Foothold, VirtualRobotFollowsTheArc) {
  // eq. 5.7 at v = 0.1 m/s forward, omega = 0.2 rad/s: a circle of radius v / omega. Double and
  // float against the closed form; double within 1e-6 m (the midpoint heading replaces each
  // arc by its chord: 1.2e-7 m after 10 s, measured), float within 2e-5 m (float32 over 1000
  // steps).
  FootholdModelT<double> md = foothold_model_cast<double>(model());
  md.recenter_distance_m = 100.0;
  FootholdModel mf = model();
  mf.recenter_distance_m = 100.0f;
  FootholdStateT<double> sd;
  FootholdState sf;
  foothold_reset(md, sd);
  foothold_reset(mf, sf);
  FootholdInputT<double> id;
  FootholdInput in;
  id.velocity_mps[0] = 0.1;
  in.velocity_mps[0] = 0.1f;
  id.turn_rate_radps = 0.2;
  in.turn_rate_radps = 0.2f;
  FootholdOutputT<double> od;
  FootholdOutput of;
  for (int k = 0; k < 1000; ++k) {
    foothold_update(md, sd, id, 0.01, od);
    foothold_update(mf, sf, in, 0.01f, of);
  }
  const double t = 10.0, r = 0.1 / 0.2;
  EXPECT_NEAR(sd.body_m(0), r * std::sin(0.2 * t), 1e-6);
  EXPECT_NEAR(sd.body_m(1), r * (1.0 - std::cos(0.2 * t)), 1e-6);
  EXPECT_NEAR(sd.yaw_rad, 0.2 * t, 1e-9);
  EXPECT_NEAR(sf.body_m(0), r * std::sin(0.2 * t), 2e-5);
  EXPECT_NEAR(sf.body_m(1), r * (1.0 - std::cos(0.2 * t)), 2e-5);
}

TEST(Foothold, StanceFeetStayPutWhileTheBodyMoves) {
  FootholdState s;
  foothold_reset(model(), s);
  FootholdInput in;
  in.velocity_mps[0] = 0.1f;
  FootholdOutput o;
  foothold_update(model(), s, in, 0.01f, o);
  const Vec3f before = o.foot_m[1];
  for (int k = 0; k < 50; ++k) {
    foothold_update(model(), s, in, 0.01f, o);
  }
  EXPECT_EQ(o.foot_m[1], before);
  EXPECT_NEAR(o.body_m(0), 0.051f, 1e-6f);  // 51 steps of 1 mm
}

// Swings leg 0 once: lift-off now, `swing_s` of swing with the CPG's lift and progress shapes.
void swing_once(FootholdState& s, FootholdInput in, float swing_s, FootholdOutput& o,
                float* peak_height, int contact_at_step = -1) {
  const int n = static_cast<int>(swing_s / 0.01f);
  *peak_height = 0.0f;
  for (int k = 0; k < n; ++k) {
    const float a = 3.14159265f * static_cast<float>(k + 1) / static_cast<float>(n);
    in.swing[0] = k + 1 < n;
    in.lift[0] = in.swing[0] ? std::sin(a) : 0.0f;
    in.swing_progress[0] = in.swing[0] ? 0.5f * (1.0f - std::cos(a)) : 0.0f;
    in.contacts_valid = true;
    in.contact[0] = contact_at_step >= 0 && k >= contact_at_step;
    foothold_update(model(), s, in, 0.01f, o);
    *peak_height = std::max(*peak_height, o.foot_m[0](2));
  }
}

TEST(Foothold, SwingFootLandsOnItsVirtualFoothold) {
  FootholdState s;
  foothold_reset(model(), s);
  FootholdInput in;
  in.velocity_mps[0] = 0.1f;
  in.stance_time_s = 0.5f;
  FootholdOutput o;
  float peak = 0.0f;
  swing_once(s, in, 0.5f, o, &peak);
  // The target leads the virtual foot by stride_lead x v T_stance / 2 = 25 mm. A critically
  // damped attractor (omega_n = 30 rad/s) tracking a target moving at v lags by 2 v / omega_n
  // = 6.7 mm; 8 mm allows for the finite swing.
  const Vec3f ahead = o.body_m + Vec3f(0.025f, 0.0f, 0.0f) + model().nominal_foot_m[0];
  EXPECT_NEAR(o.foot_m[0](0), ahead(0), 8e-3f);
  EXPECT_NEAR(o.foot_m[0](1), ahead(1), 1e-4f);
  EXPECT_NEAR(o.foot_m[0](2), 0.0f, 1e-6f);  // on the ground at touch-down
  // Step height at 0.1 m/s: h_min + a_h v = 0.018 + 0.015 = 0.033 m (the lift profile's peak
  // is sampled at 100 Hz: 0.2 % low at most).
  EXPECT_NEAR(peak, foothold_step_height_m(model(), 0.1f, 0.0f), 1e-4f);
  EXPECT_NEAR(foothold_step_height_m(model(), 0.1f, 0.0f), 0.033f, 1e-6f);
}

TEST(Foothold, StepHeightScalesWithSpeedAndIsBounded) {
  const FootholdModel& m = model();
  EXPECT_FLOAT_EQ(foothold_step_height_m(m, 0.0f, 0.0f), m.step_height_min_m);
  EXPECT_GT(foothold_step_height_m(m, 0.0f, 0.3f), m.step_height_min_m);  // turning on the spot
  EXPECT_GT(foothold_step_height_m(m, 0.15f, 0.0f), foothold_step_height_m(m, 0.06f, 0.0f));
  EXPECT_FLOAT_EQ(foothold_step_height_m(m, 10.0f, 0.0f), m.step_height_max_m);
}

TEST(Foothold, UnexpectedTouchdownHoldsTheFootAndResetsItsFoothold) {
  FootholdState s;
  foothold_reset(model(), s);
  FootholdInput in;
  in.velocity_mps[0] = 0.1f;
  FootholdOutput o;
  float peak = 0.0f;
  // Contact from step 35 of 50 (progress ~0.8): an obstacle under the descending foot.
  (void)s;
  (void)o;
  FootholdState s2;
  foothold_reset(model(), s2);
  FootholdOutput o2;
  swing_once(s2, in, 0.5f, o2, &peak, 35);
  EXPECT_EQ(s2.early_touchdowns, 1u);
  // After the contact the foot did not move: compare with a run stopped at the contact.
  FootholdState s3;
  foothold_reset(model(), s3);
  FootholdOutput o3;
  FootholdInput in3 = in;
  const int n = 50;
  for (int k = 0; k <= 35; ++k) {
    const float a = 3.14159265f * static_cast<float>(k + 1) / static_cast<float>(n);
    in3.swing[0] = true;
    in3.lift[0] = std::sin(a);
    in3.swing_progress[0] = 0.5f * (1.0f - std::cos(a));
    in3.contacts_valid = true;
    in3.contact[0] = k >= 35;
    foothold_update(model(), s3, in3, 0.01f, o3);
  }
  EXPECT_EQ(s3.early_touchdowns, 1u);
  EXPECT_EQ(o3.foot_m[0], o2.foot_m[0]);
  EXPECT_GT(o2.foot_m[0](2), 0.005f);                 // it stands on the obstacle, above the plane
  EXPECT_EQ(o3.virtual_foothold_m[0], o3.foot_m[0]);  // the foothold is the contact now
  // The next swing starts from the obstacle's height and lands on the plane again.
  swing_once(s2, in, 0.5f, o2, &peak);
  EXPECT_NEAR(o2.foot_m[0](2), 0.0f, 1e-6f);
  EXPECT_EQ(s2.early_touchdowns, 1u);
}

TEST(Foothold, ContactEarlyInTheSwingIsNotATouchdown) {
  FootholdState s;
  foothold_reset(model(), s);
  FootholdInput in;
  FootholdOutput o;
  // Contact during the first 10 steps only (progress < 0.1): the foot still leaving the ground.
  FootholdInput in2 = in;
  const int n = 50;
  for (int k = 0; k < n; ++k) {
    const float a = 3.14159265f * static_cast<float>(k + 1) / static_cast<float>(n);
    in2.swing[0] = k + 1 < n;
    in2.lift[0] = in2.swing[0] ? std::sin(a) : 0.0f;
    in2.swing_progress[0] = in2.swing[0] ? 0.5f * (1.0f - std::cos(a)) : 0.0f;
    in2.contacts_valid = true;
    in2.contact[0] = k < 10;
    foothold_update(model(), s, in2, 0.01f, o);
  }
  EXPECT_EQ(s.early_touchdowns, 0u);
}

TEST(Foothold, ExternalFootholdIsAdopted) {
  FootholdState s;
  foothold_reset(model(), s);
  FootholdInput in;
  in.external_valid[0] = true;
  in.external_foothold_m[0] = model().nominal_foot_m[0] + Vec3f(0.03f, -0.02f, 0.0f);
  FootholdOutput o;
  float peak;
  swing_once(s, in, 0.5f, o, &peak);
  // A fixed target: the critically damped attractor settles to within 1 mm in 0.5 s.
  EXPECT_NEAR(o.foot_m[0](0), in.external_foothold_m[0](0), 1e-3f);
  EXPECT_NEAR(o.foot_m[0](1), in.external_foothold_m[0](1), 1e-3f);
  // A non-finite external foothold is refused (counted) and the virtual one used.
  in.external_foothold_m[0](0) = std::numeric_limits<float>::quiet_NaN();
  swing_once(s, in, 0.5f, o, &peak);
  EXPECT_GT(s.rejected_inputs, 0u);
  EXPECT_NEAR(o.foot_m[0](0), model().nominal_foot_m[0](0), 1e-3f);
}

TEST(Foothold, DisturbanceMakesASideStep) {
  FootholdState a, b;
  foothold_reset(model(), a);
  foothold_reset(model(), b);
  FootholdInput calm, pushed;
  pushed.disturbance_xy_radps[1] = -0.5f;  // tipping to the right (-y)
  FootholdOutput oa, ob;
  float peak;
  swing_once(a, calm, 0.5f, oa, &peak);
  swing_once(b, pushed, 0.5f, ob, &peak);
  // Equilibrium offset a_eps eps / k_c = 30 * 0.5 / 900 = 16.7 mm toward -y.
  EXPECT_NEAR(ob.foot_m[0](1) - oa.foot_m[0](1), -0.0167f, 2e-3f);
  EXPECT_NEAR(ob.foot_m[0](0), oa.foot_m[0](0), 1e-4f);
}

TEST(Foothold, FeetStayOnASlopedPlane) {
  // Ground tilted 10 deg, rising toward +x: h = (-sin 10, 0, cos 10).
  const float a = 10.0f * 3.14159265f / 180.0f;
  FootholdState s;
  foothold_reset(model(), s);
  FootholdInput in;
  in.ground_normal = Vec3f(-std::sin(a), 0.0f, std::cos(a));
  in.velocity_mps[0] = 0.1f;
  FootholdOutput o;
  float peak;
  for (int c = 0; c < 4; ++c) {
    swing_once(s, in, 0.5f, o, &peak);
  }
  // The body climbs: 2 s at 0.1 m/s horizontally rises 0.2 tan 10 deg.
  EXPECT_NEAR(o.body_m(2), 0.2f * std::tan(a), 1e-4f);
  // The swung foot landed on the plane through the virtual body.
  EXPECT_NEAR(in.ground_normal.dot(o.foot_m[0] - o.body_m), 0.0f, 1e-5f);
}

TEST(Foothold, BadInputsAreCountedNeverNaN) {
  FootholdState s;
  foothold_reset(model(), s);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  FootholdInput in;
  in.velocity_mps[0] = nan;
  in.turn_rate_radps = std::numeric_limits<float>::infinity();
  in.lift[0] = nan;
  in.swing[0] = true;
  in.ground_normal = Vec3f(nan, 0.0f, 1.0f);
  FootholdOutput o;
  for (int k = 0; k < 20; ++k) {
    foothold_update(model(), s, in, 0.01f, o);
  }
  EXPECT_EQ(s.rejected_inputs, 20u * 4u);
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_TRUE(std::isfinite(o.foot_m[i](0)) && std::isfinite(o.foot_m[i](1)) &&
                std::isfinite(o.foot_m[i](2)));
  }
  const FootholdState before = s;
  foothold_update(model(), s, in, nan, o);
  foothold_update(model(), s, in, -1.0f, o);
  EXPECT_EQ(s.body_m, before.body_m);
  EXPECT_EQ(s.foot_m[0], before.foot_m[0]);
  // Speeds beyond the model's bounds are clamped.
  in = FootholdInput();
  in.velocity_mps[0] = 5.0f;
  foothold_reset(model(), s);
  foothold_update(model(), s, in, 0.01f, o);
  EXPECT_NEAR(o.body_m(0), model().max_speed_mps * 0.01f, 1e-7f);
}

TEST(Foothold, FeetInBodyFrame) {
  TrunkPose trunk;
  trunk.position_m = Vec3f(0.1f, -0.2f, 0.13f);
  trunk.rpy_rad = Vec3f(0.05f, -0.1f, 0.7f);
  Vec3f w[kLegs], b[kLegs];
  for (int i = 0; i < kLegs; ++i) {
    w[i] = Vec3f(0.2f * static_cast<float>(i), 0.1f, -0.01f);
  }
  foothold_feet_in_body(trunk, w, b);
  const Pose h = trunk_transform<float>(trunk);
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_LT((h.apply(b[i]) - w[i]).norm(), 1e-6f);
  }
}

}  // namespace
}  // namespace foothold
}  // namespace bluefoot
