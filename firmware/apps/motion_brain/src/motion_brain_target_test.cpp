// The motion brain on the chips under QEMU (and natively): the whole application, fed by a
// scripted TM4C peer through in-memory UARTs and a resting IMU (scripted_peer.h). It sits, stands
// up, trots at 100 mm/s, and reports the instructions of one full 10 ms walking step
// (tools/bluefoot bench gait and bench firmware run it under -icount) and, for the comparison with
// the host run, the state and some joint targets.
#include <cmath>

#include "bluefoot/target_test/target_test.h"
#include "scripted_peer.h"

namespace tt = bluefoot::target_test;
using bluefoot::kJointCount;

void bluefoot_target_test_run() {
  static bluefoot::apps::peer::ScriptedPeer peer;
  static bluefoot::apps::MotionBrainApp app(peer.hal(), bluefoot::bluefoot_default_model(),
                                            bluefoot::apps::kMotionBrainDefaults);
  peer.script("walk vx=0.10 gait=trot");
  for (int i = 0; i < 400; ++i)
    peer.period(app);  // sit, stand up, settle, walk
  BF_EXPECT(app.state() == bluefoot::apps::MotionState::kWalk);
  // The whole step while trotting: decode, attitude EKF, state machine, CPG, gait, IK of four
  // legs, guard, encode.
  constexpr int kSteps = 50;
  const uint64_t start = tt::cycle_counter();
  for (int i = 0; i < kSteps; ++i)
    peer.period(app);
  const uint64_t counts = tt::cycle_counter() - start;
  tt::report_bench("motion_brain_step_trot", counts * tt::instructions_per_count() / kSteps);
  BF_EXPECT(app.fault_reason() == bluefoot::apps::FaultReason::kNone);
  BF_EXPECT(peer.commands() == 450U);
  for (int k = 0; k < kJointCount; ++k)
    BF_EXPECT(std::isfinite(app.joint_targets()[k]));
  tt::report_int("state", static_cast<int32_t>(app.state()));
  tt::report_value("target_fl_lateral_hip", app.joint_targets()[1]);
  tt::report_value("target_rr_knee", app.joint_targets()[10]);
  tt::report_value("stride_frequency_hz", app.walk().stride_frequency_hz());
}
