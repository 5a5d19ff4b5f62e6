#include "world/servo_model.h"

#include <gtest/gtest.h>

#include <cmath>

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
