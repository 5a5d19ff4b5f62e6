// SIL accuracy of the attitude EKF (issue 9) without the motion brain: the standing scenario
// runs through Simulation; an RM48 board wired with wire_motion_brain() gets the simulator's IMU
// samples (bias, noise, quantisation of the scenario's imu keys) on its hal::Imu, and a
// processor at the IMU rate runs the filter on them exactly as the application will. Asserts
// roll/pitch RMS < 1 deg and yaw drift < 2 deg/min with the magnetometer, nominal and with a 20 %
// larger gyro bias and noise, and the mean NIS of the gravity update within its chi-square band
// (docs/attitude.md: 0.82 before the adapted noise could fall as fast as it rises).
#include <gtest/gtest.h>

#include <cmath>

#include "bluefoot/attitude/attitude_model.h"
#include "bluefoot/attitude/hal_input.h"
#include "firmware/firmware_rig.h"
#include "run/attitude_metrics.h"
#include "run/attitude_monitor.h"
#include "run/simulation.h"

namespace bluefoot::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

Scenario standing(double gyro_scale) {
  Scenario s = load_scenario(std::string(BLUEFOOT_SCENARIO_DIR) + "/stand_flat.yaml");
  s.duration_s = 60.0;
  // A consumer gyro's turn-on bias (about 0.5 deg/s per axis) on top of the scenario's noise.
  s.imu.gyro.bias = Eigen::Vector3d(0.009, -0.007, 0.008) * gyro_scale;
  s.imu.gyro.noise_std *= gyro_scale;
  return s;
}

struct SilResult {
  double rms_rad, drift_radpm, max_tilt_rad, nis_mean;
  int64_t used, samples;
  attitude::AttitudeCounters counters;
};

SilResult run_standing(double gyro_scale) {
  RunOptions opt;
  opt.publish = false;
  Simulation sim(standing(gyro_scale), opt);
  const RobotModel& robot = bluefoot_default_model();
  const int64_t imu_period_us =
      static_cast<int64_t>(std::llround(1e6 / static_cast<double>(robot.rates.rm48_hz)));
  SimProcessor& rm48 = sim.harness().add_processor("rm48", imu_period_us);
  sim.wire_motion_brain(rm48);
  const attitude::AttitudeModel model = attitude::attitude_default_model(robot);
  attitude::AttitudeState state;
  AttitudeMetrics metrics;
  double nis_sum = 0.0;
  int64_t nis_n = 0;
  rm48.step = [&]() {
    hal::ImuSample s;
    if (!rm48.board.imu.read_sample(s)) {
      return;
    }
    attitude::attitude_update(model, state, attitude::attitude_input_from(s));
    if (!state.initialized) {
      return;
    }
    const double t = static_cast<double>(s.stamp_us) * 1e-6;
    const Eigen::Quaterniond truth(sim.world().trunk_pose().linear());
    metrics.add(t, state.q_WB.cast<double>(), truth);
    if (state.last.accel_tried && t > 10.0) {
      nis_sum += static_cast<double>(state.last.accel_nis);
      ++nis_n;
    }
  };
  const int64_t steps = static_cast<int64_t>(60.0 * static_cast<double>(robot.rates.simulator_hz));
  for (int64_t k = 0; k < steps; ++k) {
    sim.tick();
  }
  return {metrics.attitude_rms_error_rad(),
          metrics.yaw_drift_radpm(),
          metrics.max_tilt_error_rad(),
          nis_n > 0 ? nis_sum / static_cast<double>(nis_n) : std::nan(""),
          nis_n,
          metrics.samples(),
          state.counters};
}

void expect_accurate(const SilResult& r) {
  EXPECT_GT(r.samples, 5000);
  EXPECT_LT(r.rms_rad, 1.0 * kDeg);
  EXPECT_LT(std::fabs(r.drift_radpm), 2.0 * kDeg);
  EXPECT_GT(r.counters.mag_used, 4000U);
  EXPECT_EQ(r.counters.rejected_nonfinite, 0U);
  // Mean NIS of the ~600 gravity updates: chi2(2)/N is 2 +- 0.08 (1 sigma) for independent
  // windows; the band is the trotting test's (consecutive innovations are correlated).
  EXPECT_GT(r.nis_mean, 1.7);
  EXPECT_LT(r.nis_mean, 2.3);
  std::printf(
      "attitude SIL: rms %.3f deg, max %.3f deg, yaw drift %.3f deg/min, NIS %.2f, "
      "accel used %u rejected %u/%u, mag used %u\n",
      r.rms_rad / kDeg, r.max_tilt_rad / kDeg, r.drift_radpm / kDeg, r.nis_mean,
      r.counters.accel_used, r.counters.accel_rejected_norm, r.counters.accel_rejected_nis,
      r.counters.mag_used);
}

TEST(AttitudeSil, StandingNominalImu) {
  expect_accurate(run_standing(1.0));
}

TEST(AttitudeSil, StandingWithTwentyPercentMoreGyroBiasAndNoise) {
  expect_accurate(run_standing(1.2));
}

/// The default run (trot_flat: the motion brain sits, stands up and trots at 0.1 m/s) for
/// `duration_s`, its EKF read as an ODROID reads it (AttitudeMonitor), the NIS of the gravity
/// updates from the application's filter state while it trots.
SilResult run_trotting(double gyro_scale, double duration_s) {
  Scenario sc = load_scenario(std::string(BLUEFOOT_SCENARIO_DIR) + "/trot_flat.yaml");
  sc.duration_s = duration_s;
  sc.imu.gyro.bias = Eigen::Vector3d(0.009, -0.007, 0.008) * gyro_scale;
  sc.imu.gyro.noise_std *= gyro_scale;
  RunOptions opt;
  opt.publish = false;
  Simulation sim(sc, opt);
  AttitudeMonitor monitor(sim);
  FirmwareRig* rig = sim.firmware();
  EXPECT_NE(rig, nullptr);
  double nis_sum = 0.0;
  int64_t nis_n = 0;
  uint32_t last_samples = 0;
  sim.harness().add_post_step([&](int64_t t_us) {
    const attitude::AttitudeState& a = rig->app().attitude_state();
    if (a.counters.samples != last_samples) {
      last_samples = a.counters.samples;
      if (a.last.accel_tried && rig->app().state() == apps::MotionState::kWalk &&
          static_cast<double>(t_us) * 1e-6 > 10.0) {
        nis_sum += static_cast<double>(a.last.accel_nis);
        ++nis_n;
      }
    }
  });
  const RobotModel& robot = bluefoot_default_model();
  const int64_t steps =
      static_cast<int64_t>(duration_s * static_cast<double>(robot.rates.simulator_hz));
  for (int64_t k = 0; k < steps; ++k) {
    sim.tick();
  }
  EXPECT_EQ(rig->app().state(), apps::MotionState::kWalk);
  const AttitudeMetrics& m = monitor.metrics();
  return {m.attitude_rms_error_rad(),
          m.yaw_drift_radpm(),
          m.max_tilt_error_rad(),
          nis_n > 0 ? nis_sum / static_cast<double>(nis_n) : std::nan(""),
          nis_n,
          m.samples(),
          rig->app().attitude_state().counters};
}

void expect_trotting_accurate(const SilResult& r) {
  EXPECT_GT(r.samples, 2000);
  EXPECT_LT(r.rms_rad, 1.0 * kDeg);
  EXPECT_LT(std::fabs(r.drift_radpm), 2.0 * kDeg);
  EXPECT_GT(r.counters.mag_used, 2000U);
  // NIS of the gravity updates while trotting: mean of N chi2(2)/N, 2 +- 3 sigma (sigma =
  // 2/sqrt(N), about 0.1 for the ~400 windows of the walk after 10 s), widened as in the
  // library test for the correlation between consecutive innovations.
  EXPECT_GT(r.used, 300);
  EXPECT_GT(r.nis_mean, 1.7);
  EXPECT_LT(r.nis_mean, 2.3);
  std::printf(
      "attitude SIL trot: rms %.3f deg, max %.3f deg, yaw drift %.3f deg/min, NIS %.2f (%lld), "
      "accel used %u rejected %u/%u dropped %u, mag used %u\n",
      r.rms_rad / kDeg, r.max_tilt_rad / kDeg, r.drift_radpm / kDeg, r.nis_mean,
      static_cast<long long>(r.used), r.counters.accel_used, r.counters.accel_rejected_norm,
      r.counters.accel_rejected_nis, r.counters.accel_dropped, r.counters.mag_used);
}

// Issue 9: trotting, roll+pitch RMS < 1 deg and yaw drift < 2 deg/min with the magnetometer
// (60 s: over 25 s the slope is dominated by the heading transient of the walk's start, where
// the tilt error times tan(dip) moves the magnetometer heading).
// This is the run in which the old per-sample gating drifted the pitch to -0.05 rad (and -0.18
// in a colleague's run) while the truth stayed under 0.01.
TEST(AttitudeSil, TrottingNominalImu) {
  expect_trotting_accurate(run_trotting(1.0, 60.0));
}

TEST(AttitudeSil, TrottingWithTwentyPercentMoreGyroBiasAndNoise) {
  expect_trotting_accurate(run_trotting(1.2, 60.0));
}

TEST(AttitudeMetricsTest, RmsAndDriftOfKnownErrors) {
  AttitudeMetrics m(2.0);
  for (int k = 0; k <= 600; ++k) {
    const double t = 0.1 * k;
    // Roll off by 0.01 rad, pitch by -0.02 rad; yaw error grows 0.03 rad/min through +-pi.
    m.add_rpy(t, Eigen::Vector3d(0.01, -0.02, std::remainder(3.1 + 0.03 * t / 60.0, 2 * M_PI)),
              Eigen::Vector3d(0.0, 0.0, 0.0));
  }
  EXPECT_EQ(m.samples(), 581);
  EXPECT_NEAR(m.attitude_rms_error_rad(), std::sqrt(0.0001 + 0.0004), 1e-9);
  EXPECT_NEAR(m.yaw_drift_radpm(), 0.03, 1e-6);
}

}  // namespace
}  // namespace bluefoot::sim
