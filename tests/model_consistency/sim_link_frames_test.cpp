// sim::link_frames (the simulator's body placement) against bluefoot::leg_link_frames_world (the
// kinematics library) for random trunk poses and joint angles.
#include <gtest/gtest.h>

#include <random>

#include "bluefoot/kinematics/leg_fk.h"
#include "world/link_frames.h"

namespace bluefoot {
namespace {

TEST(ModelConsistency, SimulatorLinkFramesEqualTheKinematics) {
  const RobotModel& m = bluefoot_default_model();
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int n = 0; n < 300; ++n) {
    TrunkPoseT<double> trunk;
    trunk.position_m = Vec3T<double>(u(rng), u(rng), u(rng));
    trunk.rpy_rad = Vec3T<double>(0.2 * u(rng), 0.2 * u(rng), u(rng));
    std::array<double, kJointCount> q;
    for (double& v : q) {
      v = u(rng);
    }
    const PoseT<double> tb = trunk_transform<double>(trunk);
    sim::Pose t_wb = sim::Pose::Identity();
    t_wb.linear() = tb.rotation;
    t_wb.translation() = tb.position_m;
    const sim::LinkFrames sim_frames = sim::link_frames(m, t_wb, q);
    for (int leg = 0; leg < kLegCount; ++leg) {
      PoseT<double> frames[kJointsPerLeg];
      leg_link_frames_world<double>(m, leg, trunk, q.data() + kJointsPerLeg * leg, frames);
      for (int j = 0; j < kJointsPerLeg; ++j) {
        const sim::Pose& s = sim_frames.T_WL[static_cast<size_t>(leg)][static_cast<size_t>(j)];
        // Table 9's alpha_1 = pi/2 is a float in the model: the simulator's DH walk carries its
        // 4e-8 rad rounding, the closed-form FK uses the exact twist.
        EXPECT_LT((s.translation() - frames[j].position_m).norm(), 1e-7) << leg << " " << j;
        EXPECT_LT((s.linear() - frames[j].rotation).norm(), 1e-6) << leg << " " << j;
      }
    }
  }
}

}  // namespace
}  // namespace bluefoot
