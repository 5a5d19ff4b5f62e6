// The AX-12A servo model (thesis 4.2.2 eq. 4.18 and 4.3; docs/hardware_facts.md 1 units):
//   tau = k_s (q_ref - q) - b qdot,  |tau| <= stall torque,  speed limited to max_speed,
// with b = stall torque / top speed: the torque-speed line through the holding torque at rest
// and zero torque at the thesis's top speed of 306 deg/s (2.3.1), so both limits hold exactly.
// (The model's back_emf_damping uses the e-Manual's 59 rpm no-load speed instead; that line
// would give only 1.40 N m at rest once the speed is capped at 306 deg/s.) ODE applies it as a
// hinge velocity motor, implicitly: target velocity v* = clamp((k_s/b)(q_ref - q), +-max_speed),
// constraint force mixing CFM = 1/b, force limit = stall torque, so the motor torque is exactly
// b (v* - qdot) = k_s (q_ref - q) - b qdot inside the limits and the step stays stable at 1 ms.
// Gearbox friction (viscous + Coulomb) is applied as an explicit torque.
#pragma once

#include <cstdint>

#include "bluefoot/robot_model/robot_model.h"

namespace bluefoot::sim {

/// Goal position units of the AX-12A: 1024 steps over 300 deg, `center_step` = joint zero. These
/// are the firmware's conversion (bluefoot/robot_model/servo_units.h), so the simulated servos
/// quantise exactly as the firmware does, NaN and +-inf included: q is taken as float32 (a double
/// beyond the float range saturates to +-inf, clamped to the ends).
int32_t servo_steps_from_rad(const ServoModel& s, double q_rad);
double servo_rad_from_steps(const ServoModel& s, int32_t steps);
/// q quantised to the nearest goal-position step (and clamped to the 0..1023 range).
double servo_quantise_rad(const ServoModel& s, double q_rad);

/// Present Load register (docs/hardware_facts.md 1): bits 0..9 = 0.1 % of max torque, bit 10 =
/// direction (set for clockwise, i.e. negative torque).
int16_t servo_load_raw(const ServoModel& s, double tau_Nm);
double servo_load_Nm_from_raw(const ServoModel& s, int16_t raw);

/// b of the torque-speed line, N m s/rad.
double servo_line_damping_Nms_per_rad(const ServoModel& s);

/// What the hinge motor is told in one step.
struct ServoMotorCommand {
  double target_velocity_radps;  ///< dParamVel
  double max_torque_Nm;          ///< dParamFMax (infinite where the limit cannot bind this step)
  double cfm;                    ///< dParamCFM = 1 / b
  double friction_torque_Nm;     ///< explicit gearbox friction torque to add (opposes qdot)
};

/// The motor command for reference `q_ref_rad` at joint state (q, qdot). `enabled` false
/// (power switched off) gives a free joint with friction only.
ServoMotorCommand servo_motor_command(const ServoModel& s, double q_ref_rad, double q_rad,
                                      double qd_radps, bool enabled);

/// The torque the model applies at (q_ref, q, qdot) if no other limit binds (for logging).
double servo_torque_Nm(const ServoModel& s, double q_ref_rad, double q_rad, double qd_radps);

}  // namespace bluefoot::sim
