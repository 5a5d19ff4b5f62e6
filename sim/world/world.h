// The ODE world of one run: the robot built from the robot model (17 boxes: trunk + 16 links,
// the foot spheres fixed to link 4; 16 hinges on the DH axes), the servo model on every hinge,
// the terrain, contacts with Coulomb friction and ERP/CFM softness, and trunk disturbances.
#pragma once

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <ode/ode.h>

#include <Eigen/Geometry>

#include "bluefoot/robot_model/robot_model.h"
#include "world/link_frames.h"
#include "world/sticking_contact.h"
#include "world/terrain.h"

namespace bluefoot::sim {

struct PhysicsConfig {
  bool quickstep = false;    ///< dWorldQuickStep (true) or the exact dWorldStep (default)
  int iterations = 20;       ///< QuickStep iterations
  double step_s = 0.001;     ///< 1 kHz (thesis 4.3)
  double erp = 0.2;          ///< joint error reduction
  double cfm = 1e-9;         ///< joint constraint force mixing
  double friction = 0.8;     ///< Coulomb coefficient mu, robot against everything
  double contact_erp = 0.2;  ///< contact softness
  double contact_cfm = 1e-5;
  int max_contacts = 4;  ///< per geom pair
  /// Exact stepper: solve sticking foot contacts as bilateral point constraints and redo the step
  /// with LCP contacts when one did not stick (same solution, faster: sticking_contact.h).
  bool sticking_feet = true;
  /// Rotor inertia reflected through the servo gearbox, added to each link about its joint axis,
  /// kg m^2 (ODE has no joint-space armature).
  double armature_kgm2 = 0.0;
  double contact_switch_N = 0.05;  ///< a foot switch closes above this normal force, N
};

/// A push on the trunk: a force over [time, time + duration), or an impulse at `time`.
struct Disturbance {
  double time_s = 0.0;
  double duration_s = 0.0;  ///< force duration, s (impulses: ignored)
  Eigen::Vector3d force_W_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d impulse_W_Ns = Eigen::Vector3d::Zero();
  Eigen::Vector3d point_B_m = Eigen::Vector3d::Zero();  ///< where on the trunk, body frame
};

struct WorldConfig {
  PhysicsConfig physics;
  TerrainConfig terrain;
  std::vector<BoxObstacle> obstacles;
  std::vector<Disturbance> disturbances;
  double gravity_mps2 = 9.81;
};

/// Limits of a sane robot state: beyond any of them the step has diverged (a solver blow-up, a
/// push or a penetration ODE could not resolve), and the run stops (World::divergence()).
inline constexpr double kMaxBodySpeed_mps = 100.0;    ///< 20 x the servo-driven foot speed
inline constexpr double kMaxBodyRate_radps = 1000.0;  ///< 190 x the AX-12A's top speed
inline constexpr double kMaxBodyDistance_m = 1000.0;  ///< from the world origin

/// ODE reported an internal error (dError) or a failed assertion (dDebug): thrown by the handlers
/// World installs in place of ODE's abort(), and caught by World::step().
class OdeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Why the world stopped being physical, for the error the run ends with.
struct Divergence {
  bool diverged = false;
  double time_s = 0.0;  ///< simulated time of the step that failed
  std::string what;     ///< the first limit crossed, or ODE's own message
};

/// Which robot part a geom is (for contacts).
struct GeomTag {
  int leg = -1;   ///< 0..3, or -1 for the trunk
  int link = -1;  ///< 0..3 link, 4 = foot sphere, -1 trunk
};

class World {
 public:
  World(const RobotModel& model, const WorldConfig& config);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Puts the robot at trunk pose `T_WB` (body frame O_b) with joint angles `q_rad`, at rest,
  /// and sets every servo reference to its (quantised) angle.
  void place_robot(const Pose& T_WB, const std::array<double, kJointCount>& q_rad);

  /// A goal position arrives at servo `joint` (0..15): quantised to the AX-12A's steps.
  void set_goal(int joint, double q_rad);
  /// Servo power of `leg` (GPIO power switch): off leaves its joints limp.
  void set_leg_power(int leg, bool on);
  /// Torque Enable of servo `joint` (AX-12A register 24): off leaves the joint limp.
  void set_joint_enabled(int joint, bool on);

  /// One physics step of config().physics.step_s. After a step that diverged (non-finite or
  /// runaway body state, or an ODE error) the world stays as it was left and steps no more.
  void step();
  const Divergence& divergence() const { return divergence_; }
  /// What the robot, as placed, intersects: "obstacles[i]" or "terrain" for every environment
  /// geom that touches a robot geom (empty when the start is clear).
  std::vector<std::string> start_overlaps() const;
  /// The last message ODE printed through dMessage (warnings), "" if none.
  static std::string last_ode_message();

  double time_s() const { return static_cast<double>(steps_) * config_.physics.step_s; }
  int64_t steps() const { return steps_; }

  // --- truth ---
  Pose trunk_pose() const;                   ///< T_WB of O_b
  Eigen::Vector3d trunk_velocity_W() const;  ///< of O_b's origin, m/s
  Eigen::Vector3d trunk_angular_velocity_W() const;
  double q(int joint) const;
  double qd(int joint) const;
  double q_ref(int joint) const { return q_ref_[static_cast<size_t>(joint)]; }
  double tau(int joint) const { return tau_[static_cast<size_t>(joint)]; }  ///< last step, N m
  bool foot_contact(int leg) const { return foot_contact_[static_cast<size_t>(leg)]; }
  Eigen::Vector3d foot_force_W(int leg) const { return foot_force_[static_cast<size_t>(leg)]; }
  Eigen::Vector3d total_contact_force_W() const { return total_force_; }
  int contact_count() const { return contact_count_; }
  /// Steps solved with sticking feet, and steps redone with LCP contacts because a foot slipped
  /// or lifted off (sticking_contact.h).
  int64_t sticking_steps() const { return sticking_steps_; }
  int64_t redone_steps() const { return redone_steps_; }

  const Terrain& terrain() const { return *terrain_; }
  const RobotModel& model() const { return model_; }
  const WorldConfig& config() const { return config_; }
  dSpaceID environment_space() const { return env_space_; }
  dBodyID trunk_body() const { return trunk_; }
  dBodyID link_body(int leg, int link) const {
    return links_[static_cast<size_t>(leg)][static_cast<size_t>(link)];
  }
  dWorldID ode_world() const { return world_; }

 private:
  static void near_callback(void* data, dGeomID a, dGeomID b);
  void collide_pair(dGeomID a, dGeomID b);
  void build_robot();
  void build_trunk();
  void build_link_masses();
  void build_leg(int leg, const LinkFrames& frames);
  void step_quick();            // dWorldQuickStep with LCP contacts
  void step_exact();            // dWorldStep, sticking feet redone with LCP contacts if one slipped
  void finish_servo_torques();  // tau_ = friction + the motor row's solved torque
  void check_divergence();      // the limits above, on every body
  void step_unchecked();        // step() without the guard
  void apply_servos();
  void apply_disturbances();
  void gather_contacts();
  void create_contact_joints(bool sticking);
  bool check_stuck_feet();

  const RobotModel& model_;
  WorldConfig config_;
  dWorldID world_ = nullptr;
  dSpaceID space_ = nullptr;      // the robot's geoms
  dSpaceID env_space_ = nullptr;  // terrain and obstacles
  dJointGroupID contact_group_ = nullptr;
  std::unique_ptr<Terrain> terrain_;

  dBodyID trunk_ = nullptr;
  std::array<std::array<dBodyID, kJointsPerLeg>, kLegCount> links_{};
  std::array<dJointID, kJointCount> hinges_{};
  std::vector<dGeomID> robot_geoms_;
  std::vector<dBodyID> bodies_;  // trunk and links, for saving the state before a step
  std::array<GeomTag, 1 + kJointCount + kLegCount> tags_{};
  Eigen::Vector3d trunk_com_B_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d link_com_L_[kJointsPerLeg];         // link 4's includes the foot
  double link_mass_kg_[kJointsPerLeg] = {};           // link 4's includes the foot
  Eigen::Matrix3d link_inertia_kgm2_[kJointsPerLeg];  // about the COM, link frame

  std::array<double, kJointCount> q_ref_{};
  std::array<double, kJointCount> tau_{};
  std::array<bool, kLegCount> leg_power_{};
  std::array<bool, kJointCount> joint_enabled_{};

  // Contacts of the current step (feedback read after the step).
  struct ContactRecord {
    int leg;  // -1: trunk or link of no foot
    bool foot;
    dJointID joint;
    dContact contact;  // as dCollide gave it, surface set
    dBodyID body;      // the robot's body (body 1)
    bool sticking;     // the joint is a sticking ball (sticking_contact.h)
  };
  std::vector<ContactRecord> contacts_;
  std::vector<BodyState> saved_;
  int64_t sticking_steps_ = 0;
  int64_t redone_steps_ = 0;
  // Per leg, steps left before its foot may stick again after it failed the check.
  std::array<int, kLegCount> stick_backoff_{};
  std::vector<dJointFeedback> contact_fb_;
  std::array<bool, kLegCount> foot_contact_{};
  std::array<Eigen::Vector3d, kLegCount> foot_force_{};
  std::array<Eigen::Vector3d, kLegCount> foot_force_prev_{};  // the step before
  std::array<Eigen::Vector3d, kLegCount> predicted_force_{};  // used by a sticking foot
  Eigen::Vector3d total_force_ = Eigen::Vector3d::Zero();
  int contact_count_ = 0;
  int64_t steps_ = 0;
  Divergence divergence_;
};

}  // namespace bluefoot::sim
