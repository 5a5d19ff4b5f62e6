#include "world/sticking_contact.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "run/simulation.h"

namespace bluefoot::sim {
namespace {

TEST(StickingContact, FrictionPyramidIsOdesApprox1) {
  const dReal n[3] = {0, 0, 1};
  dVector3 nn = {0, 0, 1, 0};
  dVector3 t1, t2;
  dPlaneSpace(nn, t1, t2);
  const double mu = 0.8;
  const dReal inside[3] = {0.79 * t1[0], 0.79 * t1[1], 1.0};
  const dReal outside[3] = {0.81 * t2[0], 0.81 * t2[1], 1.0};
  const dReal pulling[3] = {0, 0, -0.01};
  const dReal nan_force[3] = {0, 0, std::nan("")};
  EXPECT_TRUE(inside_friction_pyramid(n, inside, mu));
  EXPECT_FALSE(inside_friction_pyramid(n, outside, mu));
  EXPECT_FALSE(inside_friction_pyramid(n, pulling, mu));
  EXPECT_FALSE(inside_friction_pyramid(n, nan_force, mu));
  // A pyramid, not a cone: along the diagonal both parts may reach mu fn.
  const dReal diagonal[3] = {0.79 * (t1[0] + t2[0]), 0.79 * (t1[1] + t2[1]), 1.0};
  EXPECT_TRUE(inside_friction_pyramid(n, diagonal, mu));
}

struct Deviation {
  double position_m = 0.0;
  double joint_rad = 0.0;
  double force_N = 0.0;
  double final_force_N = 0.0;  // at the last step
};

// Runs `s` with sticking feet and with ODE's LCP contacts on every step, side by side.
Deviation compare_with_lcp_contacts(Scenario s, int steps, std::unique_ptr<Simulation>& a,
                                    std::unique_ptr<Simulation>& b) {
  RunOptions o;
  o.sensors = false;
  o.publish = false;
  s.world.physics.sticking_feet = true;
  a = std::make_unique<Simulation>(s, o);
  s.world.physics.sticking_feet = false;
  b = std::make_unique<Simulation>(s, o);
  Deviation d;
  for (int i = 0; i < steps; ++i) {
    a->step();
    b->step();
    const World& wa = a->world();
    const World& wb = b->world();
    d.position_m = std::max(d.position_m,
                            (wa.trunk_pose().translation() - wb.trunk_pose().translation()).norm());
    for (int k = 0; k < kJointCount; ++k) {
      d.joint_rad = std::max(d.joint_rad, std::fabs(wa.q(k) - wb.q(k)));
    }
    const double df = (wa.total_contact_force_W() - wb.total_contact_force_W()).norm();
    d.force_N = std::max(d.force_N, df);
    d.final_force_N = df;
  }
  return d;
}

Scenario slope() {
  return load_scenario(std::string(BLUEFOOT_SCENARIO_DIR) + "/stand_slope10.yaml");
}

// Sit, stand up through the IK and hold on the 10 deg slope: the feet stick (mu 0.8). The
// sticking solution is the LCP's except for the one-step lag of the tangential CFM correction
// (sticking_contact.h), largest right after touchdown (measured: 4.3e-7 rad, 0.012 N of a 73 N
// impact), and the same to rounding once the forces are steady.
TEST(StickingContact, SameSolutionAsTheLcpWhileTheFeetStick) {
  std::unique_ptr<Simulation> a, b;
  const Deviation d = compare_with_lcp_contacts(slope(), 4000, a, b);
  EXPECT_GT(a->world().sticking_steps(), 3500);
  EXPECT_EQ(b->world().sticking_steps(), 0);
  EXPECT_LT(d.position_m, 1e-7);
  EXPECT_LT(d.joint_rad, 1e-6);
  EXPECT_LT(d.force_N, 0.03);        // touchdown impact of 220 N
  EXPECT_LT(d.final_force_N, 1e-9);  // standing, 18.9 N
}

// Friction 0.1 on 10 deg (tan = 0.176): the feet slide, every sticking try fails the pyramid
// check and the step is redone with the LCP contacts, so the sliding robot moves as with them.
TEST(StickingContact, ASlidingFootIsRedoneWithTheLcpContacts) {
  Scenario s = slope();
  s.world.physics.friction = 0.1;
  std::unique_ptr<Simulation> a, b;
  const Deviation d = compare_with_lcp_contacts(s, 2000, a, b);
  EXPECT_GT(a->world().redone_steps(), 10);
  EXPECT_GT(b->world().trunk_velocity_W().norm(), 0.01);  // still sliding
  EXPECT_LT(d.position_m, 1e-6);
  EXPECT_LT(d.joint_rad, 1e-6);
}

}  // namespace
}  // namespace bluefoot::sim
