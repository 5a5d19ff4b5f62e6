// Foot contacts as bilateral point constraints while they stick (a speed-up of the exact stepper
// that keeps its solution; docs/simulator.md "Stepper").
//
// ODE's exact dWorldStep solves the whole robot as one Dantzig LCP. With only unbounded rows
// (16 hinges x 5, 16 servo rows) it factorises the matrix once; every bounded row (a contact's
// normal and its two friction rows, 12 for four feet) is then added one at a time, and those 12
// rows cost as much as the other 96 together (bench sim). A foot that sticks has a positive
// normal force and its friction inside the pyramid, so its three rows are equalities: solving them
// as a ball joint at the contact point (three unbounded rows on the contact point's velocity,
// with the contact's ERP/CFM) gives the same solution. Whether it stuck is checked after the step
// from the joint's force; if any foot did not (lift-off, slip), the step is redone from the saved
// state with ODE's contact joints, so the result is always the LCP's.
#pragma once

#include <array>
#include <vector>

#include <ode/ode.h>

namespace bluefoot::sim {

/// Everything dWorldStep changes on a body: pose, velocities and the accumulated force/torque.
struct BodyState {
  dBodyID body = nullptr;
  std::array<dReal, 3> pos{};
  std::array<dReal, 4> quat{};
  std::array<dReal, 3> lin_vel{};
  std::array<dReal, 3> ang_vel{};
  std::array<dReal, 3> force{};
  std::array<dReal, 3> torque{};
};

/// Saves the state of `bodies` into `out` (resized).
void save_bodies(const std::vector<dBodyID>& bodies, std::vector<BodyState>& out);
/// Puts every saved body back as it was.
void restore_bodies(const std::vector<BodyState>& saved);

/// True when force `f_N` on the robot (world frame) at a contact of unit normal `n` (into the
/// robot) is one the LCP contact could give: normal part >= 0 and each tangential part, along
/// ODE's own friction directions dPlaneSpace(n) (dContactApprox1's pyramid), at most mu times it.
bool inside_friction_pyramid(const dReal n[3], const dReal f_N[3], double mu);

/// Creates the ball joint that stands for a sticking contact `c` between `foot` and the world.
/// The contact's normal row (ERP, CFM, depth) is reproduced exactly; the tangential rows get the
/// same CFM, whose velocity error cfm * lambda is cancelled with the last step's tangential force
/// `f_prev_N` (ODE's friction rows have the world's CFM, see world.cpp).
dJointID create_sticking_joint(dWorldID world, dJointGroupID group, dBodyID foot,
                               const dContactGeom& c, double erp, double cfm, double world_cfm,
                               double step_s, const dReal f_prev_N[3]);

}  // namespace bluefoot::sim
