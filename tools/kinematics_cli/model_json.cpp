// `bluefoot_kin_tool model`: the whole RobotModel as JSON, the tools' view of the one model.
#include "model_json.h"

#include "json_out.h"

namespace bluefoot::cli {
namespace {

std::string box(const BoxBody& b) {
  return "{" + key("mass_kg") + num(b.mass_kg) + ", " + key("size_m") + arr(b.size_m, 3) + ", " +
         key("box_center_m") + arr(b.box_center_m, 3) + ", " + key("com_m") + arr(b.com_m, 3) +
         ", " + key("inertia_kgm2") + arr(b.inertia_kgm2, 3) + "}";
}

}  // namespace

std::string model_json(const RobotModel& m) {
  std::string s = "{\n";
  s += "  " + key("link_length_m") + arr(m.link_length_m, kJointsPerLeg) + ",\n";
  s += "  " + key("hip_offset_m") + num(m.hip_offset_m) + ",\n";
  s += "  " + key("leg_angle_rad") + arr(m.leg_angle_rad, kLegCount) + ",\n";
  s += "  " + key("leg_names") +
       "[\"front_left\", \"rear_left\", \"rear_right\", \"front_right\"],\n";
  s += "  " + key("joint_names") + "[\"hip_yaw\", \"hip_lateral\", \"knee\", \"ankle\"],\n";
  s += "  " + key("dh") + "[";
  for (int j = 0; j < kJointsPerLeg; ++j) {
    const DhRow& r = m.dh[j];
    s += std::string(j ? ", " : "") + "{" + key("a_m") + num(r.a_m) + ", " + key("alpha_rad") +
         num(r.alpha_rad) + ", " + key("d_m") + num(r.d_m) + ", " + key("theta_offset_rad") +
         num(r.theta_offset_rad) + "}";
  }
  s += "],\n  " + key("joint_limit") + "[";
  for (int j = 0; j < kJointsPerLeg; ++j) {
    s += std::string(j ? ", " : "") + "{" + key("min_rad") + num(m.joint_limit[j].min_rad) + ", " +
         key("max_rad") + num(m.joint_limit[j].max_rad) + "}";
  }
  s += "],\n  " + key("trunk") + box(m.trunk) + ",\n  " + key("link") + "[";
  for (int j = 0; j < kJointsPerLeg; ++j) {
    s += std::string(j ? ", " : "") + box(m.link[j]);
  }
  s += "],\n  " + key("foot") + "{" + key("mass_kg") + num(m.foot.mass_kg) + ", " +
       key("radius_m") + num(m.foot.radius_m) + ", " + key("center_m") + arr(m.foot.center_m, 3) +
       ", " + key("inertia_kgm2") + num(m.foot.inertia_kgm2) + "},\n";
  const PointMasses& p = m.point_masses;
  s += "  " + key("point_masses") + "{" + key("trunk_kg") + num(p.trunk_kg) + ", " +
       key("trunk_com_m") + arr(p.trunk_com_m, 3) + ", " + key("joint_kg") +
       arr(p.joint_kg, kJointsPerLeg) + ", " + key("link_kg") + arr(p.link_kg, kJointsPerLeg) +
       ", " + key("foot_kg") + num(p.foot_kg) + "},\n";
  s += "  " + key("total_mass_kg") + num(m.total_mass_kg) + ",\n";
  const ServoModel& v = m.servo;
  s += "  " + key("servo") + "{" + key("mass_kg") + num(v.mass_kg) + ", " + key("size_m") +
       arr(v.size_m, 3) + ", " + key("stall_torque_Nm") + num(v.stall_torque_Nm) + ", " +
       key("max_speed_radps") + num(v.max_speed_radps) + ", " + key("no_load_speed_radps") +
       num(v.no_load_speed_radps) + ", " + key("position_steps") + num(v.position_steps) + ", " +
       key("position_range_rad") + num(v.position_range_rad) + ", " + key("rad_per_step") +
       num(v.rad_per_step) + ", " + key("center_step") + num(v.center_step) + ", " +
       key("compliance_slope_steps") + num(v.compliance_slope_steps) + ", " +
       key("k_s_Nm_per_rad") + num(v.k_s_Nm_per_rad) + ", " + key("back_emf_damping_Nms_per_rad") +
       num(v.back_emf_damping_Nms_per_rad) + ", " + key("joint_viscous_Nms_per_rad") +
       num(v.joint_viscous_Nms_per_rad) + ", " + key("joint_coulomb_Nm") + num(v.joint_coulomb_Nm) +
       "},\n";
  const ControlRates& r = m.rates;
  s += "  " + key("rates") + "{" + key("tm4c_hz") + num(r.tm4c_hz) + ", " + key("rm48_hz") +
       num(r.rm48_hz) + ", " + key("simulator_hz") + num(r.simulator_hz) + ", " +
       key("servo_command_hz") + num(r.servo_command_hz) + "},\n";
  s += "  " + key("standing_q_rad") + arr(m.standing_q_rad, kJointsPerLeg) + ",\n";
  s += "  " + key("standing_height_m") + num(m.standing_height_m) + ",\n";
  s += "  " + key("gravity_mps2") + num(m.gravity_mps2) + ",\n";
  const GaitDefaults& g = m.gait;
  s += "  " + key("gait") + "{" + key("forward_speed_mps") + num(g.forward_speed_mps) + ", " +
       key("max_speed_mps") + num(g.max_speed_mps) + ", " + key("step_height_m") +
       num(g.step_height_m) + ", " + key("duty_factor") + num(g.duty_factor) + ", " +
       key("gait_frequency_hz") + num(g.gait_frequency_hz) + ", " + key("ankle_gamma_rad") +
       num(g.ankle_gamma_rad) + "}\n}\n";
  return s;
}

}  // namespace bluefoot::cli
