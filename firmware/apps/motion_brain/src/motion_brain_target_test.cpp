// The motion brain on the chips under QEMU (and natively): the whole application, fed by a
// scripted TM4C peer through in-memory UARTs (ideal servos: the feedback is the last command).
// It sits, stands up, trots at 100 mm/s, and reports the instructions of one full 10 ms walking
// step (tools/bluefoot bench gait / bench firmware run it under -icount) and, for the comparison
// with the host run, the state and some joint targets.
#include <cmath>
#include <cstring>

#include "bluefoot/apps/motion_brain/motion_brain_app.h"
#include "bluefoot/exi/packets.h"
#include "bluefoot/ring_buffer/byte_ring.h"
#include "bluefoot/target_test/target_test.h"

namespace tt = bluefoot::target_test;
namespace exi = bluefoot::exi;
using bluefoot::kJointCount;

namespace {

class MemUart final : public bluefoot::hal::Uart {
 public:
  size_t write(const uint8_t* data, size_t len) override {
    size_t n = 0;
    while (n < len && tx.push(data[n]))
      ++n;
    return n;
  }
  size_t read(uint8_t* out, size_t max_len) override {
    size_t n = 0;
    while (n < max_len && rx.pop(out[n]))
      ++n;
    return n;
  }
  size_t available() const override { return rx.size(); }
  bool tx_complete() const override { return tx.empty(); }
  uint32_t rx_overruns() const override { return 0; }
  uint32_t baud() const override { return 223400; }
  bluefoot::ring_buffer::ByteRing<512> rx, tx;
};

class StepClock final : public bluefoot::hal::Clock {
 public:
  uint64_t now_us() const override { return t_us; }
  uint64_t t_us = 0;
};

MemUart g_tm4c, g_odroid;
StepClock g_clock;
float g_q[kJointCount];
uint8_t g_seq = 0;
uint32_t g_commands = 0;

void on_command(void*, const exi::Frame& f) {
  exi::Rm48ToTm4c c{};
  if (exi::decode(f, &c)) {
    ++g_commands;
    if (c.status.master_toggles == 2) {
      for (int k = 0; k < kJointCount; ++k)
        g_q[k] = c.joint_command_100urad[k] * 1e-4F;
    }
  }
}

exi::StreamDecoder g_dec(on_command, nullptr);

template <typename P>
void send(const P& p) {
  uint8_t buf[exi::kMaxFrame];
  const size_t n = exi::encode(p, g_seq++, buf, sizeof(buf));
  for (size_t i = 0; i < n; ++i)
    g_tm4c.rx.push(buf[i]);
}

void feedback() {
  exi::Tm4cToRm48 p{};
  p.status.feedback_toggles = 0xF;
  for (int k = 0; k < kJointCount; ++k) {
    p.joint_position_100urad[k] = static_cast<int16_t>(std::lround(g_q[k] * 1e4F));
  }
  send(p);
}

bluefoot::apps::MotionBrainApp* g_app = nullptr;

// One period as the chip sees it: the TM4C's feedback arrives, the step runs, its packets leave.
void period(int) {
  feedback();
  g_clock.t_us += 10000;
  g_app->step();
  uint8_t b = 0;
  while (g_tm4c.tx.pop(b))
    g_dec.push(b);
  while (g_odroid.tx.pop(b)) {
  }
}

}  // namespace

void bluefoot_target_test_run() {
  const bluefoot::RobotModel& m = bluefoot::bluefoot_default_model();
  for (int k = 0; k < kJointCount; ++k)
    g_q[k] = m.standing_q_rad[k % 4];
  bluefoot::hal::Hal hal{};
  hal.uart[static_cast<int>(bluefoot::hal::UartId::kLowerBrain)] = &g_tm4c;
  hal.uart[static_cast<int>(bluefoot::hal::UartId::kUpperBrain)] = &g_odroid;
  hal.clock = &g_clock;
  static bluefoot::apps::MotionBrainApp app(hal, m, bluefoot::apps::kMotionBrainDefaults);
  g_app = &app;
  exi::Tm4cToRm48Script s{};
  const char* text = "walk vx=0.10 gait=trot";
  s.script_len = static_cast<uint8_t>(std::strlen(text));
  std::memcpy(s.script, text, s.script_len);
  send(s);
  for (int i = 0; i < 400; ++i)
    period(i);  // sit, stand up, settle, walk
  BF_EXPECT(app.state() == bluefoot::apps::MotionState::kWalk);
  // The whole step while trotting: decode, state machine, gait, IK of four legs, guard, encode.
  const uint64_t start = tt::cycle_counter();
  constexpr int kSteps = 50;
  for (int i = 0; i < kSteps; ++i)
    period(i);
  const uint64_t counts = tt::cycle_counter() - start;
  tt::report_bench("motion_brain_step_trot", counts * tt::instructions_per_count() / kSteps);
  BF_EXPECT(app.fault_reason() == bluefoot::apps::FaultReason::kNone);
  BF_EXPECT(g_commands == 450U);
  for (int k = 0; k < kJointCount; ++k)
    BF_EXPECT(std::isfinite(app.joint_targets()[k]));
  tt::report_int("state", static_cast<int32_t>(app.state()));
  tt::report_value("target_fl_lateral_hip", app.joint_targets()[1]);
  tt::report_value("target_rr_knee", app.joint_targets()[10]);
  tt::report_value("stride_frequency_hz", app.walk().stride_frequency_hz());
}
