// The default BlueFoot model. Every number is derived in docs/robot_model.md; the derived values
// (link masses, centres of mass, inertias) are computed here at compile time from the parts list
// so that the parts list is the only thing written by hand.
#include "bluefoot/robot_model/robot_model.h"

namespace bluefoot {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kDegToRad = kPi / 180.0f;

// --- Table 1 ---
constexpr float kLinkLength_m = 0.065f;   // a1 = a2 = a3 = a4
constexpr float kHipOffset_m = 0.09215f;  // nu
constexpr float kCos45 = 0.70710678f;

// --- Parts list (docs/robot_model.md, "Mass budget") ---
constexpr float kServoMass_kg = 0.0546f;  // AX-12A, e-Manual
// The servo case as a box in a link frame: 50 mm along the link, 32 x 40 mm across.
constexpr float kServoBox_m[3] = {0.050f, 0.032f, 0.040f};
constexpr float kBracketMass_kg[kJointsPerLeg] = {0.009f, 0.007f, 0.007f, 0.007f};
constexpr float kFootMass_kg = 0.009f;
constexpr float kFootRadius_m = 0.015f;
// Trunk without the hip servos: 4 LiPo 480 g, AutoPilot 25 g, ODROID-XU 55 g, head 200 g,
// printed structure 100 g, power board + XBee + wiring 40 g.
constexpr float kTrunkCoreMass_kg = 0.900f;
constexpr float kTrunkBox_m[3] = {0.216f, 0.216f, 0.153f};  // thesis 2.2.1 bounding box
constexpr float kTrunkBoxCenterZ_m = 0.030f;  // bottom plate 46.5 mm below the hip plane
// Link cross-sections (y, z of L_j) for the collision boxes.
constexpr float kLinkBoxYZ_m[kJointsPerLeg][2] = {
    {0.032f, 0.040f}, {0.032f, 0.040f}, {0.032f, 0.040f}, {0.020f, 0.020f}};

struct Moments {
  float xx, yy, zz;
};

// Principal moments of a uniform box about its centre.
constexpr Moments box_moments(float m, float sx, float sy, float sz) {
  return {m * (sy * sy + sz * sz) / 12.0f, m * (sx * sx + sz * sz) / 12.0f,
          m * (sx * sx + sy * sy) / 12.0f};
}

// Link j: its bracket (uniform box over the link, centre at a/2) and the servo of joint j+1
// (at the far end, x = a); link 4 carries no servo (the foot is a body of its own).
constexpr BoxBody make_link(int j) {
  const float a = kLinkLength_m;
  const float m_br = kBracketMass_kg[j];
  const float m_s = (j < kJointsPerLeg - 1) ? kServoMass_kg : 0.0f;
  const float m = m_br + m_s;
  const float com_x = (m_br * 0.5f * a + m_s * a) / m;
  const float sy = kLinkBoxYZ_m[j][0];
  const float sz = kLinkBoxYZ_m[j][1];
  const Moments br = box_moments(m_br, a, sy, sz);
  const Moments sv = box_moments(m_s, kServoBox_m[0], kServoBox_m[1], kServoBox_m[2]);
  const float d_br = 0.5f * a - com_x;
  const float d_s = a - com_x;
  // Parallel-axis theorem; both parts lie on the x axis, so only Iyy and Izz shift.
  BoxBody b{};
  b.mass_kg = m;
  b.size_m[0] = a;
  b.size_m[1] = sy;
  b.size_m[2] = sz;
  b.box_center_m[0] = 0.5f * a;
  b.com_m[0] = com_x;
  b.inertia_kgm2[0] = br.xx + sv.xx;
  b.inertia_kgm2[1] = br.yy + sv.yy + m_br * d_br * d_br + m_s * d_s * d_s;
  b.inertia_kgm2[2] = br.zz + sv.zz + m_br * d_br * d_br + m_s * d_s * d_s;
  return b;
}

// Trunk: the core (uniform box) plus the four hip-yaw servos at the hips (z = 0). By the
// four-fold symmetry the COM is on the z axis and the products of inertia vanish.
constexpr BoxBody make_trunk() {
  const float m_c = kTrunkCoreMass_kg;
  const float m_s = kServoMass_kg;
  const float m = m_c + 4.0f * m_s;
  const float com_z = m_c * kTrunkBoxCenterZ_m / m;
  const float h = kHipOffset_m * kCos45;  // |x| = |y| of each hip
  const Moments core = box_moments(m_c, kTrunkBox_m[0], kTrunkBox_m[1], kTrunkBox_m[2]);
  const Moments sv = box_moments(m_s, kServoBox_m[0], kServoBox_m[1], kServoBox_m[2]);
  const float dz_c = kTrunkBoxCenterZ_m - com_z;
  const float dz_s = -com_z;
  BoxBody b{};
  b.mass_kg = m;
  for (int k = 0; k < 3; ++k) {
    b.size_m[k] = kTrunkBox_m[k];
  }
  b.box_center_m[2] = kTrunkBoxCenterZ_m;
  b.com_m[2] = com_z;
  // The servo box is turned with its leg; xx and yy of a 45-degree-turned box are the mean of
  // its two horizontal moments.
  const float sv_h = 0.5f * (sv.xx + sv.yy);
  b.inertia_kgm2[0] = core.xx + m_c * dz_c * dz_c + 4.0f * (sv_h + m_s * (h * h + dz_s * dz_s));
  b.inertia_kgm2[1] = core.yy + m_c * dz_c * dz_c + 4.0f * (sv_h + m_s * (h * h + dz_s * dz_s));
  b.inertia_kgm2[2] = core.zz + 4.0f * (sv.zz + m_s * (2.0f * h * h));
  return b;
}

constexpr RobotModel make_default_model() {
  RobotModel m{};
  for (int j = 0; j < kJointsPerLeg; ++j) {
    m.link_length_m[j] = kLinkLength_m;
    m.dh[j] = DhRow{kLinkLength_m, j == 0 ? 0.5f * kPi : 0.0f, 0.0f, 0.0f};  // Table 9
    m.link[j] = make_link(j);
  }
  m.hip_offset_m = kHipOffset_m;
  for (int i = 0; i < kLegCount; ++i) {
    m.leg_angle_rad[i] = 0.5f * kPi * static_cast<float>(i) + 0.25f * kPi;  // eq. 4.1
  }
  // Mechanical clearance inside the AX-12A's +-150 deg (docs/robot_model.md, "Joint limits").
  m.joint_limit[0] = JointLimit{-60.0f * kDegToRad, 60.0f * kDegToRad};
  m.joint_limit[1] = JointLimit{-90.0f * kDegToRad, 90.0f * kDegToRad};
  m.joint_limit[2] = JointLimit{-150.0f * kDegToRad, 30.0f * kDegToRad};
  m.joint_limit[3] = JointLimit{-120.0f * kDegToRad, 120.0f * kDegToRad};

  m.trunk = make_trunk();
  m.foot = FootSphere{kFootMass_kg,
                      kFootRadius_m,
                      {kLinkLength_m, 0.0f, 0.0f},
                      0.4f * kFootMass_kg * kFootRadius_m * kFootRadius_m};

  m.point_masses.trunk_kg = kTrunkCoreMass_kg;
  m.point_masses.trunk_com_m[2] = kTrunkBoxCenterZ_m;
  for (int j = 0; j < kJointsPerLeg; ++j) {
    m.point_masses.joint_kg[j] = kServoMass_kg;
    m.point_masses.link_kg[j] = kBracketMass_kg[j];
  }
  m.point_masses.foot_kg = kFootMass_kg;

  float legs = 0.0f;
  for (int j = 0; j < kJointsPerLeg; ++j) {
    legs += m.link[j].mass_kg;
  }
  m.total_mass_kg = m.trunk.mass_kg + 4.0f * (legs + kFootMass_kg);

  ServoModel& s = m.servo;
  s.mass_kg = kServoMass_kg;
  s.size_m[0] = 0.032f;
  s.size_m[1] = 0.050f;
  s.size_m[2] = 0.040f;
  s.stall_torque_Nm = 1.618f;
  s.max_speed_radps = 306.0f * kDegToRad;
  s.no_load_speed_radps = 59.0f * 2.0f * kPi / 60.0f;
  s.position_steps = 1024;
  s.position_range_rad = 300.0f * kDegToRad;
  s.rad_per_step = s.position_range_rad / 1023.0f;
  s.center_step = 512;
  s.compliance_slope_steps = 32;
  // eq. 4.18: the AX-12A's P-controller ramps from full torque to zero over the compliance slope.
  s.k_s_Nm_per_rad =
      s.stall_torque_Nm / (static_cast<float>(s.compliance_slope_steps) * s.rad_per_step);
  s.back_emf_damping_Nms_per_rad = s.stall_torque_Nm / s.no_load_speed_radps;
  s.joint_viscous_Nms_per_rad = 0.01f;
  s.joint_coulomb_Nm = 0.03f;

  m.rates = kControlRates;

  // Standing pose: thigh level, shank and foot link straight down (gamma = -pi/2).
  m.standing_q_rad[0] = 0.0f;
  m.standing_q_rad[1] = 0.0f;
  m.standing_q_rad[2] = -0.5f * kPi;
  m.standing_q_rad[3] = 0.0f;
  m.standing_height_m = 2.0f * kLinkLength_m + kFootRadius_m;
  m.gravity_mps2 = 9.81f;

  m.gait = GaitDefaults{0.08f, 0.10f, 0.03f, 0.5f, 1.0f, -0.5f * kPi};
  // AutoPilot board on the trunk top, 4 cm above O_b; the two accelerometers 4 cm apart along x.
  m.imu = ImuMounting{{0.02f, 0.0f, 0.04f}, {-0.02f, 0.0f, 0.04f}};
  return m;
}

constexpr RobotModel kDefaultModel = make_default_model();

}  // namespace

const RobotModel& bluefoot_default_model() {
  return kDefaultModel;
}

float robot_body_mass_kg(const RobotModel& model) {
  float m = model.trunk.mass_kg;
  for (int j = 0; j < kJointsPerLeg; ++j) {
    m += static_cast<float>(kLegCount) * model.link[j].mass_kg;
  }
  return m + static_cast<float>(kLegCount) * model.foot.mass_kg;
}

float robot_point_mass_kg(const RobotModel& model) {
  const PointMasses& p = model.point_masses;
  float leg = p.foot_kg;
  for (int j = 0; j < kJointsPerLeg; ++j) {
    leg += p.joint_kg[j] + p.link_kg[j];
  }
  return p.trunk_kg + static_cast<float>(kLegCount) * leg;
}

}  // namespace bluefoot
