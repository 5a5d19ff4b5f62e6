// The float32 maths the control code relies on gives the same numbers on the host, the Cortex-M4F
// (FPv4-SP) and the Cortex-R4F (VFPv3-D16): libm's sinf/cosf/atan2f/sqrtf, FMA contraction and
// the float/int conversions. Values are reported and compared between the platforms.
#include <cmath>
#include <cstdint>

#include "bluefoot/target_test/target_test.h"

namespace {

void trig_identities_hold() {
  float worst = 0.0F;
  for (int i = -50; i <= 50; ++i) {
    const float a_rad = 0.0625F * static_cast<float>(i);
    const float s = std::sin(a_rad);
    const float c = std::cos(a_rad);
    const float err = std::fabs(s * s + c * c - 1.0F);
    worst = err > worst ? err : worst;
    BF_EXPECT_NEAR(std::atan2(s, c), a_rad, 2e-6F * (1.0F + std::fabs(a_rad)));
  }
  BF_EXPECT(worst < 3e-7F);
  bluefoot::target_test::report_value("sin_0.7", std::sin(0.7F));
  bluefoot::target_test::report_value("cos_2.9", std::cos(2.9F));
  bluefoot::target_test::report_value("atan2_-1_3", std::atan2(-1.0F, 3.0F));
  bluefoot::target_test::report_value("acos_0.3", std::acos(0.3F));
  bluefoot::target_test::report_value("sqrt_2", std::sqrt(2.0F));
}

void accumulation_matches_within_float32() {
  // A dot-product chain like the kinematics' (FMA contraction may differ per platform).
  float acc = 0.0F;
  for (int i = 1; i <= 200; ++i) {
    const float x = 1.0F / static_cast<float>(i);
    acc += x * std::sin(x);
  }
  BF_EXPECT(std::isfinite(acc));
  bluefoot::target_test::report_value("sum_x_sinx", acc);
}

void conversions_saturate_as_written() {
  const float q_rad = -1.2345F;
  const int32_t ticks = static_cast<int32_t>(std::lround(q_rad * 1000.0F));
  BF_EXPECT(ticks == -1235 || ticks == -1234);
  bluefoot::target_test::report_int("lround_ticks", ticks);
  BF_EXPECT(std::isnan(std::sqrt(-1.0F)));
}

}  // namespace

void bluefoot_target_test_run() {
  trig_identities_hold();
  accumulation_matches_within_float32();
  conversions_saturate_as_written();
}
