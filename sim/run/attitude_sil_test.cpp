// SIL accuracy of the attitude EKF (issue 9) without the motion brain: the standing scenario
// runs through Simulation; an RM48 board wired with wire_motion_brain() gets the simulator's IMU
// samples (bias, noise, quantisation of the scenario's imu keys) on its hal::Imu, and a
// processor at the IMU rate runs the filter on them exactly as the application will. Asserts
// roll/pitch RMS < 1 deg and yaw drift < 2 deg/min with the magnetometer, nominal and with a 20 %
// larger gyro bias and noise. The NIS of the gravity update is printed (docs/attitude.md: it
// lies far below its chi-square band here, by design of the dynamic-acceleration noise).
#include <gtest/gtest.h>

#include <cmath>

#include "bluefoot/attitude/attitude_model.h"
#include "bluefoot/attitude/hal_input.h"
#include "run/attitude_metrics.h"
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
    if (state.last.accel_used && t > 2.0) {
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
