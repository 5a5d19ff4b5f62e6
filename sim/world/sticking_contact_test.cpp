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
    a->tick();
    b->tick();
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

// Sit, stand up through the IK and hold on the 10 deg slope: the feet stick (mu 0.8) once the
// forces are steady (while they change faster than the force tolerance the LCP takes the step),
// and the motion is the LCP's (measured: 6e-11 m, 1.4e-10 rad, 8.6e-7 N of 19-220 N).
TEST(StickingContact, SameSolutionAsTheLcpWhileTheFeetStick) {
  std::unique_ptr<Simulation> a, b;
  const Deviation d = compare_with_lcp_contacts(slope(), 4000, a, b);
  EXPECT_GT(a->world().sticking_steps(), 1500);  // at least the last 1.5 s, standing
  EXPECT_EQ(b->world().sticking_steps(), 0);
  EXPECT_LT(d.position_m, 1e-9);
  EXPECT_LT(d.joint_rad, 1e-9);
  EXPECT_LT(d.force_N, 1e-5);
  EXPECT_LT(d.final_force_N, 1e-9);  // standing, 18.9 N
}

// A 5 N push on the standing robot (stand_push: at 5 s for 0.1 s, an impulse at 10 s): the feet
// stick or the step is redone, and the motion is the LCP's (measured: 1.5e-10 m, 4e-10 rad,
// 2.6e-6 N).
TEST(StickingContact, APushedRobotMovesAsWithTheLcpContacts) {
  Scenario s = load_scenario(std::string(BLUEFOOT_SCENARIO_DIR) + "/stand_push.yaml");
  std::unique_ptr<Simulation> a, b;
  const Deviation d = compare_with_lcp_contacts(s, 11000, a, b);
  EXPECT_GT(a->world().sticking_steps(), 8000);
  EXPECT_GT(a->world().redone_steps(), 0);  // the push and the impulse change the forces fast
  EXPECT_LT(d.position_m, 1e-9);
  EXPECT_LT(d.joint_rad, 2e-9);
  EXPECT_LT(d.force_N, 2e-5);
  EXPECT_LT(d.final_force_N, 1e-9);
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
