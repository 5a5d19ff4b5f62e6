// Checks of the default model against the thesis (Table 1, Table 9, eq. 4.1, 2.2/2.3.1) and
// against itself (rigid bodies vs point masses, physical inertias).
#include "bluefoot/robot_model/robot_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace bluefoot {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(RobotModel, TotalMassIsInTheThesisRange) {
  const RobotModel& m = bluefoot_default_model();
  // Thesis 2.2: 1.85 - 1.98 kg when fully outfitted.
  EXPECT_GE(m.total_mass_kg, 1.85f);
  EXPECT_LE(m.total_mass_kg, 1.98f);
  EXPECT_NEAR(robot_body_mass_kg(m), m.total_mass_kg, 1e-6);
  EXPECT_NEAR(robot_point_mass_kg(m), m.total_mass_kg, 1e-6);
}

TEST(RobotModel, ServoCountAndMassAddUp) {
  const RobotModel& m = bluefoot_default_model();
  // 16 AX-12A: 4 in the trunk (hip yaw), one in each of links 1-3, none in link 4.
  const float servo = m.servo.mass_kg;
  EXPECT_FLOAT_EQ(servo, 0.0546f);
  float in_links = 0.0f;
  for (int j = 0; j < kJointsPerLeg; ++j) {
    in_links += m.link[j].mass_kg - m.point_masses.link_kg[j];
  }
  EXPECT_NEAR(in_links, 3.0f * servo, 1e-6);
  EXPECT_NEAR(m.trunk.mass_kg - m.point_masses.trunk_kg, 4.0f * servo, 1e-6);
  EXPECT_NEAR(m.link[3].mass_kg, m.point_masses.link_kg[3], 1e-7);
}

TEST(RobotModel, LengthsAndLegPlacementFollowTable1AndEq41) {
  const RobotModel& m = bluefoot_default_model();
  for (int j = 0; j < kJointsPerLeg; ++j) {
    EXPECT_FLOAT_EQ(m.link_length_m[j], 0.065f);
    EXPECT_FLOAT_EQ(m.dh[j].a_m, 0.065f);
    EXPECT_FLOAT_EQ(m.dh[j].d_m, 0.0f);
    EXPECT_FLOAT_EQ(m.dh[j].alpha_rad, j == 0 ? static_cast<float>(kPi / 2) : 0.0f);
  }
  EXPECT_FLOAT_EQ(m.hip_offset_m, 0.09215f);
  // Front-left +45, rear-left +135, rear-right +225 (= -135), front-right +315 (= -45) deg.
  const double expected_deg[kLegCount] = {45.0, 135.0, 225.0, 315.0};
  for (int i = 0; i < kLegCount; ++i) {
    EXPECT_NEAR(m.leg_angle_rad[i], expected_deg[i] * kPi / 180.0, 1e-6);
  }
  EXPECT_EQ(kFrontLeft, 0);
  EXPECT_EQ(kFrontRight, 3);
}

TEST(RobotModel, ServoConstants) {
  const ServoModel& s = bluefoot_default_model().servo;
  EXPECT_FLOAT_EQ(s.stall_torque_Nm, 1.618f);
  EXPECT_NEAR(s.max_speed_radps, 306.0 * kPi / 180.0, 1e-5);
  EXPECT_EQ(s.position_steps, 1024);
  EXPECT_NEAR(s.rad_per_step, (300.0 / 1023.0) * kPi / 180.0, 1e-8);
  // k_s = 1.618 N m over 32 steps of 0.2933 deg = 9.88 N m/rad.
  EXPECT_NEAR(s.k_s_Nm_per_rad, 1.618 / (32.0 * (300.0 / 1023.0) * kPi / 180.0), 1e-3);
  EXPECT_GT(s.back_emf_damping_Nms_per_rad, 0.2f);
  EXPECT_LT(s.back_emf_damping_Nms_per_rad, 0.3f);
}

TEST(RobotModel, ControlRates) {
  const ControlRates& r = bluefoot_default_model().rates;
  EXPECT_FLOAT_EQ(r.tm4c_hz, 50.0f);
  EXPECT_FLOAT_EQ(r.rm48_hz, 100.0f);
  EXPECT_FLOAT_EQ(r.simulator_hz, 1000.0f);
  EXPECT_FLOAT_EQ(r.servo_command_hz, 50.0f);
}

void expect_physical(const BoxBody& b, const char* what) {
  SCOPED_TRACE(what);
  EXPECT_GT(b.mass_kg, 0.0f);
  const float* I = b.inertia_kgm2;
  for (int k = 0; k < 3; ++k) {
    EXPECT_GT(I[k], 0.0f);
    EXPECT_GT(b.size_m[k], 0.0f);
  }
  // Triangle inequalities of a physical inertia tensor.
  EXPECT_GE(I[0] + I[1], I[2]);
  EXPECT_GE(I[1] + I[2], I[0]);
  EXPECT_GE(I[0] + I[2], I[1]);
  // The COM lies inside the box.
  for (int k = 0; k < 3; ++k) {
    EXPECT_LE(std::fabs(b.com_m[k] - b.box_center_m[k]), 0.5f * b.size_m[k]);
  }
}

TEST(RobotModel, BodiesArePhysical) {
  const RobotModel& m = bluefoot_default_model();
  expect_physical(m.trunk, "trunk");
  for (int j = 0; j < kJointsPerLeg; ++j) {
    expect_physical(m.link[j], "link");
    // A link spans its joint axis to the next joint along +x of its frame.
    EXPECT_FLOAT_EQ(m.link[j].size_m[0], m.link_length_m[j]);
    EXPECT_FLOAT_EQ(m.link[j].box_center_m[0], 0.5f * m.link_length_m[j]);
  }
  // Uniform 0.216 x 0.216 x 0.153 box of the trunk core alone gives a lower bound on Izz.
  const float core = m.point_masses.trunk_kg;
  EXPECT_GT(m.trunk.inertia_kgm2[2], core * (0.216f * 0.216f * 2.0f) / 12.0f);
  EXPECT_FLOAT_EQ(m.trunk.size_m[0], 0.216f);
  EXPECT_FLOAT_EQ(m.trunk.size_m[2], 0.153f);
  // Link 1 carries the lateral-hip servo at its far end: COM = (9 g * a/2 + 54.6 g * a) / 63.6 g.
  EXPECT_NEAR(m.link[0].com_m[0], (0.009 * 0.0325 + 0.0546 * 0.065) / 0.0636, 1e-6);
  EXPECT_NEAR(m.foot.inertia_kgm2, 0.4f * m.foot.mass_kg * m.foot.radius_m * m.foot.radius_m,
              1e-12);
}

TEST(RobotModel, StandingPoseIsInsideTheJointLimits) {
  const RobotModel& m = bluefoot_default_model();
  for (int j = 0; j < kJointsPerLeg; ++j) {
    EXPECT_LT(m.joint_limit[j].min_rad, m.joint_limit[j].max_rad);
    EXPECT_GE(m.standing_q_rad[j], m.joint_limit[j].min_rad);
    EXPECT_LE(m.standing_q_rad[j], m.joint_limit[j].max_rad);
    // Inside the AX-12A's 300 deg range.
    EXPECT_LE(m.joint_limit[j].max_rad - m.joint_limit[j].min_rad, m.servo.position_range_rad);
  }
  // Hip plane above ground: a3 + a4 (shank and foot link vertical) + foot radius.
  EXPECT_NEAR(m.standing_height_m, 0.13f + m.foot.radius_m, 1e-6);
  EXPECT_NEAR(m.standing_q_rad[1] + m.standing_q_rad[2] + m.standing_q_rad[3],
              m.gait.ankle_gamma_rad, 1e-6);
}

}  // namespace
}  // namespace bluefoot
