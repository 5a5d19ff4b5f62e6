// The motion brain application against a scripted TM4C peer on the host port: EXI packets both
// ways, byte for byte, as in SIL. The peer reports the targets as the joint feedback (ideal
// servos) and all four feet in contact.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "bluefoot/apps/motion_brain/motion_brain_app.h"
#include "bluefoot/exi/packets.h"
#include "bluefoot/ports/host/host_board.h"

namespace bluefoot::apps {
namespace {

class Peer {
 public:
  Peer() : dec_(&Peer::on_frame, this) {
    board.enable_uart(hal::UartId::kLowerBrain, 223400);
    board.enable_uart(hal::UartId::kUpperBrain, 223400);
    const RobotModel& m = bluefoot_default_model();
    for (int k = 0; k < kJointCount; ++k)
      q_[k] = m.standing_q_rad[k % 4];
  }
  void send_feedback() {
    exi::Tm4cToRm48 p{};
    p.status.feedback_toggles = 0xF;
    p.status.power_toggles = 0x0F;  // the TM4C has the legs powered
    for (int k = 0; k < kJointCount; ++k) {
      p.joint_position_100urad[k] = static_cast<int16_t>(std::lround(q_[k] * 1e4f));
    }
    push(p, hal::UartId::kLowerBrain);
  }
  void send_script(const std::string& s) {
    exi::Tm4cToRm48Script p{};
    p.script_len = static_cast<uint8_t>(s.size());
    std::memcpy(p.script, s.data(), s.size());
    push(p, hal::UartId::kLowerBrain);
  }
  void send_odroid(float v, float w, const float* footholds = nullptr) {
    exi::OdroidToRm48 p{};
    p.forward_velocity_mps = v;
    p.turning_rate_radps = w;
    for (int k = 0; k < 12 && footholds != nullptr; ++k)
      p.foothold_m[k] = footholds[k];
    push(p, hal::UartId::kUpperBrain);
  }
  template <typename P>
  void push(const P& p, hal::UartId id) {
    uint8_t buf[exi::kMaxFrame];
    const size_t n = exi::encode(p, seq_++, buf, sizeof(buf));
    for (size_t i = 0; i < n; ++i)
      board.uart_at(id).push_rx(buf[i]);
  }
  /// Takes what the RM48 sent to the TM4C; the targets become the next feedback.
  void receive() {
    uint8_t b = 0;
    while (board.uart_at(hal::UartId::kLowerBrain).pop_tx(b))
      dec_.push(b);
    while (board.uart_at(hal::UartId::kUpperBrain).pop_tx(b))
      ++odroid_bytes;
  }
  static void on_frame(void* ctx, const exi::Frame& f) {
    auto* self = static_cast<Peer*>(ctx);
    exi::Rm48ToTm4c p{};
    ASSERT_TRUE(exi::decode(f, &p));
    ++self->commands;
    self->master = p.status.master_toggles;
    for (int k = 0; k < kJointCount; ++k) {
      const float q = static_cast<float>(p.joint_command_100urad[k]) * 1e-4f;
      const JointLimit& l = bluefoot_default_model().joint_limit[k % 4];
      self->within_limits = self->within_limits && q >= l.min_rad && q <= l.max_rad;
      if (p.status.master_toggles == 2)
        self->q_[k] = q;
    }
  }
  ports::host::HostBoard board;
  exi::StreamDecoder dec_;
  float q_[kJointCount];
  uint8_t seq_ = 0;
  uint32_t commands = 0, odroid_bytes = 0;
  uint8_t master = 0;
  bool within_limits = true;
};

struct Rig {
  Peer peer;
  MotionBrainApp app{peer.board.hal(), bluefoot_default_model(), kMotionBrainDefaults};
  uint64_t t_us = 0;
  void run(double seconds, bool feedback = true) {
    const int n = static_cast<int>(std::lround(seconds * 100.0));
    for (int i = 0; i < n; ++i) {
      if (feedback)
        peer.send_feedback();
      t_us += 10000;
      peer.board.clock.set_now_us(t_us);
      app.step();
      peer.receive();
    }
  }
};

TEST(MotionBrainApp, StaysOffWithoutFeedbackOrCommand) {
  Rig r;
  r.run(0.5, false);
  EXPECT_EQ(r.app.state(), MotionState::kOff);
  r.run(1.0);
  EXPECT_EQ(r.app.state(), MotionState::kOff);
  EXPECT_EQ(r.peer.master, 1);  // standby: the TM4C does not drive the servos
  EXPECT_GT(r.peer.commands, 100u);
  EXPECT_GT(r.peer.odroid_bytes, 100u * 103u);
}

TEST(MotionBrainApp, ScriptedSitStandWalkAndSitDown) {
  Rig r;
  r.run(0.1);
  r.peer.send_script("stand");
  r.run(0.1);
  EXPECT_EQ(r.app.state(), MotionState::kSit);
  r.run(0.6);
  EXPECT_EQ(r.app.state(), MotionState::kStandUp);
  r.run(2.2);
  EXPECT_EQ(r.app.state(), MotionState::kStand);
  r.peer.send_script("walk vx=0.1 gait=trot");
  r.run(3.0);
  EXPECT_EQ(r.app.state(), MotionState::kWalk);
  EXPECT_NEAR(r.app.walk().twist().vx_mps, 0.1f, 1e-6f);
  EXPECT_GT(r.app.walk().phases().touch_downs(), 8u);
  r.peer.send_script("sit");
  r.run(4.0);
  EXPECT_EQ(r.app.state(), MotionState::kSit);
  EXPECT_TRUE(r.peer.within_limits);
  EXPECT_EQ(r.app.script_counters().accepted, 3u);
  EXPECT_EQ(r.app.fault_reason(), FaultReason::kNone);
}

TEST(MotionBrainApp, MalformedScriptIsCountedAndChangesNothing) {
  Rig r;
  r.run(0.1);
  r.peer.send_script("walk vx=nan\nfly away\nwalk vx=5");
  r.run(0.2);
  EXPECT_EQ(r.app.state(), MotionState::kOff);
  const auto& c = r.app.script_counters();
  EXPECT_EQ(c.rejected, 3u);
  EXPECT_EQ(c.by_error[static_cast<int>(script::ScriptError::kBadNumber)], 1u);
  EXPECT_EQ(c.by_error[static_cast<int>(script::ScriptError::kUnknownCommand)], 1u);
  EXPECT_EQ(c.by_error[static_cast<int>(script::ScriptError::kOutOfRange)], 1u);
}

TEST(MotionBrainApp, LostFeedbackFaultsAndHoldsTheLastSafePose) {
  Rig r;
  r.run(0.1);
  r.peer.send_script("stand");
  r.run(3.5);
  ASSERT_EQ(r.app.state(), MotionState::kStand);
  float held[kJointCount];
  std::memcpy(held, r.app.joint_targets(), sizeof(held));
  r.run(1.0, false);
  EXPECT_EQ(r.app.state(), MotionState::kFault);
  EXPECT_EQ(r.app.fault_reason(), FaultReason::kFeedbackLost);
  EXPECT_EQ(r.peer.master, 3);
  for (int k = 0; k < kJointCount; ++k)
    EXPECT_FLOAT_EQ(r.app.joint_targets()[k], held[k]);
  // Commands other than off do not leave the fault; off does.
  r.peer.send_script("walk vx=0.1");
  r.run(0.5);
  EXPECT_EQ(r.app.state(), MotionState::kFault);
  r.peer.send_script("off");
  r.run(0.1);
  EXPECT_EQ(r.app.state(), MotionState::kOff);
}

TEST(MotionBrainApp, NonFiniteUpperBrainCommandIsRejected) {
  Rig r;
  r.run(0.1);
  r.peer.send_odroid(std::numeric_limits<float>::quiet_NaN(), 0.0f);
  r.peer.send_odroid(0.1f, 9.0f);
  r.peer.send_odroid(0.05f, 0.1f);
  r.run(0.1);
  // The codec itself refuses NaN on encode, so only the out-of-range one reaches the app.
  EXPECT_EQ(r.app.counters().odroid_packets, 2u);
  EXPECT_EQ(r.app.counters().odroid_rejected, 1u);
}

// Table 8's footholds (given_foothold.h): taken in only while walking, zeros are none, and every
// swing's lift-off judges what was given (here far from the own footholds: all counted far).
TEST(MotionBrainApp, UpperBrainFootholdsAreTakenWhileWalkingAndJudgedAtLiftOff) {
  Rig r;
  float far[12] = {};
  for (int i = 0; i < 4; ++i)
    far[3 * i] = 5.0f;  // 5 m ahead of the trunk
  const float none[12] = {};
  r.run(0.1);
  r.peer.send_script("stand");
  r.run(2.9);
  ASSERT_EQ(r.app.state(), MotionState::kStand);
  r.peer.send_odroid(0.0f, 0.0f, far);
  r.run(0.05);
  EXPECT_EQ(r.app.counters().footholds_given, 0u);  // not walking: nothing to adopt them
  r.peer.send_script("walk vx=0.1 gait=trot");
  r.run(1.0);
  ASSERT_EQ(r.app.state(), MotionState::kWalk);
  for (int k = 0; k < 100; ++k) {
    r.peer.send_odroid(0.1f, 0.0f, k % 2 == 0 ? far : none);
    r.run(0.01);
  }
  const MotionCounters& c = r.app.counters();
  EXPECT_EQ(c.footholds_given, 50u * 4u);
  EXPECT_EQ(c.footholds_nonfinite, 0u);
  EXPECT_EQ(c.footholds_adopted, 0u);
  EXPECT_GE(c.footholds_far, 4u);  // a trot stride in the second: every leg lifted off
  EXPECT_EQ(c.footholds_stale + c.footholds_unreachable, 0u);
  for (int k = 0; k < kJointCount; ++k)
    EXPECT_TRUE(std::isfinite(r.app.joint_targets()[k]));
}

}  // namespace
}  // namespace bluefoot::apps
