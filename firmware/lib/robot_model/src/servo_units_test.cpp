// Angle <-> AX-12A position units: the e-Manual's scale, rounding, clamping and NaN handling.
#include "bluefoot/robot_model/servo_units.h"

#include <gtest/gtest.h>

#include <limits>

namespace bluefoot {
namespace {

const ServoModel& servo() {
  return bluefoot_default_model().servo;
}

TEST(ServoUnits, CentreAndScale) {
  EXPECT_EQ(servo_position_from_rad(servo(), 0.0f), 512);
  // 150 deg = 511.5 steps of 300/1023 deg above 0 -> the top of the range.
  const float deg = 3.14159265f / 180.0f;
  EXPECT_EQ(servo_position_from_rad(servo(), 150.0f * deg), 1023);
  EXPECT_EQ(servo_position_from_rad(servo(), -150.0f * deg), 0);
  // 29.33 deg = 100 steps.
  EXPECT_EQ(servo_position_from_rad(servo(), 100.0f * 300.0f / 1023.0f * deg), 612);
  EXPECT_NEAR(servo_rad_from_position(servo(), 612), 100.0f * 300.0f / 1023.0f * deg, 1e-6f);
  EXPECT_NEAR(servo_rad_from_position(servo(), 0), -512.0f * 300.0f / 1023.0f * deg, 1e-5f);
}

TEST(ServoUnits, RoundTripWithinHalfAStep) {
  for (int p = 0; p < 1024; ++p) {
    const auto pos = static_cast<std::uint16_t>(p);
    EXPECT_EQ(servo_position_from_rad(servo(), servo_rad_from_position(servo(), pos)), pos);
  }
  for (float q = -2.5f; q < 2.5f; q += 0.01f) {
    const float back = servo_rad_from_position(servo(), servo_position_from_rad(servo(), q));
    EXPECT_LE(std::fabs(back - q), 0.5f * servo().rad_per_step + 1e-6f);
  }
}

TEST(ServoUnits, OutOfRangeAndNanAreSafe) {
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(servo_position_from_rad(servo(), std::numeric_limits<float>::quiet_NaN()), 512);
  EXPECT_EQ(servo_position_from_rad(servo(), inf), 1023);
  EXPECT_EQ(servo_position_from_rad(servo(), -inf), 0);
  EXPECT_EQ(servo_position_from_rad(servo(), 10.0f), 1023);
  EXPECT_NEAR(servo_rad_from_position(servo(), 5000), servo_rad_from_position(servo(), 1023), 0.0f);
}

}  // namespace
}  // namespace bluefoot
