// The float32 kinematics on the chips (QEMU Cortex-M4F and Cortex-R5F) and natively: FK/IK round
// trips of every leg, a Jacobian against differences, the standing COG. Reported values are
// compared between the chip and the host run (bluefoot_add_target_test); the ELF's symbols are
// checked for heap functions (kinematics.heap_free).
#include <cmath>
#include <cstdint>

#include "bluefoot/kinematics/kinematics.h"
#include "bluefoot/robot_model/servo_units.h"
#include "bluefoot/target_test/target_test.h"

namespace {

using bluefoot::kJointsPerLeg;
using bluefoot::kLegCount;

// Deterministic uniform numbers in [lo, hi) (a 32-bit LCG: the same sequence everywhere).
struct Lcg {
  std::uint32_t state;
  float next(float lo, float hi) {
    state = state * 1664525u + 1013904223u;
    return lo + (hi - lo) * static_cast<float>(state >> 8) * (1.0F / 16777216.0F);
  }
};

void round_trips_reach_the_target() {
  const bluefoot::RobotModel& m = bluefoot::bluefoot_default_model();
  Lcg rng{12345u};
  float worst = 0.0F;
  int not_ok = 0;
  for (int k = 0; k < 2000; ++k) {
    const int leg = k % kLegCount;
    float q[kJointsPerLeg];
    float r = 0.0F;
    do {
      q[0] = rng.next(-1.0F, 1.0F);
      q[1] = rng.next(-1.5F, 1.5F);
      q[2] = rng.next(-2.6F, -0.02F);
      q[3] = rng.next(-2.0F, 2.0F);
      r = 1.0F + std::cos(q[1]) + std::cos(q[1] + q[2]) + std::cos(q[1] + q[2] + q[3]);
    } while (r < 0.1F);
    bluefoot::TrunkPose trunk;
    trunk.position_m = bluefoot::Vec3f(rng.next(-1, 1), rng.next(-1, 1), rng.next(0, 0.5F));
    trunk.rpy_rad = bluefoot::Vec3f(rng.next(-0.5F, 0.5F), rng.next(-0.5F, 0.5F), rng.next(-3, 3));
    bluefoot::LegPoints p;
    bluefoot::leg_fk_world<float>(m, leg, trunk, q, p);
    const bluefoot::IkResult ik =
        bluefoot::leg_ik_world<float>(m, leg, trunk, p.foot_m, q[1] + q[2] + q[3]);
    not_ok += ik.status != bluefoot::kIkOk ? 1 : 0;
    const float err = (ik.foot_m - p.foot_m).norm();
    worst = err > worst ? err : worst;
  }
  BF_EXPECT(not_ok == 0);
  BF_EXPECT(worst < 1e-5F);
  bluefoot::target_test::report_int("round_trip_not_ok", not_ok);
}

void fixed_values_match_the_host() {
  const bluefoot::RobotModel& m = bluefoot::bluefoot_default_model();
  const float q[kJointsPerLeg] = {0.3F, 0.4F, -1.3F, 0.2F};
  bluefoot::TrunkPose trunk;
  trunk.position_m = bluefoot::Vec3f(0.1F, 0.2F, 0.15F);
  trunk.rpy_rad = bluefoot::Vec3f(0.1F, -0.2F, 0.5F);
  bluefoot::LegPoints p;
  bluefoot::leg_fk_world<float>(m, bluefoot::kRearRight, trunk, q, p);
  bluefoot::target_test::report_value("fk_rr_x", p.foot_m(0));
  bluefoot::target_test::report_value("fk_rr_y", p.foot_m(1));
  bluefoot::target_test::report_value("fk_rr_z", p.foot_m(2));
  const bluefoot::IkResult ik = bluefoot::leg_ik_world<float>(
      m, bluefoot::kRearRight, trunk, p.foot_m + bluefoot::Vec3f(0.005F, -0.004F, 0.003F), -0.7F);
  for (int j = 0; j < kJointsPerLeg; ++j) {
    BF_EXPECT(std::isfinite(ik.q_rad[j]));
  }
  bluefoot::target_test::report_value("ik_q2", ik.q_rad[1]);
  bluefoot::target_test::report_value("ik_q3", ik.q_rad[2]);
  bluefoot::target_test::report_int("ik_status", ik.status);
  // The Jacobian's first column against a central difference.
  const bluefoot::LegJacobian jac = bluefoot::leg_jacobian_hip<float>(m, q);
  const float h = 1e-3F;
  const float qp[kJointsPerLeg] = {q[0] + h, q[1], q[2], q[3]};
  const float qm[kJointsPerLeg] = {q[0] - h, q[1], q[2], q[3]};
  const bluefoot::Vec3f d =
      (bluefoot::leg_foot_hip<float>(m, qp) - bluefoot::leg_foot_hip<float>(m, qm)) / (2 * h);
  BF_EXPECT((jac.col(0).head<3>() - d).norm() < 1e-4F);
  // Standing COG: 2.324 mm above the hip plane (see cog_test.cpp).
  float qs[bluefoot::kJointCount];
  for (int k = 0; k < bluefoot::kJointCount; ++k) {
    qs[k] = m.standing_q_rad[k % kJointsPerLeg];
  }
  const bluefoot::Vec3f cog = bluefoot::robot_cog_world<float>(m, bluefoot::TrunkPose(), qs);
  BF_EXPECT_NEAR(cog(2), 0.0023238F, 1e-6F);
  bluefoot::target_test::report_value("cog_z", cog(2));
}

void nan_targets_are_rejected() {
  const bluefoot::RobotModel& m = bluefoot::bluefoot_default_model();
  const float nan = std::nanf("");
  const bluefoot::IkResult ik =
      bluefoot::leg_ik_hip<float>(m, bluefoot::Vec3f(nan, 0.1F, -0.1F), -1.5F);
  BF_EXPECT(ik.status == bluefoot::kIkInvalidInput);
  BF_EXPECT(std::isfinite(ik.q_rad[0]) && std::isfinite(ik.q_rad[2]));
  // And the servo never sees it: a NaN angle becomes the centre position.
  BF_EXPECT(bluefoot::servo_position_from_rad(m.servo, nan) == 512);
  bluefoot::target_test::report_int("servo_pos_q3",
                                    bluefoot::servo_position_from_rad(m.servo, ik.q_rad[2]));
}

}  // namespace

void bluefoot_target_test_run() {
  round_trips_reach_the_target();
  fixed_values_match_the_host();
  nan_targets_are_rejected();
}
