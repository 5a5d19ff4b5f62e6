// The kinematics allocate nothing: every heap entry point is hooked (firmware/lib/common/test/
// alloc_hook.h: operator new/delete replaced, malloc & co. wrapped by the linker) and counted
// while FK, IK, Jacobian, DLS and COG run.
#include <gtest/gtest.h>

#include "alloc_hook.h"

#include <cstddef>
#include <cstdlib>
#include <new>

#include "bluefoot/kinematics/kinematics.h"

namespace bluefoot {
namespace {

TEST(NoAlloc, KinematicsAllocateNothing) {
  const RobotModel& m = bluefoot_default_model();
  TrunkPose trunk;
  trunk.position_m = Vec3f(0.1f, -0.2f, 0.15f);
  trunk.rpy_rad = Vec3f(0.05f, -0.1f, 0.7f);
  float q[kJointCount];
  for (int k = 0; k < kJointCount; ++k) {
    q[k] = m.standing_q_rad[k % kJointsPerLeg] + 0.01f * static_cast<float>(k);
  }
  int seen = -1;
  float sink = 0.0f;
  {
    test::AllocationCounter a;
    RobotPoints pts;
    robot_fk_world<float>(m, trunk, q, pts);
    Vec3f targets[kLegCount];
    float gammas[kLegCount];
    for (int i = 0; i < kLegCount; ++i) {
      targets[i] = pts.leg[i].foot_m;
      gammas[i] = -1.5f;
    }
    float q_out[kJointCount];
    IkResult res[kLegCount];
    const std::uint8_t st = robot_ik_world<float>(m, trunk, targets, gammas, q_out, res);
    const LegJacobian jac = leg_jacobian_hip<float>(m, q);
    Vec4T<float> qd;
    const std::uint8_t st2 =
        joint_velocities_dls<float>(jac, Vec6T<float>::Ones(), Vec6T<float>::Ones(), 0.01f, qd);
    const Vec3f cog = robot_cog_world<float>(m, trunk, q);
    Pose frames[kJointsPerLeg];
    leg_link_frames_world<float>(m, 0, trunk, q, frames);
    TrunkTwist tw;
    const Vec3f v = foot_velocity_hip<float>(m, 0, trunk, tw, targets[0], Vec3f::Ones());
    sink =
        q_out[5] + qd(1) + cog(2) + v(0) + frames[2].position_m(1) + static_cast<float>(st + st2);
    seen = a.count();
  }
  EXPECT_EQ(seen, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace bluefoot
