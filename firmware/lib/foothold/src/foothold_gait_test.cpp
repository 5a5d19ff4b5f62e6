// The foothold controller driven by the CPG: centred strokes, every target reachable by the IK
// over whole gaits, continuity across re-centring, float32 against double.
#include <gtest/gtest.h>

#include <cmath>

#include "bluefoot/cpg/cpg.h"
#include "bluefoot/cpg/cpg_model.h"
#include "bluefoot/foothold/foothold.h"
#include "bluefoot/foothold/foothold_model.h"
#include "bluefoot/kinematics/kinematics.h"

namespace bluefoot {
namespace foothold {
namespace {

// Trunk height above the foot-centre plane in the standing pose: a3 + a4 = 0.13 m.
float trunk_height() {
  const RobotModel& r = bluefoot_default_model();
  return r.standing_height_m - r.foot.radius_m;
}

template <typename T>
struct Gaiter {
  cpg::CpgModelT<T> cm;
  FootholdModelT<T> fm;
  cpg::CpgStateT<T> cs;
  FootholdStateT<T> fs;
  cpg::CpgOutputT<T> co;
  FootholdOutputT<T> fo;
  Gaiter() {
    cm = cpg::cpg_model_cast<T>(cpg::cpg_default_model(bluefoot_default_model()));
    fm = foothold_model_cast<T>(foothold_default_model(bluefoot_default_model()));
  }
  void start(cpg::Gait g) {
    cpg::cpg_reset(cm, cs, g, T(0.3));
    foothold_reset(fm, fs);
  }
  void step(cpg::Gait g, T vx, T vy, T w) {
    cpg::CpgInputT<T> ci;
    ci.gait = g;
    ci.speed_mps = std::sqrt(vx * vx + vy * vy);
    ci.turn_rate_radps = w;
    cpg::cpg_update(cm, cs, ci, T(0.01), co);
    FootholdInputT<T> fi;
    fi.velocity_mps[0] = vx;
    fi.velocity_mps[1] = vy;
    fi.turn_rate_radps = w;
    foothold_schedule_from_cpg(co, fi);
    foothold_update(fm, fs, fi, T(0.01), fo);
  }
  // Feet in the body frame of the virtual body at trunk height h.
  void feet_body(T h, Vec3T<T> out[kLegs]) const {
    const T zero[2] = {T(0), T(0)};
    foothold_feet_in_body(foothold_trunk_pose(fs, zero, h, T(0), T(0)), fo.foot_m, out);
  }
};

TEST(FootholdGait, StanceStrokesAreCentredOnTheNominalFeet) {
  // stride_lead = 1 puts each touch-down half a stance stroke ahead of the nominal foot, so the
  // feet average (over whole cycles) to the nominal feet: the support polygon stays centred.
  for (cpg::Gait g : {cpg::Gait::kTrot, cpg::Gait::kWalk}) {
    Gaiter<float> w;
    w.start(g);
    Vec3f sum[kLegs] = {Vec3f::Zero(), Vec3f::Zero(), Vec3f::Zero(), Vec3f::Zero()};
    int n = 0;
    const float v = g == cpg::Gait::kTrot ? 0.12f : 0.05f;
    for (int k = 0; k < 3000; ++k) {
      w.step(g, v, 0.0f, 0.0f);
      // 10 s to 20 s at 1.2 / 0.85 Hz: whole cycles within 1 %.
      if (k >= 1000 && k < 2000) {
        Vec3f b[kLegs];
        w.feet_body(0.13f, b);
        for (int i = 0; i < kLegs; ++i) {
          sum[i] += b[i];
        }
        ++n;
      }
    }
    for (int i = 0; i < kLegs; ++i) {
      const Vec3f mean = sum[i] / static_cast<float>(n);
      // 6 mm: the attractor's lag (2 v / omega_n = 8 mm at 0.12 m/s) shifts the swing part of
      // the cycle back; the stance part is centred to < 1 mm.
      EXPECT_NEAR(mean(0), w.fm.nominal_foot_m[i](0), 6e-3f) << "gait " << int(g) << " leg " << i;
      EXPECT_NEAR(mean(1), w.fm.nominal_foot_m[i](1), 1e-3f) << "gait " << int(g) << " leg " << i;
    }
  }
}

struct Case {
  cpg::Gait gait;
  float vx, vy, w;
};

TEST(FootholdGait, EveryTargetIsReachable) {
  // The IK reaches every foot target exactly (status kIkOk: inside the annulus and the joint
  // limits) over 30 s of each gait the issue asks for, at the standing trunk height.
  const RobotModel& robot = bluefoot_default_model();
  const Case cases[] = {
      {cpg::Gait::kTrot, 0.06f, 0.0f, 0.0f}, {cpg::Gait::kTrot, 0.15f, 0.0f, 0.0f},
      {cpg::Gait::kTrot, 0.0f, 0.0f, 0.3f},  {cpg::Gait::kTrot, 0.1f, 0.0f, 0.3f},
      {cpg::Gait::kTrot, 0.0f, 0.08f, 0.0f}, {cpg::Gait::kWalk, 0.04f, 0.0f, 0.0f},
      {cpg::Gait::kWalk, 0.0f, 0.0f, 0.3f}};
  const float gamma = robot.gait.ankle_gamma_rad;
  for (const Case& c : cases) {
    Gaiter<float> w;
    w.start(c.gait);
    int bad = 0;
    for (int k = 0; k < 3000; ++k) {
      w.step(c.gait, c.vx, c.vy, c.w);
      const float zero[2] = {0.0f, 0.0f};
      const TrunkPose trunk = foothold_trunk_pose(w.fs, zero, trunk_height(), 0.0f, 0.0f);
      for (int i = 0; i < kLegs; ++i) {
        const IkResult r = leg_ik_world<float>(robot, i, trunk, w.fo.foot_m[i], gamma);
        bad += r.status != kIkOk ? 1 : 0;
      }
    }
    EXPECT_EQ(bad, 0) << "gait " << int(c.gait) << " v " << c.vx << "," << c.vy << " w " << c.w;
  }
}

TEST(FootholdGait, RecentringIsInvisibleInTheBodyFrame) {
  // The table's model (guide point on) against the same run never re-centred: the body-frame
  // feet agree within float32 rounding of ~6 m of travel.
  Gaiter<float> w, never;
  never.fm.recenter_distance_m = 1e6f;
  w.start(cpg::Gait::kTrot);
  never.start(cpg::Gait::kTrot);
  float apart = 0.0f;
  for (int k = 0; k < 2000; ++k) {
    w.step(cpg::Gait::kTrot, 0.3f, 0.0f, 0.1f);
    never.step(cpg::Gait::kTrot, 0.3f, 0.0f, 0.1f);
    Vec3f a[kLegs], b[kLegs];
    w.feet_body(0.13f, a);
    never.feet_body(0.13f, b);
    for (int i = 0; i < kLegs; ++i) {
      apart = std::max(apart, (a[i] - b[i]).norm());
    }
  }
  EXPECT_LT(apart, 1e-3f);
}

TEST(FootholdGait, RecentringMakesNoJump) {
  // eq. 5.8 as printed (attracted to the foothold from lift-off, omega_n = 30 rad/s), whose
  // fastest foot motion the bound below is derived from.
  Gaiter<float> w;
  w.fm.guide_fraction = 0.0f;
  w.fm.attraction_per_s2 = 900.0f;
  w.fm.damping_per_s = 60.0f;
  w.start(cpg::Gait::kTrot);
  Vec3f prev[kLegs];
  float worst = 0.0f;
  for (int k = 0; k < 2000; ++k) {
    w.step(cpg::Gait::kTrot, 0.3f, 0.0f, 0.1f);
    Vec3f b[kLegs];
    w.feet_body(0.13f, b);
    for (int i = 0; i < kLegs && k > 0; ++i) {
      worst = std::max(worst, (b[i] - prev[i]).norm());
    }
    for (int i = 0; i < kLegs; ++i) {
      prev[i] = b[i];
    }
    EXPECT_LE(w.fs.body_m.norm(), w.fm.recenter_distance_m);
  }
  EXPECT_GT(w.fs.origin_m.norm(), 3.0f);  // 20 s at 0.3 m/s, on a wide circle: ~6 m of arc
  // Fastest foot motion in the body frame at 0.3 m/s with a 2 Hz stride: a swing covers
  // ~0.1 m in 0.25 s; no step of 10 ms moves a foot by more than 1 cm (no re-centring jump).
  EXPECT_LT(worst, 0.01f);
}

TEST(FootholdGait, StopSteppingLandsEveryFootSmoothly) {
  // Trot at 0.1 m/s, then zero speed and stop_stepping at an arbitrary instant: the feet in the
  // air finish their swing (no jump), none lifts again, and within one cycle all are down.
  for (int stop_at : {1003, 1047, 1071}) {
    Gaiter<float> w;
    w.start(cpg::Gait::kTrot);
    float prev_z[kLegs] = {0, 0, 0, 0};
    float worst_dz = 0.0f;
    int all_down_at = -1, lift_offs = 0;
    bool was_swing[kLegs] = {false, false, false, false};
    for (int k = 0; k < 1300; ++k) {
      const bool stop = k >= stop_at;
      cpg::CpgInputT<float> ci;
      ci.speed_mps = stop ? 0.0f : 0.1f;
      cpg::cpg_update(w.cm, w.cs, ci, 0.01f, w.co);
      FootholdInput fi;
      fi.velocity_mps[0] = ci.speed_mps;
      foothold_schedule_from_cpg(w.co, fi);
      fi.stop_stepping = stop;
      foothold_update(w.fm, w.fs, fi, 0.01f, w.fo);
      for (int i = 0; i < kLegs; ++i) {
        if (k > 0) {
          worst_dz = std::max(worst_dz, std::fabs(w.fo.foot_m[i](2) - prev_z[i]));
        }
        prev_z[i] = w.fo.foot_m[i](2);
        lift_offs += (stop && w.fs.swing[i] && !was_swing[i]) ? 1 : 0;
        was_swing[i] = w.fs.swing[i];
      }
      if (stop && all_down_at < 0 && foothold_all_down(w.fs)) {
        all_down_at = k;
      }
    }
    EXPECT_EQ(lift_offs, 0) << stop_at;
    ASSERT_GE(all_down_at, 0) << stop_at;
    EXPECT_LE(all_down_at - stop_at, 100) << stop_at;  // within one cycle (0.6 Hz at rest)
    // 10 ms steps of a 33 mm step at 1.1-0.6 Hz: the vertical motion per step stays < 4 mm.
    EXPECT_LT(worst_dz, 0.004f) << stop_at;
    for (int i = 0; i < kLegs; ++i) {
      EXPECT_NEAR(w.fo.foot_m[i](2), 0.0f, 1e-6f);
    }
  }
}

TEST(FootholdGait, FloatMatchesDouble) {
  Gaiter<float> f;
  Gaiter<double> d;
  f.start(cpg::Gait::kWalk);
  d.start(cpg::Gait::kWalk);
  double worst = 0.0;
  for (int k = 0; k < 1500; ++k) {
    f.step(cpg::Gait::kWalk, 0.05f, 0.01f, 0.1f);
    d.step(cpg::Gait::kWalk, 0.05, 0.01, 0.1);
    for (int i = 0; i < kLegs; ++i) {
      worst = std::max(worst, (f.fo.foot_m[i].cast<double>() - d.fo.foot_m[i]).norm());
    }
  }
  // float32 rounding of positions ~0.5 m from the origin (6e-8 m) over 1500 steps, and the CPG's
  // phases agreeing to 1e-6 cycles: 1e-5 m.
  EXPECT_LT(worst, 1e-5);
}

}  // namespace
}  // namespace foothold
}  // namespace bluefoot
