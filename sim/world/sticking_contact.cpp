#include "world/sticking_contact.h"

#include <cmath>

namespace bluefoot::sim {

void save_bodies(const std::vector<dBodyID>& bodies, std::vector<BodyState>& out) {
  out.resize(bodies.size());
  for (size_t i = 0; i < bodies.size(); ++i) {
    BodyState& s = out[i];
    s.body = bodies[i];
    const dReal* p = dBodyGetPosition(s.body);
    const dReal* q = dBodyGetQuaternion(s.body);
    const dReal* v = dBodyGetLinearVel(s.body);
    const dReal* w = dBodyGetAngularVel(s.body);
    const dReal* f = dBodyGetForce(s.body);
    const dReal* t = dBodyGetTorque(s.body);
    for (int k = 0; k < 3; ++k) {
      s.pos[k] = p[k];
      s.lin_vel[k] = v[k];
      s.ang_vel[k] = w[k];
      s.force[k] = f[k];
      s.torque[k] = t[k];
    }
    for (int k = 0; k < 4; ++k) {
      s.quat[k] = q[k];
    }
  }
}

void restore_bodies(const std::vector<BodyState>& saved) {
  for (const BodyState& s : saved) {
    dBodySetPosition(s.body, s.pos[0], s.pos[1], s.pos[2]);
    dBodySetQuaternion(s.body, s.quat.data());
    dBodySetLinearVel(s.body, s.lin_vel[0], s.lin_vel[1], s.lin_vel[2]);
    dBodySetAngularVel(s.body, s.ang_vel[0], s.ang_vel[1], s.ang_vel[2]);
    dBodySetForce(s.body, s.force[0], s.force[1], s.force[2]);
    dBodySetTorque(s.body, s.torque[0], s.torque[1], s.torque[2]);
  }
}

bool inside_friction_pyramid(const dReal n[3], const dReal f_N[3], double mu) {
  const dReal fn = n[0] * f_N[0] + n[1] * f_N[1] + n[2] * f_N[2];
  if (!(fn >= 0.0)) {
    return false;  // pulling on the ground (or NaN): the LCP would have let go
  }
  dVector3 nn = {n[0], n[1], n[2], 0};
  dVector3 t1, t2;
  dPlaneSpace(nn, t1, t2);
  const dReal ft1 = t1[0] * f_N[0] + t1[1] * f_N[1] + t1[2] * f_N[2];
  const dReal ft2 = t2[0] * f_N[0] + t2[1] * f_N[1] + t2[2] * f_N[2];
  return std::fabs(ft1) <= mu * fn && std::fabs(ft2) <= mu * fn;
}

dJointID create_sticking_joint(dWorldID world, dJointGroupID group, dBodyID foot,
                               const dContactGeom& c, double erp, double cfm, double world_cfm,
                               double step_s, const dReal f_prev_N[3]) {
  dJointID j = dJointCreateBall(world, group);
  dJointAttach(j, foot, nullptr);
  // Anchor 1 on the foot at the contact point; anchor 2 in the world, depth along the normal:
  // the ball's correction ERP (a2 - a1) / dt is then the contact row's ERP depth / dt along n.
  dJointSetBallAnchor(j, c.pos[0], c.pos[1], c.pos[2]);
  // The velocity error of a row with CFM is cfm * lambda (ODE's solver); the friction rows of the
  // contact have the world's CFM, so the tangential excess is cancelled with last step's force,
  // as an offset of anchor 2 that the ERP turns into exactly that velocity.
  const dReal* n = c.normal;
  const dReal fn = n[0] * f_prev_N[0] + n[1] * f_prev_N[1] + n[2] * f_prev_N[2];
  const double gain = (cfm - world_cfm) * step_s / erp;
  dReal a2[3];
  for (int k = 0; k < 3; ++k) {
    const dReal ft = f_prev_N[k] - fn * n[k];
    a2[k] = c.pos[k] + c.depth * n[k] + gain * ft;
  }
  dJointSetBallAnchor2(j, a2[0], a2[1], a2[2]);
  dJointSetBallParam(j, dParamERP, erp);
  dJointSetBallParam(j, dParamCFM, cfm);
  return j;
}

}  // namespace bluefoot::sim
