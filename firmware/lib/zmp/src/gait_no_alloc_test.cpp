// The gait libraries allocate nothing: every heap entry point is hooked (operator new/delete
// replaced, malloc/calloc/realloc/aligned_alloc/posix_memalign wrapped: firmware/lib/common/test/
// alloc_hook.h) and counted while the CPG, foothold and ZMP updates run.
#include <gtest/gtest.h>

#include "alloc_hook.h"

#include <cstddef>
#include <cstdlib>
#include <new>

#include "bluefoot/cpg/cpg.h"
#include "bluefoot/cpg/cpg_model.h"
#include "bluefoot/foothold/foothold.h"
#include "bluefoot/foothold/foothold_model.h"
#include "bluefoot/kinematics/kinematics.h"
#include "bluefoot/zmp/zmp.h"
#include "bluefoot/zmp/zmp_model.h"

namespace bluefoot {
namespace {

TEST(GaitNoAlloc, OneSecondOfTheGaitLoopAllocatesNothing) {
  const RobotModel& robot = bluefoot_default_model();
  const cpg::CpgModel cm = cpg::cpg_default_model(robot);
  const foothold::FootholdModel fm = foothold::foothold_default_model(robot);
  const zmp::ZmpModel zm = zmp::zmp_default_model();
  cpg::CpgState cs;
  foothold::FootholdState fs;
  zmp::ZmpState zs;
  int seen = -1;
  float sink = 0.0f;
  {
    test::AllocationCounter a;
    cpg::cpg_reset(cm, cs, cpg::Gait::kTrot, 0.0f);
    foothold::foothold_reset(fm, fs);
    zmp::zmp_reset(zs);
    for (int k = 0; k < 100; ++k) {
      cpg::CpgInput ci;
      ci.gait = k < 50 ? cpg::Gait::kTrot : cpg::Gait::kWalk;  // includes a gait change
      ci.speed_mps = 0.1f;
      ci.reflex_enabled = true;
      ci.trunk_rate_radps[0] = 0.5f;
      cpg::CpgOutput co;
      cpg::cpg_update(cm, cs, ci, 0.01f, co);
      foothold::FootholdInput fi;
      fi.velocity_mps[0] = 0.1f;
      foothold::foothold_schedule_from_cpg(co, fi);
      foothold::FootholdOutput fo;
      foothold::foothold_update(fm, fs, fi, 0.01f, fo);
      const TrunkPose trunk = foothold::foothold_trunk_pose(fs, zs.offset_m, 0.13f, 0.0f, 0.0f);
      zmp::ZmpInput zi;
      zi.trunk = trunk;
      const float gamma[kLegCount] = {-1.5708f, -1.5708f, -1.5708f, -1.5708f};
      IkResult ik[kLegCount];
      robot_ik_world<float>(robot, trunk, fo.foot_m, gamma, zi.q_rad, ik);
      for (int i = 0; i < kLegCount; ++i) {
        zi.foot_m[i] = fo.foot_m[i];
        zi.support_weight[i] = cpg::cpg_support_weight(cm, cs, i, zm.support_lead_cycles);
      }
      zmp::ZmpOutput zo;
      zmp::zmp_update(zm, robot, zs, zi, 0.01f, zo);
      sink += zo.offset_m[0] + fo.foot_m[1](2) + co.y2[3];
    }
    seen = a.count();
  }
  EXPECT_EQ(seen, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace bluefoot
