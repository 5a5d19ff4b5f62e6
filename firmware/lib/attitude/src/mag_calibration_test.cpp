// The ellipsoid fit recovers a hard-iron offset and per-axis gains from readings in all
// directions, in any unit, and refuses readings that only turn about one axis.
#include "bluefoot/attitude/mag_calibration.h"

#include <gtest/gtest.h>

#include <random>

namespace bluefoot::attitude {
namespace {

using V = Vec3T<double>;

TEST(MagCalibration, RecoversOffsetAndGainsInMicrotesla) {
  const V offset(12.0, -30.0, 7.5);  // uT
  const V axes(48.0, 52.0, 45.0);    // uT: semi-axes (soft iron, axis-aligned)
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  MagFitT<double> fit;
  std::vector<V> readings;
  for (int k = 0; k < 2000; ++k) {
    V d(n(rng), n(rng), n(rng));
    d.normalize();
    const V m = offset + axes.cwiseProduct(d) + 0.3 * V(n(rng), n(rng), n(rng));
    readings.push_back(m);
    mag_fit_add(fit, m);
  }
  MagCalibrationT<double> cal;
  ASSERT_TRUE(mag_fit_solve(fit, &cal));
  EXPECT_LT((cal.offset - offset).norm(), 0.2);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(cal.gain[i] * axes[i], 1.0, 0.01);
  }
  MagSpreadT<double> s;
  for (const V& m : readings) {
    mag_spread_add(s, cal, m);
  }
  mag_spread_finish(s, &cal);
  EXPECT_LT(cal.norm_spread_after, 0.02);
  EXPECT_GT(cal.norm_spread_before, 0.2);
  EXPECT_GT(cal.coverage, 0.25);
}

TEST(MagCalibration, ReadingsTurningAboutOneAxisShowPoorCoverage) {
  MagFitT<double> fit;
  MagSpreadT<double> s;
  std::vector<V> readings;
  for (int k = 0; k < 500; ++k) {
    const double a = 0.05 * k;
    readings.push_back(V(std::cos(a) * 20.0 + 3.0, std::sin(a) * 20.0, -40.0));
    mag_fit_add(fit, readings.back());
  }
  MagCalibrationT<double> cal;
  if (mag_fit_solve(fit, &cal)) {
    for (const V& m : readings) {
      mag_spread_add(s, cal, m);
    }
    mag_spread_finish(s, &cal);
    EXPECT_LT(cal.coverage, 0.05);
  }
}

TEST(MagCalibration, TooFewOrNonFiniteSamplesAreRefused) {
  MagFitT<double> fit;
  for (int k = 0; k < 20; ++k) {
    mag_fit_add(fit, V(k, 1, 2));
  }
  mag_fit_add(fit, V(std::nan(""), 0, 0));
  EXPECT_EQ(fit.n, 20U);
  MagCalibrationT<double> cal;
  EXPECT_FALSE(mag_fit_solve(fit, &cal));
}

}  // namespace
}  // namespace bluefoot::attitude
