#include "world/world.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "world/servo_model.h"

namespace bluefoot::sim {

namespace {

constexpr unsigned long kRobotCategory = 1;
constexpr unsigned long kEnvCategory = 2;
constexpr size_t kMaxContactJoints = 256;  // per step; more is counted, not simulated
// A foot that failed the sticking check (it slipped or lifted off) has plain LCP contacts for this
// many steps before it may stick again, so that a sliding foot does not cost two solves a step.
constexpr int kStickBackoffSteps = 20;
// A sticking foot is accepted only if its force is within this of the predicted one that cancelled
// the tangential CFM: the velocity error left is (contact CFM - world CFM) times it, 1e-8 m/s, the
// size of the LCP friction rows' own CFM error (1e-9 x force) at 10 N.
constexpr double kStickForceToleranceN = 1e-3;

// ODE's error and debug handlers abort() the process after printing; its message handler only
// prints. Ours throw OdeFailure (caught in World::step, which ends the run with an error) and
// keep the last warning for the error message.
std::string& last_message() {
  static std::string m;
  return m;
}

std::string format_ode(int num, const char* msg, va_list ap) {
  char buf[512];
  std::vsnprintf(buf, sizeof buf, msg, ap);
  return "ODE " + std::to_string(num) + ": " + buf;
}

[[noreturn]] void on_ode_error(int num, const char* msg, va_list ap) {
  throw OdeFailure("ODE error " + format_ode(num, msg, ap));
}

[[noreturn]] void on_ode_debug(int num, const char* msg, va_list ap) {
  throw OdeFailure("ODE internal error (assertion) " + format_ode(num, msg, ap));
}

void on_ode_message(int num, const char* msg, va_list ap) {
  last_message() = format_ode(num, msg, ap);
}

void ensure_ode_initialised() {
  static const bool once = [] {
    dInitODE2(0);
    dSetErrorHandler(&on_ode_error);
    dSetDebugHandler(&on_ode_debug);
    dSetMessageHandler(&on_ode_message);
    return true;
  }();
  (void)once;
}

std::string vec_text(const dReal* v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3g, %.3g, %.3g)", static_cast<double>(v[0]),
                static_cast<double>(v[1]), static_cast<double>(v[2]));
  return buf;
}

Eigen::Vector3d vec3(const float v[3]) {
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Vector3d vec3(const dReal* v) {
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

void set_body_pose(dBodyID body, const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  dMatrix3 m;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      m[r * 4 + c] = R(r, c);
    }
    m[r * 4 + 3] = 0.0;
  }
  dBodySetRotation(body, m);
  dBodySetPosition(body, p.x(), p.y(), p.z());
  dBodySetLinearVel(body, 0, 0, 0);
  dBodySetAngularVel(body, 0, 0, 0);
}

Eigen::Matrix3d body_rotation(dBodyID body) {
  const dReal* m = dBodyGetRotation(body);
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      R(r, c) = m[r * 4 + c];
    }
  }
  return R;
}

// Parallel-axis shift of an inertia about a COM by offset d (kg m^2).
Eigen::Matrix3d shifted(const Eigen::Matrix3d& I, double m, const Eigen::Vector3d& d) {
  return I + m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

void set_mass(dBodyID body, double m, const Eigen::Matrix3d& I) {
  dMass mass;
  // About the COM, which is the body origin (ODE requires it there: dMassCheck, docs/simulator.md).
  dMassSetParameters(&mass, m, 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
  dBodySetMass(body, &mass);
}

}  // namespace

World::World(const RobotModel& model, const WorldConfig& config) : model_(model), config_(config) {
  ensure_ode_initialised();
  // QuickStep reorders its constraints with ODE's own generator: seed it per world so that
  // every run (and every world in one process) starts from the same state.
  dRandSetSeed(0);
  world_ = dWorldCreate();
  dWorldSetGravity(world_, 0, 0, -config_.gravity_mps2);
  dWorldSetERP(world_, config_.physics.erp);
  dWorldSetCFM(world_, config_.physics.cfm);
  dWorldSetQuickStepNumIterations(world_, config_.physics.iterations);
  dWorldSetAutoDisableFlag(world_, 0);
  space_ = dSimpleSpaceCreate(nullptr);
  env_space_ = dSimpleSpaceCreate(nullptr);
  contact_group_ = dJointGroupCreate(0);
  terrain_ = std::make_unique<Terrain>(env_space_, config_.terrain, config_.obstacles);
  for (dGeomID g : terrain_->geoms()) {
    dGeomSetCategoryBits(g, kEnvCategory);
    dGeomSetCollideBits(g, kRobotCategory);
  }
  contact_fb_.resize(kMaxContactJoints);
  contacts_.reserve(kMaxContactJoints);
  leg_power_.fill(true);
  foot_force_.fill(Eigen::Vector3d::Zero());
  foot_force_prev_.fill(Eigen::Vector3d::Zero());
  predicted_force_.fill(Eigen::Vector3d::Zero());
  joint_enabled_.fill(true);
  build_robot();
}

World::~World() {
  terrain_.reset();  // its geoms go before the space that holds them
  dJointGroupDestroy(contact_group_);
  dSpaceDestroy(space_);  // destroys the robot geoms (cleanup mode on by default)
  dSpaceDestroy(env_space_);
  dWorldDestroy(world_);
}

void World::build_robot() {
  // Everything is created in the zero pose (T_WB = identity, q = 0) so that every hinge's zero
  // angle is the model's joint zero (docs/simulator.md); place_robot() moves the bodies afterwards.
  const std::array<double, kJointCount> zero{};
  const LinkFrames frames = link_frames(model_, Pose::Identity(), zero);
  build_trunk();
  build_link_masses();
  for (int leg = 0; leg < kLegCount; ++leg) {
    build_leg(leg, frames);
  }
  for (dGeomID g : robot_geoms_) {
    dGeomSetCategoryBits(g, kRobotCategory);
    dGeomSetCollideBits(g, kEnvCategory);
  }
}

void World::build_trunk() {
  // Trunk: the body origin at the COM, the box offset from it.
  trunk_ = dBodyCreate(world_);
  trunk_com_B_ = vec3(model_.trunk.com_m);
  set_mass(trunk_, model_.trunk.mass_kg, vec3(model_.trunk.inertia_kgm2).asDiagonal());
  set_body_pose(trunk_, Eigen::Matrix3d::Identity(), trunk_com_B_);
  bodies_.push_back(trunk_);
  tags_[0] = GeomTag{-1, -1};
  dGeomID tg =
      dCreateBox(space_, model_.trunk.size_m[0], model_.trunk.size_m[1], model_.trunk.size_m[2]);
  dGeomSetBody(tg, trunk_);
  const Eigen::Vector3d toff = vec3(model_.trunk.box_center_m) - trunk_com_B_;
  dGeomSetOffsetPosition(tg, toff.x(), toff.y(), toff.z());
  dGeomSetData(tg, &tags_[0]);
  robot_geoms_.push_back(tg);
}

void World::build_link_masses() {
  // The foot sphere is rigidly part of link 4: one body with the combined mass and COM.
  for (int j = 0; j < kJointsPerLeg; ++j) {
    link_com_L_[j] = vec3(model_.link[j].com_m);
    link_mass_kg_[j] = model_.link[j].mass_kg;
    link_inertia_kgm2_[j] = vec3(model_.link[j].inertia_kgm2).asDiagonal();
  }
  const int last = kJointsPerLeg - 1;
  const double ml = model_.link[last].mass_kg;
  const double mf = model_.foot.mass_kg;
  const Eigen::Vector3d foot_c = vec3(model_.foot.center_m);
  const Eigen::Vector3d c4 = (ml * link_com_L_[last] + mf * foot_c) / (ml + mf);
  link_inertia_kgm2_[last] =
      shifted(link_inertia_kgm2_[last], ml, link_com_L_[last] - c4) +
      shifted(model_.foot.inertia_kgm2 * Eigen::Matrix3d::Identity(), mf, foot_c - c4);
  link_com_L_[last] = c4;
  link_mass_kg_[last] = ml + mf;
}

void World::build_leg(int leg, const LinkFrames& frames) {
  const int last = kJointsPerLeg - 1;
  const Eigen::Vector3d foot_c = vec3(model_.foot.center_m);
  for (int j = 0; j < kJointsPerLeg; ++j) {
    const Pose& L = frames.T_WL[static_cast<size_t>(leg)][static_cast<size_t>(j)];
    dBodyID b = dBodyCreate(world_);
    links_[static_cast<size_t>(leg)][static_cast<size_t>(j)] = b;
    bodies_.push_back(b);
    const BoxBody& box = model_.link[j];
    Eigen::Matrix3d I = link_inertia_kgm2_[j];
    I(2, 2) += config_.physics.armature_kgm2;
    set_mass(b, link_mass_kg_[j], I);
    set_body_pose(b, L.rotation(), L * link_com_L_[j]);
    GeomTag& tag = tags_[static_cast<size_t>(1 + leg * kJointsPerLeg + j)];
    tag = GeomTag{leg, j};
    dGeomID g = dCreateBox(space_, box.size_m[0], box.size_m[1], box.size_m[2]);
    dGeomSetBody(g, b);
    const Eigen::Vector3d off = vec3(box.box_center_m) - link_com_L_[j];
    dGeomSetOffsetPosition(g, off.x(), off.y(), off.z());
    dGeomSetData(g, &tag);
    robot_geoms_.push_back(g);
    if (j == last) {
      GeomTag& ft = tags_[static_cast<size_t>(1 + kJointCount + leg)];
      ft = GeomTag{leg, kJointsPerLeg};
      dGeomID s = dCreateSphere(space_, model_.foot.radius_m);
      dGeomSetBody(s, b);
      const Eigen::Vector3d so = foot_c - link_com_L_[last];
      dGeomSetOffsetPosition(s, so.x(), so.y(), so.z());
      dGeomSetData(s, &ft);
      robot_geoms_.push_back(s);
    }
    // Joint j on the axis z of L_j through its origin; body 1 = the distal link, so a
    // positive hinge angle is a positive DH joint angle.
    const size_t k = static_cast<size_t>(leg * kJointsPerLeg + j);
    dJointID h = dJointCreateHinge(world_, nullptr);
    dBodyID parent =
        (j == 0) ? trunk_ : links_[static_cast<size_t>(leg)][static_cast<size_t>(j - 1)];
    dJointAttach(h, b, parent);
    const Eigen::Vector3d a = L.translation();
    const Eigen::Vector3d z = L.rotation().col(2);
    dJointSetHingeAnchor(h, a.x(), a.y(), a.z());
    dJointSetHingeAxis(h, z.x(), z.y(), z.z());
    const JointLimit& lim = model_.joint_limit[j];
    dJointSetHingeParam(h, dParamLoStop, lim.min_rad);
    dJointSetHingeParam(h, dParamHiStop, lim.max_rad);
    hinges_[k] = h;
  }
}

void World::place_robot(const Pose& T_WB, const std::array<double, kJointCount>& q_rad) {
  set_body_pose(trunk_, T_WB.rotation(), T_WB * trunk_com_B_);
  const LinkFrames frames = link_frames(model_, T_WB, q_rad);
  for (int leg = 0; leg < kLegCount; ++leg) {
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const Pose& L = frames.T_WL[static_cast<size_t>(leg)][static_cast<size_t>(j)];
      set_body_pose(links_[static_cast<size_t>(leg)][static_cast<size_t>(j)], L.rotation(),
                    L * link_com_L_[j]);
    }
  }
  for (int k = 0; k < kJointCount; ++k) {
    set_goal(k, q_rad[static_cast<size_t>(k)]);
  }
}

void World::set_goal(int joint, double q_rad) {
  if (joint < 0 || joint >= kJointCount) {
    return;
  }
  q_ref_[static_cast<size_t>(joint)] = servo_quantise_rad(model_.servo, q_rad);
}

void World::set_joint_enabled(int joint, bool on) {
  if (joint >= 0 && joint < kJointCount) {
    joint_enabled_[static_cast<size_t>(joint)] = on;
  }
}

void World::set_leg_power(int leg, bool on) {
  if (leg >= 0 && leg < kLegCount) {
    leg_power_[static_cast<size_t>(leg)] = on;
  }
}

double World::q(int joint) const {
  return dJointGetHingeAngle(hinges_[static_cast<size_t>(joint)]);
}

double World::qd(int joint) const {
  return dJointGetHingeAngleRate(hinges_[static_cast<size_t>(joint)]);
}

Pose World::trunk_pose() const {
  Pose T = Pose::Identity();
  T.linear() = body_rotation(trunk_);
  T.translation() = vec3(dBodyGetPosition(trunk_)) - T.linear() * trunk_com_B_;
  return T;
}

Eigen::Vector3d World::trunk_velocity_W() const {
  const Pose T = trunk_pose();
  dVector3 v;
  dBodyGetPointVel(trunk_, T.translation().x(), T.translation().y(), T.translation().z(), v);
  return vec3(v);
}

Eigen::Vector3d World::trunk_angular_velocity_W() const {
  return vec3(dBodyGetAngularVel(trunk_));
}

namespace {
constexpr double kNearStop_rad = 0.02;  // a joint this close to its stop may touch it in a step
}  // namespace

void World::apply_servos() {
  const ServoModel& s = model_.servo;
  for (int k = 0; k < kJointCount; ++k) {
    dJointID h = hinges_[static_cast<size_t>(k)];
    const bool on = leg_power_[static_cast<size_t>(k / kJointsPerLeg)] &&
                    joint_enabled_[static_cast<size_t>(k)];
    const ServoMotorCommand c = servo_motor_command(
        s, q_ref_[static_cast<size_t>(k)], dJointGetHingeAngle(h), dJointGetHingeAngleRate(h), on);
    dJointSetHingeParam(h, dParamVel, c.target_velocity_radps);
    // At a hinge stop ODE folds the motor into the limit's row; an unbounded motor there makes
    // the LCP singular (measured: a collapsed robot whose servos are switched on diverges in
    // its next step), so the row keeps its stall-torque bound near a stop.
    const double q = dJointGetHingeAngle(h);
    const bool near_stop = q <= dJointGetHingeParam(h, dParamLoStop) + kNearStop_rad ||
                           q >= dJointGetHingeParam(h, dParamHiStop) - kNearStop_rad;
    dJointSetHingeParam(h, dParamFMax,
                        near_stop && c.max_torque_Nm > static_cast<double>(s.stall_torque_Nm)
                            ? static_cast<double>(s.stall_torque_Nm)
                            : c.max_torque_Nm);
    dJointSetHingeParam(h, dParamCFM, c.cfm);
    dJointAddHingeTorque(h, c.friction_torque_Nm);
    // The friction part of the joint torque now; finish_servo_torques() adds the motor row's
    // torque once the step has solved it.
    tau_[static_cast<size_t>(k)] = c.friction_torque_Nm;
  }
}

void World::apply_disturbances() {
  const double t = time_s();
  const double dt = config_.physics.step_s;
  const Pose T = trunk_pose();
  for (const Disturbance& d : config_.disturbances) {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    if (d.duration_s > 0.0 && t >= d.time_s && t < d.time_s + d.duration_s) {
      f += d.force_W_N;
    }
    if (t >= d.time_s && t < d.time_s + dt - 1e-12) {
      f += d.impulse_W_Ns / dt;  // the impulse spread over one step
    }
    if (f.squaredNorm() > 0.0) {
      const Eigen::Vector3d p = T * d.point_B_m;
      dBodyAddForceAtPos(trunk_, f.x(), f.y(), f.z(), p.x(), p.y(), p.z());
    }
  }
}

void World::near_callback(void* data, dGeomID a, dGeomID b) {
  World* w = static_cast<World*>(data);
  if (dGeomIsSpace(a) || dGeomIsSpace(b)) {
    dSpaceCollide2(a, b, data, &World::near_callback);
    return;
  }
  w->collide_pair(a, b);
}

void World::collide_pair(dGeomID a, dGeomID b) {
  // Robot geoms always come first (body 1), so the feedback's f1 is the force on the robot.
  if (dGeomGetBody(a) == nullptr) {
    std::swap(a, b);
  }
  if (dGeomGetBody(a) == nullptr) {
    return;
  }
  constexpr int kMax = 8;
  dContact contact[kMax];
  const int max_n = std::min(kMax, config_.physics.max_contacts);
  const int n = dCollide(a, b, max_n, &contact[0].geom, sizeof(dContact));
  const GeomTag* tag = static_cast<const GeomTag*>(dGeomGetData(a));
  for (int i = 0; i < n; ++i) {
    ++contact_count_;
    if (contacts_.size() >= kMaxContactJoints) {
      continue;
    }
    dContact& c = contact[i];
    c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    c.surface.mu = config_.physics.friction;
    c.surface.soft_erp = config_.physics.contact_erp;
    c.surface.soft_cfm = config_.physics.contact_cfm;
    const bool foot = tag != nullptr && tag->link == kJointsPerLeg;
    // Robot geoms collide only with the environment (category bits), whose geoms have no body.
    contacts_.push_back(
        ContactRecord{tag != nullptr ? tag->leg : -1, foot, nullptr, c, dGeomGetBody(a), false});
  }
}

void World::create_contact_joints(bool sticking) {
  for (size_t i = 0; i < contacts_.size(); ++i) {
    ContactRecord& r = contacts_[i];
    // Only a foot that was already in contact: its last force cancels the tangential CFM (at
    // touchdown the LCP takes the first step).
    r.sticking = sticking && r.foot && r.leg >= 0 && foot_contact_[static_cast<size_t>(r.leg)] &&
                 stick_backoff_[static_cast<size_t>(r.leg)] == 0;
    if (r.sticking) {
      // Predicted force, extrapolated from the last two steps (the last force if the foot was
      // not in contact the step before).
      const size_t leg = static_cast<size_t>(r.leg);
      const Eigen::Vector3d f =
          foot_force_prev_[leg].isZero()
              ? foot_force_[leg]
              : Eigen::Vector3d(2.0 * foot_force_[leg] - foot_force_prev_[leg]);
      predicted_force_[leg] = f;
      const dReal f_prev[3] = {f.x(), f.y(), f.z()};
      r.joint = create_sticking_joint(world_, contact_group_, r.body, r.contact.geom,
                                      config_.physics.contact_erp, config_.physics.contact_cfm,
                                      config_.physics.cfm, config_.physics.step_s, f_prev);
    } else {
      r.joint = dJointCreateContact(world_, contact_group_, &r.contact);
      dJointAttach(r.joint, r.body, nullptr);
    }
    dJointSetFeedback(r.joint, &contact_fb_[i]);
  }
}

bool World::check_stuck_feet() {
  bool all = true;
  for (size_t i = 0; i < contacts_.size(); ++i) {
    const ContactRecord& r = contacts_[i];
    if (!r.sticking) {
      continue;
    }
    const Eigen::Vector3d f = vec3(contact_fb_[i].f1);
    if (!inside_friction_pyramid(r.contact.geom.normal, contact_fb_[i].f1,
                                 config_.physics.friction) ||
        (f - predicted_force_[static_cast<size_t>(r.leg)]).norm() > kStickForceToleranceN) {
      stick_backoff_[static_cast<size_t>(r.leg)] = kStickBackoffSteps;
      all = false;
    }
  }
  return all;
}

void World::gather_contacts() {
  foot_contact_.fill(false);
  foot_force_prev_ = foot_force_;
  for (auto& f : foot_force_) {
    f.setZero();
  }
  total_force_.setZero();
  for (size_t i = 0; i < contacts_.size(); ++i) {
    const Eigen::Vector3d f = vec3(contact_fb_[i].f1);
    total_force_ += f;
    const ContactRecord& r = contacts_[i];
    if (r.foot && r.leg >= 0) {
      foot_force_[static_cast<size_t>(r.leg)] += f;
    }
  }
  for (int leg = 0; leg < kLegCount; ++leg) {
    foot_contact_[static_cast<size_t>(leg)] =
        foot_force_[static_cast<size_t>(leg)].norm() > config_.physics.contact_switch_N;
  }
}

std::string World::last_ode_message() {
  return last_message();
}

void World::check_divergence() {
  for (size_t i = 0; i < bodies_.size(); ++i) {
    const dReal* p = dBodyGetPosition(bodies_[i]);
    const dReal* v = dBodyGetLinearVel(bodies_[i]);
    const dReal* w = dBodyGetAngularVel(bodies_[i]);
    const char* part = i == 0 ? "trunk" : "link";
    std::string what;
    const Eigen::Vector3d pv = vec3(p), vv = vec3(v), wv = vec3(w);
    if (!pv.allFinite() || !vv.allFinite() || !wv.allFinite()) {
      what = std::string(part) + " state is not finite: position " + vec_text(p) + " m, velocity " +
             vec_text(v) + " m/s";
    } else if (vv.norm() > kMaxBodySpeed_mps) {
      what = std::string(part) + " speed " + std::to_string(vv.norm()) + " m/s (limit " +
             std::to_string(kMaxBodySpeed_mps) + ")";
    } else if (wv.norm() > kMaxBodyRate_radps) {
      what = std::string(part) + " rotation rate " + std::to_string(wv.norm()) + " rad/s (limit " +
             std::to_string(kMaxBodyRate_radps) + ")";
    } else if (pv.norm() > kMaxBodyDistance_m) {
      what = std::string(part) + " " + std::to_string(pv.norm()) + " m from the origin (limit " +
             std::to_string(kMaxBodyDistance_m) + ")";
    }
    if (!what.empty()) {
      divergence_ = Divergence{true, time_s(), what};
      return;
    }
  }
}

std::vector<std::string> World::start_overlaps() const {
  std::vector<std::string> out;
  const std::vector<dGeomID>& env = terrain_->geoms();
  const size_t first_obstacle = env.size() - config_.obstacles.size();
  for (size_t i = 0; i < env.size(); ++i) {
    for (dGeomID g : robot_geoms_) {
      dContactGeom c;
      if (dCollide(g, env[i], 1, &c, sizeof(dContactGeom)) > 0) {
        out.push_back(i >= first_obstacle ? "obstacles[" + std::to_string(i - first_obstacle) + "]"
                                          : std::string("terrain"));
        break;
      }
    }
  }
  return out;
}

void World::step() {
  if (divergence_.diverged) {
    return;
  }
  try {
    step_unchecked();
  } catch (const OdeFailure& e) {
    dJointGroupEmpty(contact_group_);
    divergence_ = Divergence{true, time_s(), e.what()};
    return;
  }
  check_divergence();
}

void World::step_unchecked() {
  apply_servos();
  apply_disturbances();
  contacts_.clear();
  contact_count_ = 0;
  dSpaceCollide2(reinterpret_cast<dGeomID>(space_), reinterpret_cast<dGeomID>(env_space_), this,
                 &World::near_callback);
  if (config_.physics.quickstep) {
    step_quick();
  } else {
    step_exact();
  }
  gather_contacts();
  finish_servo_torques();
  dJointGroupEmpty(contact_group_);
  ++steps_;
}

void World::step_quick() {
  create_contact_joints(false);
  dWorldQuickStep(world_, config_.physics.step_s);
}

void World::step_exact() {
  for (int& b : stick_backoff_) {
    b = std::max(0, b - 1);
  }
  // (With a contact ERP of 0 the ball's anchor offset could not carry the CFM correction.)
  const bool enabled = config_.physics.sticking_feet && config_.physics.contact_erp > 0.0;
  create_contact_joints(enabled);
  bool sticking = false;
  for (const ContactRecord& r : contacts_) {
    sticking = sticking || r.sticking;
  }
  if (sticking) {
    save_bodies(bodies_, saved_);
  }
  dWorldStep(world_, config_.physics.step_s);
  if (!sticking) {
    return;
  }
  if (check_stuck_feet()) {
    ++sticking_steps_;
    return;
  }
  // A foot slipped or lifted off: the LCP decides, from the same state and forces.
  restore_bodies(saved_);
  dJointGroupEmpty(contact_group_);
  create_contact_joints(false);
  dWorldStep(world_, config_.physics.step_s);
  ++redone_steps_;
}

void World::finish_servo_torques() {
  // The motor row's torque after the step: b (v* - qdot_new), within its force limit
  // (servo_model.h), added to the friction torque apply_servos() stored.
  const ServoModel& s = model_.servo;
  for (int k = 0; k < kJointCount; ++k) {
    dJointID h = hinges_[static_cast<size_t>(k)];
    const double v = dJointGetHingeParam(h, dParamVel);
    const double fmax = dJointGetHingeParam(h, dParamFMax);
    const double motor = std::clamp(
        servo_line_damping_Nms_per_rad(s) * (v - dJointGetHingeAngleRate(h)), -fmax, fmax);
    tau_[static_cast<size_t>(k)] += motor;
  }
}

}  // namespace bluefoot::sim
