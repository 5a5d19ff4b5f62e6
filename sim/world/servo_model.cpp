#include "world/servo_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bluefoot/robot_model/servo_units.h"

namespace bluefoot::sim {

namespace {
double d(float v) {
  return static_cast<double>(v);
}

// double -> float without the undefined conversion of a finite value beyond the float range.
float to_float_saturating(double v) {
  constexpr double kMax = static_cast<double>(std::numeric_limits<float>::max());
  if (v > kMax) {
    return std::numeric_limits<float>::infinity();
  }
  if (v < -kMax) {
    return -std::numeric_limits<float>::infinity();
  }
  return static_cast<float>(v);  // NaN stays NaN
}

}  // namespace

int32_t servo_steps_from_rad(const ServoModel& s, double q_rad) {
  return servo_position_from_rad(s, to_float_saturating(q_rad));
}

double servo_rad_from_steps(const ServoModel& s, int32_t steps) {
  const int32_t clamped = std::clamp<int32_t>(steps, 0, s.position_steps - 1);
  return static_cast<double>(servo_rad_from_position(s, static_cast<uint16_t>(clamped)));
}

double servo_quantise_rad(const ServoModel& s, double q_rad) {
  return servo_rad_from_steps(s, servo_steps_from_rad(s, q_rad));
}

int16_t servo_load_raw(const ServoModel& s, double tau_Nm) {
  const double frac = std::min(std::fabs(tau_Nm) / d(s.stall_torque_Nm), 1.0);
  const int mag = static_cast<int>(std::lround(frac * 1023.0));
  return static_cast<int16_t>(mag | (tau_Nm < 0.0 ? 1024 : 0));
}

double servo_load_Nm_from_raw(const ServoModel& s, int16_t raw) {
  const double mag = static_cast<double>(raw & 1023) / 1023.0 * d(s.stall_torque_Nm);
  return (raw & 1024) != 0 ? -mag : mag;
}

double servo_line_damping_Nms_per_rad(const ServoModel& s) {
  return d(s.stall_torque_Nm) / d(s.max_speed_radps);
}

ServoMotorCommand servo_motor_command(const ServoModel& s, double q_ref_rad, double q_rad,
                                      double qd_radps, bool enabled) {
  const double b = servo_line_damping_Nms_per_rad(s);
  ServoMotorCommand c{};
  // Gearbox friction: viscous plus a Coulomb term smoothed over 0.2 rad/s, explicit.
  c.friction_torque_Nm = -d(s.joint_viscous_Nms_per_rad) * qd_radps -
                         d(s.joint_coulomb_Nm) * std::tanh(qd_radps / 0.2);
  if (!enabled) {
    c.target_velocity_radps = 0.0;
    c.max_torque_Nm = 0.0;
    c.cfm = 1e-5;
    return c;
  }
  const double v = d(s.k_s_Nm_per_rad) / b * (q_ref_rad - q_rad);  // eq. 4.18 as a velocity target
  c.target_velocity_radps = std::clamp(v, -static_cast<double>(s.max_speed_radps),
                                       static_cast<double>(s.max_speed_radps));
  c.cfm = 1.0 / b;
  // The torque limit as a bounded row only where it can bind this step: ODE's exact solver is
  // about 25 % faster with unbounded rows (measured), and a row whose predicted torque is below
  // half the stall torque cannot reach the limit in one 1 ms step of a servo whose torque changes
  // by at most b * (change of qdot).
  const double predicted = b * (c.target_velocity_radps - qd_radps);
  c.max_torque_Nm = std::fabs(predicted) < 0.5 * d(s.stall_torque_Nm)
                        ? std::numeric_limits<double>::infinity()
                        : d(s.stall_torque_Nm);
  return c;
}

double servo_torque_Nm(const ServoModel& s, double q_ref_rad, double q_rad, double qd_radps) {
  const ServoMotorCommand c = servo_motor_command(s, q_ref_rad, q_rad, qd_radps, true);
  const double tau = servo_line_damping_Nms_per_rad(s) * (c.target_velocity_radps - qd_radps);
  return std::clamp(tau, -c.max_torque_Nm, c.max_torque_Nm);
}

}  // namespace bluefoot::sim
