// Google Benchmark of the float32 kinematics on the host (a program, not a test):
//   build/host/firmware/lib/kinematics/bluefoot_kinematics_benchmark
// or `tools/bluefoot bench kinematics`.
#include <benchmark/benchmark.h>

#include "bluefoot/kinematics/kinematics.h"

namespace {

using namespace bluefoot;

struct Setup {
  const RobotModel& m = bluefoot_default_model();
  TrunkPose trunk;
  float q[kJointCount];
  Vec3f targets[kLegCount];
  float gammas[kLegCount];
  Setup() {
    trunk.position_m = Vec3f(0.02f, -0.01f, 0.145f);
    trunk.rpy_rad = Vec3f(0.03f, -0.02f, 0.1f);
    for (int k = 0; k < kJointCount; ++k) {
      q[k] = m.standing_q_rad[k % kJointsPerLeg] + 0.05f * static_cast<float>(k % 3);
    }
    RobotPoints pts;
    robot_fk_world<float>(m, trunk, q, pts);
    for (int i = 0; i < kLegCount; ++i) {
      targets[i] = pts.leg[i].foot_m;
      gammas[i] = -1.4f;
    }
  }
};

void BM_RobotFkWorld(benchmark::State& state) {
  Setup s;
  RobotPoints pts;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.q);
    robot_fk_world<float>(s.m, s.trunk, s.q, pts);
    benchmark::DoNotOptimize(pts);
  }
}
BENCHMARK(BM_RobotFkWorld);

void BM_RobotIkWorld(benchmark::State& state) {
  Setup s;
  float q[kJointCount];
  IkResult res[kLegCount];
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.targets);
    benchmark::DoNotOptimize(robot_ik_world<float>(s.m, s.trunk, s.targets, s.gammas, q, res));
    benchmark::DoNotOptimize(q);
  }
}
BENCHMARK(BM_RobotIkWorld);

void BM_LegJacobian(benchmark::State& state) {
  Setup s;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.q);
    LegJacobian j = leg_jacobian_hip<float>(s.m, s.q);
    benchmark::DoNotOptimize(j);
  }
}
BENCHMARK(BM_LegJacobian);

void BM_LegJacobianAndDls(benchmark::State& state) {
  Setup s;
  Vec6T<float> x = Vec6T<float>::Ones();
  Vec4T<float> qd;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.q);
    const LegJacobian j = leg_jacobian_hip<float>(s.m, s.q);
    benchmark::DoNotOptimize(joint_velocities_dls<float>(j, x, Vec6T<float>::Ones(), 0.01f, qd));
    benchmark::DoNotOptimize(qd);
  }
}
BENCHMARK(BM_LegJacobianAndDls);

void BM_RobotCog(benchmark::State& state) {
  Setup s;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.q);
    Vec3f c = robot_cog_world<float>(s.m, s.trunk, s.q);
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_RobotCog);

}  // namespace

BENCHMARK_MAIN();
