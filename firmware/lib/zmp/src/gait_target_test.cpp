// The float32 gait libraries on the chips (QEMU Cortex-M4F and Cortex-R5F) and natively: three
// seconds of the 100 Hz loop (CPG with a gait change and reflexes, foothold, IK, ZMP) from a
// fixed off-pattern start. The trot must lock and every output stay finite; the reported values
// are compared between the chip and the host run (bluefoot_add_target_test); the ELF's symbols
// are checked for heap functions (gait.heap_free).
#include <cmath>
#include <cstdint>

#include "bluefoot/cpg/cpg.h"
#include "bluefoot/cpg/cpg_model.h"
#include "bluefoot/foothold/foothold.h"
#include "bluefoot/foothold/foothold_model.h"
#include "bluefoot/kinematics/kinematics.h"
#include "bluefoot/target_test/target_test.h"
#include "bluefoot/zmp/zmp.h"
#include "bluefoot/zmp/zmp_model.h"

namespace {

using namespace bluefoot;

void gait_loop() {
  const RobotModel& robot = bluefoot_default_model();
  const cpg::CpgModel cm = cpg::cpg_default_model(robot);
  const foothold::FootholdModel fm = foothold::foothold_default_model(robot);
  const zmp::ZmpModel zm = zmp::zmp_default_model();
  cpg::CpgState cs;
  cpg::cpg_reset(cm, cs, cpg::Gait::kTrot, 0.0f);
  const float start[2][4] = {{1.3f, -0.4f, 0.2f, -1.7f}, {0.5f, 1.9f, -1.1f, 0.3f}};
  for (int i = 0; i < 4; ++i) {
    cs.y1[i] = start[0][i];
    cs.y2[i] = start[1][i];
  }
  foothold::FootholdState fs;
  foothold::foothold_reset(fm, fs);
  zmp::ZmpState zs;
  zmp::zmp_reset(zs);
  const float gamma[kLegCount] = {robot.gait.ankle_gamma_rad, robot.gait.ankle_gamma_rad,
                                  robot.gait.ankle_gamma_rad, robot.gait.ankle_gamma_rad};
  cpg::CpgOutput co{};
  foothold::FootholdOutput fo{};
  zmp::ZmpOutput zo{};
  int ik_not_ok = 0;
  bool finite = true;
  // Instruction counts of each library's update, summed over the run (meaningful only under
  // `qemu -icount`, see cycle_counter(); BENCH lines are not compared).
  std::uint64_t n_cpg = 0, n_foothold = 0, n_zmp = 0;
  float off[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  for (int k = 0; k < 300; ++k) {
    cpg::CpgInput ci;
    ci.gait = k < 250 ? cpg::Gait::kTrot : cpg::Gait::kWalk;
    ci.speed_mps = 0.1f;
    ci.reflex_enabled = true;
    ci.trunk_rate_radps[0] = k < 100 ? 0.6f : 0.0f;
    std::uint64_t t0 = target_test::cycle_counter();
    cpg::cpg_update(cm, cs, ci, 0.01f, co);
    n_cpg += target_test::cycle_counter() - t0;
    foothold::FootholdInput fi;
    fi.velocity_mps[0] = 0.1f;
    fi.turn_rate_radps = 0.2f;
    foothold::foothold_schedule_from_cpg(co, fi);
    t0 = target_test::cycle_counter();
    foothold::foothold_update(fm, fs, fi, 0.01f, fo);
    n_foothold += target_test::cycle_counter() - t0;
    zmp::ZmpInput zi;
    zi.trunk = foothold::foothold_trunk_pose(fs, zs.offset_m, 0.13f, 0.0f, 0.0f);
    IkResult ik[kLegCount];
    ik_not_ok += robot_ik_world<float>(robot, zi.trunk, fo.foot_m, gamma, zi.q_rad, ik) != kIkOk;
    for (int i = 0; i < kLegCount; ++i) {
      zi.foot_m[i] = fo.foot_m[i];
      zi.support_weight[i] = cpg::cpg_support_weight(cm, cs, i, zm.support_lead_cycles);
      finite = finite && std::isfinite(fo.foot_m[i](0)) && std::isfinite(fo.foot_m[i](2));
    }
    t0 = target_test::cycle_counter();
    zmp::zmp_update(zm, robot, zs, zi, 0.01f, zo);
    n_zmp += target_test::cycle_counter() - t0;
    finite = finite && std::isfinite(zo.offset_m[0]) && std::isfinite(zo.offset_m[1]);
    if (k == 249) {
      cpg::cpg_phase_offsets(cs, off);  // the trot, just before the change
    }
  }
  BF_EXPECT(finite);
  BF_EXPECT(ik_not_ok == 0);
  // Locked into the trot before the change at 2.5 s.
  BF_EXPECT(std::fabs(off[1] - 0.5f) < 0.01f);
  BF_EXPECT(std::fabs(off[2]) < 0.01f || std::fabs(off[2] - 1.0f) < 0.01f);
  BF_EXPECT(std::fabs(off[3] - 0.5f) < 0.01f);
  BF_EXPECT(cs.rejected_inputs == 0u && cs.state_resets == 0u);
  for (int i = 0; i < 4; ++i) {
    target_test::report_value(i == 0   ? "y1_fl"
                              : i == 1 ? "y1_rl"
                              : i == 2 ? "y1_rr"
                                       : "y1_fr",
                              cs.y1[i]);
  }
  target_test::report_value("offset_rl", off[1]);
  target_test::report_value("offset_fr", off[3]);
  target_test::report_value("blend", cs.blend);
  target_test::report_value("foot_fl_x", fo.foot_m[0](0));
  target_test::report_value("foot_rr_z", fo.foot_m[2](2));
  target_test::report_value("body_yaw", fs.yaw_rad);
  target_test::report_value("zmp_offset_x", zo.offset_m[0]);
  target_test::report_value("zmp_offset_y", zo.offset_m[1]);
  target_test::report_value("zmp_x", zo.zmp_m(0));
  target_test::report_int("ik_not_ok", ik_not_ok);
  const std::uint64_t per = target_test::instructions_per_count();
  target_test::report_bench("cpg_update_per_step", n_cpg * per / 300u);
  target_test::report_bench("foothold_update_per_step", n_foothold * per / 300u);
  target_test::report_bench("zmp_update_per_step", n_zmp * per / 300u);
  // The walk after its blend (beta = 0.75: the time-phase coupling with its table lookups).
  cpg::CpgInput walk;
  walk.gait = cpg::Gait::kWalk;
  walk.speed_mps = 0.04f;
  std::uint64_t n_walk = 0;
  for (int k = 0; k < 300; ++k) {
    const std::uint64_t t0 = target_test::cycle_counter();
    cpg::cpg_update(cm, cs, walk, 0.01f, co);
    n_walk += k >= 200 ? target_test::cycle_counter() - t0 : 0u;
  }
  BF_EXPECT(cs.blend == 1.0f);
  target_test::report_bench("cpg_update_walk_per_step", n_walk * per / 100u);
}

}  // namespace

void bluefoot_target_test_run() {
  gait_loop();
}
