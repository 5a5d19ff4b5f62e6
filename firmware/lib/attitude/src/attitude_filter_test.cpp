// The filter on simulated consumer-grade IMU data (imu_signals_test.h): fast start, accuracy
// through rotations, translations and pauses, bias learning, accelerometer gating, magnetometer
// rejection (norm, dip) and the heading-only property, NIS consistency, gaps, repeated and
// backward time stamps, NaN/inf inputs, any magnetometer unit; float32 against double.
#include "bluefoot/attitude/attitude_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bluefoot/attitude/attitude_model.h"
#include "bluefoot/attitude/ekf_core.h"
#include "imu_signals_test.h"

namespace bluefoot::attitude {
namespace {

using testing::ImuErrors;
using testing::ImuSimulator;
using testing::Quatd;
using testing::TruthSample;
using testing::Vec3d;

constexpr double kDeg = M_PI / 180.0;

AttitudeModelT<double> model_d() {
  return attitude_default_model_t<double>(bluefoot_default_model());
}

struct RunStats {
  double tilt_rms_rad = 0;
  double heading_rms_rad = 0;
  double tilt_max_rad = 0;
  double heading_final_rad = 0;
  double accel_nis_mean = 0;
  int accel_nis_n = 0;
  AttitudeCounters counters;
  Vec3d bias = Vec3d::Zero();
};

/// Runs `sim` for `duration` s at `rate_hz` through the filter in scalar T; errors after `skip` s.
template <typename T>
RunStats run(ImuSimulator& sim, double duration, double rate_hz, double skip = 0.0,
             const std::function<void(AttitudeInputT<T>&, int)>& edit = nullptr,
             AttitudeModelT<T> m = attitude_default_model_t<T>(bluefoot_default_model())) {
  AttitudeStateT<T> s;
  RunStats r;
  double tilt2 = 0, head2 = 0, nis = 0;
  int n = 0;
  const int samples = static_cast<int>(duration * rate_hz);
  for (int k = 0; k < samples; ++k) {
    TruthSample truth;
    AttitudeInputT<T> in = testing::cast_input<T>(sim.sample(k / rate_hz, &truth));
    if (edit) {
      edit(in, k);
    }
    attitude_update(m, s, in);
    EXPECT_TRUE(s.P.allFinite());
    if (s.last.accel_used) {
      nis += static_cast<double>(s.last.accel_nis);
      ++r.accel_nis_n;
    }
    if (truth.t_s < skip || !s.initialized) {
      continue;
    }
    const Quatd q = s.q_WB.template cast<double>();
    const double ti = inclination_error<double>(q, truth.q_WB);
    const double he = testing::heading_error(q, truth.q_WB);
    tilt2 += ti * ti;
    head2 += he * he;
    r.tilt_max_rad = std::max(r.tilt_max_rad, ti);
    r.heading_final_rad = he;
    ++n;
  }
  r.tilt_rms_rad = std::sqrt(tilt2 / std::max(n, 1));
  r.heading_rms_rad = std::sqrt(head2 / std::max(n, 1));
  r.accel_nis_mean = nis / std::max(r.accel_nis_n, 1);
  r.counters = s.counters;
  r.bias = s.gyro_bias.template cast<double>();
  return r;
}

/// Slow and fast rotations about every axis with pauses, and a short translation.
void mixed_motion(ImuSimulator& sim) {
  sim.rate_B = [](double t) -> Vec3d {
    if (t < 3.0)
      return Vec3d::Zero();
    if (t < 9.0)
      return Vec3d(0.6 * std::sin(1.3 * t), 0.4 * std::sin(0.9 * t), 0.5);
    if (t < 12.0)
      return Vec3d::Zero();
    if (t < 15.0)
      return Vec3d(3.0 * std::sin(6.0 * t), -2.5 * std::cos(5.0 * t), 4.0 * std::sin(3.0 * t));
    return Vec3d(0.05 * std::sin(t), 0.0, -0.2);
  };
  sim.accel_W = [](double t) -> Vec3d {
    return (t > 18.0 && t < 20.0) ? Vec3d(2.0 * std::sin(8.0 * t), 1.5 * std::cos(7.0 * t), 0.0)
                                  : Vec3d(Vec3d::Zero());
  };
}

TEST(AttitudeFilter, StartsFromTheFirstSample) {
  ImuSimulator sim(model_d(), ImuErrors{}, 1);
  sim.reset_truth(quat_from_euler_zyx<double>(0.3, -0.2, 1.0));
  AttitudeStateT<float> s;
  const AttitudeModel m = attitude_default_model(bluefoot_default_model());
  TruthSample truth;
  ASSERT_TRUE(attitude_update(m, s, testing::cast_input<float>(sim.sample(0.0, &truth))));
  EXPECT_TRUE(s.initialized);
  EXPECT_TRUE(s.yaw_from_mag);
  EXPECT_LT(inclination_error<double>(s.q_WB.cast<double>(), truth.q_WB), 1.0 * kDeg);
  EXPECT_LT(std::fabs(testing::heading_error(s.q_WB.cast<double>(), truth.q_WB)), 3.0 * kDeg);
}

TEST(AttitudeFilter, TracksMixedMotionFloatAndDouble) {
  for (int variant = 0; variant < 2; ++variant) {
    ImuSimulator sim(model_d(), ImuErrors{}, 7);
    mixed_motion(sim);
    const RunStats r = variant == 0 ? run<float>(sim, 30.0, 200.0) : run<double>(sim, 30.0, 200.0);
    EXPECT_LT(r.tilt_rms_rad, 1.0 * kDeg) << variant;
    EXPECT_LT(r.tilt_max_rad, 4.0 * kDeg) << variant;
    EXPECT_LT(r.heading_rms_rad, 2.0 * kDeg) << variant;
    // Nearly every 0.1 s window of the 30 s is fused (300 windows).
    EXPECT_GT(r.counters.accel_used, 250U);
    EXPECT_GT(r.counters.mag_used, 4000U);
  }
}

TEST(AttitudeFilter, LearnsTheGyroBiasAtRestAndKeepsYawWithoutMagnetometer) {
  ImuErrors e;
  e.gyro_bias = Vec3d(0.02, -0.03, 0.025);  // about 1.5 deg/s: a consumer part out of the box
  ImuSimulator sim(model_d(), e, 3);
  sim.rate_B = [](double t) -> Vec3d {
    return (t > 20.0 && t < 24.0) ? Vec3d(0.0, 0.0, 0.8) : Vec3d(Vec3d::Zero());
  };
  const RunStats r =
      run<float>(sim, 60.0, 200.0, 0.0, [](AttitudeInputT<float>& in, int) { in.has_mag = false; });
  EXPECT_LT((r.bias - e.gyro_bias).norm(), 0.002);
  EXPECT_GT(r.counters.rest_updates, 1000U);
  // Without a magnetometer the yaw drifts only by what the remaining bias integrates.
  EXPECT_LT(std::fabs(r.heading_final_rad), 2.0 * kDeg);
  EXPECT_LT(r.tilt_rms_rad, 0.5 * kDeg);
}

TEST(AttitudeFilter, GatesAccelerometerUpdatesDuringStrongAcceleration) {
  ImuSimulator sim(model_d(), ImuErrors{}, 4);
  sim.rate_B = [](double t) { return Vec3d(0.0, 0.3 * std::sin(2.0 * t), 0.0); };
  // 5 s of 0.5 g shakes, vertical and sideways (walking impacts, a bumpy ride): a gravity-only
  // filter would tilt by up to 25 deg.
  sim.accel_W = [](double t) -> Vec3d {
    return (t > 5.0 && t < 10.0) ? Vec3d(4.0 * std::sin(10.0 * t), 0.0, 5.0 * std::sin(13.0 * t))
                                 : Vec3d(Vec3d::Zero());
  };
  const RunStats r = run<float>(sim, 15.0, 200.0);
  // Rejections are counted per window attempt (0.1 s): at least 20 of the shaking's 50.
  EXPECT_GT(r.counters.accel_rejected_norm + r.counters.accel_rejected_nis, 20U);
  EXPECT_LT(r.tilt_max_rad, 3.0 * kDeg);
}

TEST(AttitudeFilter, TrottingImpactsDoNotBiasTheTilt) {
  // A trot's trunk acceleration (what the SIL IMU saw): smooth forward propulsion of +0.4 m/s^2
  // between impacts, and every 0.25 s an impact of two 100 Hz samples that brakes (-4.6 m/s^2)
  // and lifts (+12 m/s^2) the trunk, vertical unloading between; a little pitching with the
  // stride. Each component has zero mean over the samples (speed and height stay bounded).
  // Gating single samples on |f| ~ g keeps the propulsion and drops the impacts: about
  // atan(0.4 / g) = 2.3 deg of pitch; the window means are unbiased.
  ImuSimulator sim(model_d(), ImuErrors{}, 13);
  sim.rate_B = [](double t) { return Vec3d(0.0, 0.05 * std::sin(2.0 * M_PI * 4.0 * t), 0.0); };
  sim.accel_W = [](double t) -> Vec3d {
    // Samples at k/100 s: the impact is samples 0 and 1 of each 25 (the phase is rounded so
    // that no third sample slips in).
    const long k = std::lround(t * 100.0) % 25;
    if (k < 2)
      return Vec3d(-0.4 * 23.0 / 2.0, 0.0, 1.05 * 23.0 / 2.0);
    return Vec3d(0.4, 0.0, -1.05);
  };
  const RunStats r = run<float>(sim, 30.0, 100.0, 5.0);
  EXPECT_LT(r.tilt_rms_rad, 0.3 * kDeg);
  EXPECT_LT(r.tilt_max_rad, 0.6 * kDeg);
}

TEST(AttitudeFilter, MagneticDisturbancesAreRejectedByNormAndDip) {
  ImuSimulator sim(model_d(), ImuErrors{}, 5);
  sim.rate_B = [](double t) { return Vec3d(0.0, 0.0, 0.3 * std::sin(0.5 * t)); };
  // 10-15 s: a steel cabinet adds 60 % of the field sideways (norm and direction change);
  // 20-25 s: a disturbance that keeps the norm but turns the field down by 20 deg (dip).
  sim.field_disturbance_W = [&sim](double t) -> Vec3d {
    if (t > 10.0 && t < 15.0)
      return Vec3d(0.0, 0.6, 0.0);
    if (t > 20.0 && t < 25.0) {
      const Eigen::AngleAxisd turn(20.0 * kDeg, Vec3d::UnitY());
      return Vec3d(turn * sim.field_W - sim.field_W);
    }
    return Vec3d(Vec3d::Zero());
  };
  const RunStats r = run<float>(sim, 30.0, 200.0);
  EXPECT_GT(r.counters.mag_rejected_norm, 500U);
  EXPECT_GT(r.counters.mag_rejected_dip, 500U);
  EXPECT_LT(r.heading_rms_rad, 2.0 * kDeg);
}

TEST(AttitudeFilter, MagnetometerNeverTiltsTheAttitude) {
  const AttitudeModelT<double> m = model_d();
  AttitudeStateT<double> s;
  s.q_WB = quat_from_euler_zyx<double>(0.2, -0.3, 0.4);
  // Strong yaw-tilt correlation in P, as after a turn.
  s.P = Mat6T<double>::Identity() * 1e-3;
  s.P(0, 2) = s.P(2, 0) = 8e-4;
  s.P(1, 2) = s.P(2, 1) = -6e-4;
  const Vec3d up_before = accel_h(s.q_WB);
  // A field 0.3 rad off in heading.
  const Quatd q_true = Quatd(Eigen::AngleAxisd(0.3, Vec3d::UnitZ())) * s.q_WB;
  const Vec3d u = q_true.conjugate() * Vec3d(std::cos(1.1), 0, -std::sin(1.1));
  AttitudeModelT<double> loose = m;
  loose.mag_nis_gate = 1e9;
  loose.mag_heading_std = 0.05;  // a sharp update: it must still not tilt
  double nis = 0;
  ASSERT_EQ(ekf_mag_update(loose, s, u, false, &nis), UpdateResult::kUsed);
  EXPECT_LT((accel_h(s.q_WB) - up_before).norm(), 1e-12);
  EXPECT_GT(std::fabs(testing::heading_error(s.q_WB, quat_from_euler_zyx<double>(0.2, -0.3, 0.4))),
            0.05);
}

TEST(AttitudeFilter, RecoversFromABadStartWithinSeconds) {
  // The first samples come while the body still moves (a robot dropping onto its feet): the
  // start's tilt, and the heading it derives from the field, are far off.
  ImuSimulator sim(model_d(), ImuErrors{}, 12);
  const RunStats r = run<float>(sim, 20.0, 100.0, 6.0, [](AttitudeInputT<float>& in, int k) {
    if (k < 3) {
      in.accel1_mps2 = Vec3T<float>(4.0F, -2.0F, 8.0F);
      in.accel2_mps2 = in.accel1_mps2;
    }
  });
  EXPECT_LT(r.tilt_max_rad, 1.0 * kDeg);
  EXPECT_LT(std::fabs(r.heading_final_rad), 2.0 * kDeg);
}

TEST(AttitudeFilter, NisIsConsistentForAnyWhiteAccelerometerNoise) {
  // White accelerometer noise of two very different levels (the standing robot's 0.02 m/s^2 and
  // 1.4 m/s^2, a walking robot's): the adapted noise of the window means must make the mean NIS
  // of the (2-dof) gravity update lie in its chi-square band for both.
  for (const double noise : {0.02, 1.4}) {
    AttitudeModelT<double> m = model_d();
    m.accel_norm_gate = 100.0;  // the larger noise would often trip the norm gate
    ImuErrors e;
    e.accel_noise_std = noise;
    e.gyro_noise_std = m.gyro_noise_density * std::sqrt(200.0);
    e.gyro_bias = Vec3d::Zero();
    ImuSimulator sim(m, e, 6);
    sim.rate_B = [](double t) { return Vec3d(0.2 * std::sin(t), 0.1, -0.15 * std::cos(0.7 * t)); };
    // 20 s of adaptation (4 time constants), then 100 s of windows.
    AttitudeStateT<double> s;
    double nis = 0;
    int n = 0;
    for (int k = 0; k < 120 * 200; ++k) {
      attitude_update(m, s, sim.sample(k / 200.0, nullptr));
      if (k >= 20 * 200 && s.last.accel_tried) {
        nis += static_cast<double>(s.last.accel_nis);
        ++n;
      }
    }
    ASSERT_GT(n, 900) << noise;
    // Mean of N chi2(2)/N: 2 +- 3 sigma (sigma = 2/sqrt(N) = 0.063), widened for the
    // correlation the filter's state adds between consecutive innovations.
    EXPECT_GT(nis / n, 1.7) << noise;
    EXPECT_LT(nis / n, 2.3) << noise;
  }
}

TEST(AttitudeFilter, SurvivesGapsRepeatedAndBackwardStamps) {
  ImuSimulator sim(model_d(), ImuErrors{}, 8);
  mixed_motion(sim);
  AttitudeStateT<float> s;
  const AttitudeModel m = attitude_default_model(bluefoot_default_model());
  double worst_after = 0;
  for (int k = 0; k < 6000; ++k) {
    const double t = k / 200.0;
    TruthSample truth;
    AttitudeInputT<float> in = testing::cast_input<float>(sim.sample(t, &truth));
    if (k >= 1000 && k < 1080)
      continue;  // a 0.4 s gap while turning
    if (k >= 3000 && k < 3400)
      continue;  // a 2 s gap: re-start
    attitude_update(m, s, in);
    if (k % 50 == 0) {
      attitude_update(m, s, in);  // the same stamp again
    }
    if (k % 97 == 0 && k > 0) {
      AttitudeInputT<float> old = in;
      old.stamp_us -= 20000;
      EXPECT_FALSE(attitude_update(m, s, old));
    }
    if ((k > 1300 && k < 2900) || k > 3700) {
      worst_after =
          std::max(worst_after, inclination_error<double>(s.q_WB.cast<double>(), truth.q_WB));
    }
  }
  EXPECT_GE(s.counters.gaps, 2U);
  EXPECT_EQ(s.counters.reinits, 1U);
  EXPECT_GE(s.counters.repeated_time, 100U);
  EXPECT_GE(s.counters.rejected_time, 50U);
  EXPECT_LT(worst_after, 5.0 * kDeg);
  EXPECT_TRUE(s.q_WB.coeffs().allFinite());
}

TEST(AttitudeFilter, NonFiniteInputsAreRejectedAndCounted) {
  ImuSimulator sim(model_d(), ImuErrors{}, 9);
  const float nan = std::nanf("");
  const float inf = INFINITY;
  const RunStats r =
      run<float>(sim, 10.0, 200.0, 0.0, [nan, inf](AttitudeInputT<float>& in, int k) {
        if (k % 10 == 1)
          in.gyro_radps.y() = nan;
        if (k % 10 == 2)
          in.accel1_mps2.z() = inf;
        if (k % 10 == 3)
          in.accel2_mps2.x() = nan;
        if (k % 10 == 4)
          in.mag.x() = -inf;
      });
  EXPECT_EQ(r.counters.rejected_nonfinite, 200U);
  EXPECT_EQ(r.counters.accel_nonfinite, 400U);
  EXPECT_EQ(r.counters.mag_nonfinite, 200U);
  EXPECT_LT(r.tilt_rms_rad, 1.0 * kDeg);
}

TEST(AttitudeFilter, AnyMagnetometerUnitAndAMisScaledFieldGiveTheSameHeading) {
  RunStats r[2];
  for (int i = 0; i < 2; ++i) {
    ImuErrors e;
    e.mag_scale = i == 0 ? 1.0 : 48.0;  // normalised vs microtesla
    ImuSimulator sim(model_d(), e, 10);
    mixed_motion(sim);
    r[i] = run<float>(sim, 20.0, 200.0);
  }
  EXPECT_NEAR(r[0].heading_rms_rad, r[1].heading_rms_rad, 0.2 * kDeg);
  EXPECT_LT(r[1].heading_rms_rad, 2.0 * kDeg);
}

TEST(AttitudeFilter, FloatFollowsDouble) {
  ImuSimulator a(model_d(), ImuErrors{}, 11), b(model_d(), ImuErrors{}, 11);
  mixed_motion(a);
  mixed_motion(b);
  AttitudeStateT<float> sf;
  AttitudeStateT<double> sd;
  const AttitudeModelT<float> mf = attitude_default_model_t<float>(bluefoot_default_model());
  const AttitudeModelT<double> md = model_d();
  double worst = 0;
  for (int k = 0; k < 4000; ++k) {
    const AttitudeInputT<double> in = a.sample(k / 200.0, nullptr);
    b.sample(k / 200.0, nullptr);
    attitude_update(mf, sf, testing::cast_input<float>(in));
    attitude_update(md, sd, in);
    worst = std::max(worst, inclination_error<double>(sf.q_WB.cast<double>(), sd.q_WB));
  }
  EXPECT_LT(worst, 0.05 * kDeg);
}

}  // namespace
}  // namespace bluefoot::attitude
