// The three gait libraries composed as the motion brain composes them (CPG -> foothold -> IK ->
// ZMP, 100 Hz, kinematics only): how much of the time the static ZMP stays inside the support
// polygon of the four-beat walk, with and without the trunk placement of eq. 5.13.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bluefoot/cpg/cpg.h"
#include "bluefoot/cpg/cpg_model.h"
#include "bluefoot/foothold/foothold.h"
#include "bluefoot/foothold/foothold_model.h"
#include "bluefoot/kinematics/kinematics.h"
#include "bluefoot/zmp/zmp.h"
#include "bluefoot/zmp/zmp_model.h"

namespace bluefoot {
namespace {

struct WalkStats {
  float inside_fraction;  // of the samples with three or more feet down
  float mean_margin_m;
  float worst_margin_m;
};

WalkStats walk(bool trunk_placement, float speed_mps, float lead_cycles) {
  const RobotModel& robot = bluefoot_default_model();
  const cpg::CpgModel cm = cpg::cpg_default_model(robot);
  const foothold::FootholdModel fm = foothold::foothold_default_model(robot);
  zmp::ZmpModel zm = zmp::zmp_default_model();
  if (!trunk_placement) {
    zm.gain_per_s2 = 0.0f;
    zm.reach_gain_mps2 = 0.0f;
  }
  cpg::CpgState cs;
  cpg::cpg_reset(cm, cs, cpg::Gait::kWalk, 0.0f);
  foothold::FootholdState fs;
  foothold::foothold_reset(fm, fs);
  zmp::ZmpState zs;
  zmp::zmp_reset(zs);
  const float g = robot.gait.ankle_gamma_rad;
  const float gamma[kLegCount] = {g, g, g, g};
  int counted = 0, inside = 0;
  float sum = 0.0f, worst = 1.0f;
  for (int k = 0; k < 2000; ++k) {
    cpg::CpgInput ci;
    ci.gait = cpg::Gait::kWalk;
    ci.speed_mps = speed_mps;
    cpg::CpgOutput co;
    cpg::cpg_update(cm, cs, ci, 0.01f, co);
    foothold::FootholdInput fi;
    fi.velocity_mps[0] = speed_mps;
    foothold::foothold_schedule_from_cpg(co, fi);
    foothold::FootholdOutput fo;
    foothold::foothold_update(fm, fs, fi, 0.01f, fo);
    zmp::ZmpInput zi;
    zi.trunk = foothold::foothold_trunk_pose(fs, zs.offset_m, 0.13f, 0.0f, 0.0f);
    IkResult ik[kLegCount];
    robot_ik_world<float>(robot, zi.trunk, fo.foot_m, gamma, zi.q_rad, ik);
    for (int i = 0; i < kLegCount; ++i) {
      zi.foot_m[i] = fo.foot_m[i];
      zi.support_weight[i] = cpg::cpg_support_weight(cm, cs, i, lead_cycles);
    }
    zmp::ZmpOutput zo;
    zmp::zmp_update(zm, robot, zs, zi, 0.01f, zo);
    // The margin of the ZMP of this pose in the polygon of the feet actually down now.
    float down[kLegCount];
    for (int i = 0; i < kLegCount; ++i) {
      down[i] = co.swing[i] ? 0.0f : 1.0f;
    }
    int n = 0;
    const float margin = zmp::zmp_support_margin<float>(fo.foot_m, down, 0.5f, zo.zmp_m, &n);
    if (k >= 500 && n >= 3) {
      ++counted;
      inside += margin > 0.0f ? 1 : 0;
      sum += margin;
      worst = std::min(worst, margin);
    }
  }
  return {static_cast<float>(inside) / static_cast<float>(counted),
          sum / static_cast<float>(counted), worst};
}

TEST(ZmpGait, TrunkPlacementKeepsTheWalksZmpInsideItsSupport) {
  const float lead = zmp::zmp_default_model().support_lead_cycles;
  for (float v : {0.02f, 0.04f, 0.08f}) {
    const WalkStats off = walk(false, v, lead);
    const WalkStats on = walk(true, v, lead);
    std::printf(
        "walk %.2f m/s, ZMP inside the support: %.1f %% without trunk placement (mean "
        "margin %.1f mm, worst %.1f mm), %.1f %% with (mean %.1f mm, worst %.1f mm)\n",
        static_cast<double>(v), 100.0 * static_cast<double>(off.inside_fraction),
        1e3 * static_cast<double>(off.mean_margin_m), 1e3 * static_cast<double>(off.worst_margin_m),
        100.0 * static_cast<double>(on.inside_fraction),
        1e3 * static_cast<double>(on.mean_margin_m), 1e3 * static_cast<double>(on.worst_margin_m));
    // Measured 97.8-99.6 % inside, mean margin 20-21 mm, worst -2.2 mm (brief, at the support
    // changes); without the trunk placement 90 % and a 4 mm mean margin.
    EXPECT_GT(on.inside_fraction, 0.95f) << v;
    EXPECT_GT(on.mean_margin_m, 0.015f) << v;
    EXPECT_GT(on.worst_margin_m, -0.005f) << v;
    EXPECT_GT(on.mean_margin_m, off.mean_margin_m + 0.01f) << v;
  }
}

}  // namespace
}  // namespace bluefoot
