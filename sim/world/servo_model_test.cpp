#include "world/servo_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bluefoot/robot_model/servo_units.h"

namespace bluefoot::sim {
namespace {

const ServoModel& servo() {
  return bluefoot_default_model().servo;
}

TEST(ServoModel, QuantisesTo1024StepsOver300Degrees) {
  const ServoModel& s = servo();
  EXPECT_EQ(servo_steps_from_rad(s, 0.0), 512);
  const double step = 300.0 / 1023.0 * M_PI / 180.0;
  EXPECT_EQ(servo_steps_from_rad(s, 10.4 * step), 522);
  EXPECT_NEAR(servo_quantise_rad(s, 10.4 * step), 10.0 * step, 1e-6);
  EXPECT_EQ(servo_steps_from_rad(s, 10.0), 1023);  // clamped to the range
  EXPECT_EQ(servo_steps_from_rad(s, -10.0), 0);
  EXPECT_EQ(servo_steps_from_rad(s, std::nan("")), 512);  // never NaN to a servo
}

// The simulated servos quantise exactly as the firmware does (one conversion): the same step for
// every angle, NaN, +-inf and doubles beyond the float range included.
TEST(ServoModel, QuantisesExactlyAsTheFirmware) {
  const ServoModel& s = servo();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(servo_steps_from_rad(s, inf), 1023);
  EXPECT_EQ(servo_steps_from_rad(s, -inf), 0);
  EXPECT_EQ(servo_steps_from_rad(s, 1e39), 1023);
  EXPECT_EQ(servo_steps_from_rad(s, -1e300), 0);
  const float finf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(servo_steps_from_rad(s, inf), servo_position_from_rad(s, finf));
  EXPECT_EQ(servo_steps_from_rad(s, -inf), servo_position_from_rad(s, -finf));
  EXPECT_EQ(servo_steps_from_rad(s, std::nan("")),
            servo_position_from_rad(s, std::numeric_limits<float>::quiet_NaN()));
  for (double q = -3.0; q <= 3.0; q += 0.000731) {
    ASSERT_EQ(servo_steps_from_rad(s, q), servo_position_from_rad(s, static_cast<float>(q))) << q;
  }
  for (int p = 0; p < 1024; ++p) {
    ASSERT_EQ(servo_rad_from_steps(s, p),
              static_cast<double>(servo_rad_from_position(s, static_cast<uint16_t>(p))));
  }
}

TEST(ServoModel, LoadRegisterRoundTrips) {
  const ServoModel& s = servo();
  EXPECT_EQ(servo_load_raw(s, 0.0), 0);
  EXPECT_EQ(servo_load_raw(s, s.stall_torque_Nm), 1023);
  EXPECT_EQ(servo_load_raw(s, -s.stall_torque_Nm), 1023 | 1024);
  EXPECT_NEAR(servo_load_Nm_from_raw(s, servo_load_raw(s, -0.5)), -0.5, 0.002);
}

TEST(ServoModel, TorqueIsEq418InsideTheLimits) {
  const ServoModel& s = servo();
  // Small error at rest: tau = k_s e (eq. 4.18).
  EXPECT_NEAR(servo_torque_Nm(s, 0.01, 0.0, 0.0), static_cast<double>(s.k_s_Nm_per_rad) * 0.01,
              1e-6);
  // Large error: the stall torque.
  EXPECT_NEAR(servo_torque_Nm(s, 2.0, 0.0, 0.0), s.stall_torque_Nm, 1e-6);
  // At the top speed the motor gives no more torque in that direction.
  EXPECT_LE(servo_torque_Nm(s, 2.0, 0.0, s.max_speed_radps), 1e-9);
  const ServoMotorCommand off = servo_motor_command(s, 1.0, 0.0, 0.0, false);
  EXPECT_EQ(off.max_torque_Nm, 0.0);
}

}  // namespace
}  // namespace bluefoot::sim
