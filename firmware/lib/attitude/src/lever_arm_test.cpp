// The two-accelerometer lever-arm compensation: exact for any rate and angular acceleration
// normal to the baseline, and what remains for the component along it.
#include "bluefoot/attitude/lever_arm.h"

#include <gtest/gtest.h>

namespace bluefoot::attitude {
namespace {

using V = Vec3T<double>;

V at_point(const V& f_O, const V& alpha, const V& w, const V& r) {
  return f_O + alpha.cross(r) + w.cross(w.cross(r));
}

TEST(LeverArm, PairAndGyroRecoverTheOrigin) {
  const V r1(0.02, 0.0, 0.04), r2(-0.02, 0.0, 0.04);  // BlueFoot's layout
  const V f_O(0.3, -0.2, 9.7);
  const V w(1.5, -2.0, 3.0);
  const V alpha(18.0, 25.0, -40.0);
  const V f1 = at_point(f_O, alpha, w, r1);
  const V f2 = at_point(f_O, alpha, w, r2);
  EXPECT_LT((specific_force_at_origin<double>(f1, r1, f2, r2, w, alpha) - f_O).norm(), 1e-12);
  // The pair alone cancels the lever arms r_i - p: without alpha only alpha x p remains, p =
  // (0, 0, 0.04), however large alpha x r_i is.
  const V p(0.0, 0.0, 0.04);
  EXPECT_LT((specific_force_at_origin<double>(f1, r1, f2, r2, w, V::Zero()) - f_O - alpha.cross(p))
                .norm(),
            1e-12);
  // A single accelerometer needs alpha from the gyro; without it, alpha x r1 stays (2 m/s^2).
  EXPECT_GT((specific_force_at_origin<double>(f1, r1, w, V::Zero()) - f_O).norm(), 1.0);
  EXPECT_LT((specific_force_at_origin<double>(f1, r1, w, alpha) - f_O).norm(), 1e-12);
}

TEST(LeverArm, ANoisyGyroAlphaCostsLittleWithTheShortArm) {
  const V r1(0.02, 0.0, 0.04), r2(-0.02, 0.0, 0.04);
  const V alpha_error(1.0, -1.0, 1.0);  // rad/s^2: differenced-gyro noise at 200 Hz
  const V f = specific_force_at_origin<double>(V(0, 0, 9.81), r1, V(0, 0, 9.81), r2, V::Zero(),
                                               alpha_error);
  EXPECT_LT((f - V(0, 0, 9.81)).norm(), 0.06);
}

TEST(LeverArm, CoincidentMountsAverage) {
  const V r(0.01, 0.02, 0.03);
  const V f = specific_force_at_origin<double>(V(1, 2, 3), r, V(3, 2, 1), r, V::Zero(), V::Zero());
  EXPECT_LT((f - V(2, 2, 2)).norm(), 1e-12);
}

TEST(LeverArm, FloatMatchesDouble) {
  const Vec3T<float> r1(0.02F, 0.0F, 0.04F), r2(-0.02F, 0.0F, 0.04F);
  const Vec3T<float> w(2.0F, 1.0F, -3.0F);
  const Vec3T<float> f = specific_force_at_origin<float>(Vec3T<float>(0.5F, 0.1F, 9.8F), r1,
                                                         Vec3T<float>(0.4F, 0.3F, 9.9F), r2, w,
                                                         Vec3T<float>(3.0F, 1.0F, 2.0F));
  const V fd =
      specific_force_at_origin<double>(V(0.5, 0.1, 9.8), r1.cast<double>(), V(0.4, 0.3, 9.9),
                                       r2.cast<double>(), w.cast<double>(), V(3, 1, 2));
  EXPECT_LT((f.cast<double>() - fd).norm(), 1e-5);
}

}  // namespace
}  // namespace bluefoot::attitude
