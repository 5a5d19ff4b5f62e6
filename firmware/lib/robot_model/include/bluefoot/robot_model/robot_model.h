// The BlueFoot robot model: every constant the firmware, the simulator and the tools need, in SI
// units, in one place (docs/robot_model.md holds the derivation of each number).
//
// Conventions (errata 1-3, docs/robot_model.md):
//  - Body frame O_b: REP-103, x forward, y left, z up; its origin is the trunk centre in the plane
//    of the four hip (yaw) joints. Trunk attitude theta_b = (roll, pitch, yaw), R = Rz Ry Rx.
//  - Legs: index 0..3 in code = thesis leg i = 1..4 = front-left, rear-left, rear-right,
//    front-right; leg i leaves the body at sigma_i = (pi/2)(i-1) + pi/4 (eq. 4.1).
//  - Hip frame O_{i,0}: origin on the hip-yaw axis at nu from O_b along sigma_i, x pointing
//    radially outward, z = body z. Joint angles follow the standard DH table (Table 9):
//    H_j = Rz(q_j) Tz(d_j) Tx(a_j) Rx(alpha_j).
//  - Link frame L_j of link j (the rigid body that joint j moves): H_{i,j-1} Rz(q_j), i.e. origin
//  on
//    the axis of joint j, x toward joint j+1, z along the axis of joint j. Body geometry below is
//    given in this frame.
//  - Point masses of eq. 5.11: servo of joint j at p_{i,j}, bracket of link j at the midpoint of
//    link j, foot at p_{i,e}.
#pragma once

#include <cstdint>

namespace bluefoot {

inline constexpr int kLegCount = 4;
inline constexpr int kJointsPerLeg = 4;
inline constexpr int kJointCount = kLegCount * kJointsPerLeg;

/// Leg indices (0-based; the thesis numbers them 1..4 in the same order).
enum LegIndex : std::uint8_t {
  kFrontLeft = 0,
  kRearLeft = 1,
  kRearRight = 2,
  kFrontRight = 3,
};

/// One row of DH table 9 (standard DH: Rz(theta_offset + q) Tz(d) Tx(a) Rx(alpha)).
struct DhRow {
  float a_m;               ///< link length a_j [m]
  float alpha_rad;         ///< link twist alpha_j [rad]
  float d_m;               ///< link offset d_j [m]
  float theta_offset_rad;  ///< constant added to the joint angle q_j [rad] (0 on BlueFoot)
};

/// Joint range [rad], same for the corresponding joint of every leg.
struct JointLimit {
  float min_rad;
  float max_rad;
};

/// A rigid body modelled as a rectangular box (the thesis's simulator, section 4.3).
/// All vectors are in the body's own frame (trunk: O_b; link j: L_j).
struct BoxBody {
  float mass_kg;          ///< total mass [kg]
  float size_m[3];        ///< box edge lengths along the frame's x, y, z [m] (collision geometry)
  float box_center_m[3];  ///< centre of the box [m]
  float com_m[3];         ///< centre of mass [m]
  float inertia_kgm2[3];  ///< principal moments Ixx, Iyy, Izz about the COM, frame axes [kg m^2]
};

/// The foot: a rubber-tipped sphere rigidly fixed to link 4; its centre is the foot point p_{i,e}.
struct FootSphere {
  float mass_kg;       ///< [kg]
  float radius_m;      ///< [m]; on flat ground the contact point is radius_m below p_{i,e}
  float center_m[3];   ///< sphere centre in L_4 [m] (= (a4, 0, 0))
  float inertia_kgm2;  ///< solid-sphere moment (2/5) m r^2 [kg m^2]
};

/// Point-mass decomposition of the robot for the COG and ZMP (eq. 5.10-5.11). Sums to the same
/// mass and the same COG as the rigid bodies above.
struct PointMasses {
  float trunk_kg;                 ///< m_b: trunk without the hip servos, at trunk_com_m [kg]
  float trunk_com_m[3];           ///< where m_b sits in O_b [m]
  float joint_kg[kJointsPerLeg];  ///< m^J_{i,j}: the servo of joint j, at p_{i,j} [kg]
  float link_kg[kJointsPerLeg];   ///< m^L_{i,j}: the bracket of link j, at its midpoint [kg]
  float foot_kg;                  ///< m_{i,e}: the foot, at p_{i,e} [kg]
};

/// Dynamixel AX-12A constants (thesis 2.3.1, ROBOTIS e-Manual AX-12A, eq. 4.18).
struct ServoModel {
  float mass_kg;                        ///< 54.6 g (e-Manual)
  float size_m[3];                      ///< case 32 x 50 x 40 mm (e-Manual)
  float stall_torque_Nm;                ///< holding torque at 12 V (thesis 2.3.1)
  float max_speed_radps;                ///< top speed 306 deg/s (thesis 2.3.1)
  float no_load_speed_radps;            ///< 59 rpm at 12 V (e-Manual)
  std::int32_t position_steps;          ///< 1024 goal-position values over the range
  float position_range_rad;             ///< 300 deg
  float rad_per_step;                   ///< 300/1023 deg per step
  std::int32_t center_step;             ///< goal-position value of q = 0 (512)
  std::int32_t compliance_slope_steps;  ///< control-table default 32
  float k_s_Nm_per_rad;                 ///< eq. 4.18 gain: stall torque over the compliance slope
  float back_emf_damping_Nms_per_rad;   ///< stall torque / no-load speed (torque-speed line)
  float joint_viscous_Nms_per_rad;      ///< gearbox viscous friction (estimate, sim default)
  float joint_coulomb_Nm;               ///< gearbox Coulomb friction (estimate, sim default)
};

/// Loop rates of the three computers that run the model (thesis 3, 4.3).
struct ControlRates {
  float tm4c_hz;           ///< lower brain (servo bus) loop, 50 Hz
  float rm48_hz;           ///< motion brain (gait, IK) loop, 100 Hz
  float simulator_hz;      ///< ODE step rate, 1 kHz
  float servo_command_hz;  ///< servo goal updates, 50 Hz (thesis 4.3)
};

/// The rates of thesis 3.1.1 and 4.3, the one place they are written: the model's `rates`, the
/// chip ports' control periods and the simulator's periods are all derived from these.
inline constexpr ControlRates kControlRates{50.0f, 100.0f, 1000.0f, 50.0f};

/// The period of a loop at `rate_hz`, whole microseconds (rounded).
constexpr uint32_t period_us_from_hz(float rate_hz) {
  return static_cast<uint32_t>(1e6 / static_cast<double>(rate_hz) + 0.5);
}

static_assert(period_us_from_hz(kControlRates.tm4c_hz) == 20000U, "lower brain: 50 Hz");
static_assert(period_us_from_hz(kControlRates.rm48_hz) == 10000U, "motion brain: 100 Hz");
static_assert(period_us_from_hz(kControlRates.simulator_hz) == 1000U, "simulator: 1 kHz");

/// Defaults of the gait (chapter V); the gait controller owns their tuning.
struct GaitDefaults {
  float forward_speed_mps;  ///< nominal commanded speed v_c (thesis trials: 0.06-0.10)
  float max_speed_mps;      ///< largest commanded speed
  float step_height_m;      ///< swing height of the foot at nominal speed
  float duty_factor;        ///< alpha of eq. 5.4 (trot 0.5)
  float gait_frequency_hz;  ///< stepping frequency at nominal speed
  float ankle_gamma_rad;    ///< default gamma_i of the IK (link 4 pointing straight down)
};

/// The AutoPilot's IMU on the trunk (thesis 2.3.1): the gyro and the magnetometer share the body
/// axes; the two accelerometers sit at these points of O_b (assumed layout, docs/robot_model.md).
struct ImuMounting {
  float accel1_B_m[3];  ///< accelerometer 1 (the 9-axis part) in O_b [m]
  float accel2_B_m[3];  ///< accelerometer 2 (the separate 3-axis part) in O_b [m]
};

/// Everything constant about BlueFoot. Plain data, float32, fixed arrays; build it once.
struct RobotModel {
  // --- kinematics (Table 1, Table 9, eq. 4.1) ---
  float link_length_m[kJointsPerLeg];  ///< a1..a4 [m]
  float hip_offset_m;                  ///< nu: body centre to hip-yaw axis [m]
  float leg_angle_rad[kLegCount];      ///< sigma_i [rad]
  DhRow dh[kJointsPerLeg];             ///< Table 9
  JointLimit
      joint_limit[kJointsPerLeg];  ///< per joint j of a leg (hip yaw, lateral hip, knee, ankle)

  // --- rigid bodies (4.3): trunk, 4 links per leg (identical legs), foot sphere ---
  BoxBody trunk;                ///< in O_b; includes the four hip-yaw servos
  BoxBody link[kJointsPerLeg];  ///< link j in L_j; includes the servo of joint j+1
  FootSphere foot;
  PointMasses point_masses;  ///< eq. 5.11 decomposition of the same masses
  float total_mass_kg;       ///< trunk + 4 x (links + foot)

  // --- actuators, timing, posture ---
  ServoModel servo;
  ControlRates rates;
  float standing_q_rad[kJointsPerLeg];  ///< standing pose (same on every leg) [rad]
  float standing_height_m;              ///< trunk origin above flat ground in that pose [m]
  float gravity_mps2;                   ///< 9.81
  GaitDefaults gait;
  ImuMounting imu;
};

/// The default BlueFoot model (monocular head with Hokuyo-URG, the thesis's primary
/// configuration). Constant-initialised, no start-up code.
const RobotModel& bluefoot_default_model();

/// Sum of the rigid-body masses of `model` [kg] (trunk + 16 links + 4 feet).
float robot_body_mass_kg(const RobotModel& model);

/// Sum of the point masses of eq. 5.11 [kg]; equals robot_body_mass_kg for a consistent model.
float robot_point_mass_kg(const RobotModel& model);

}  // namespace bluefoot
