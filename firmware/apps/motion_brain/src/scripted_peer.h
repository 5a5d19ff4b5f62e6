// A scripted TM4C peer for the on-target test and the benchmark of the whole application:
// in-memory UARTs, a step clock, and ideal servos (the feedback is the last command). No heap.
#pragma once

#include <cmath>
#include <cstring>

#include "bluefoot/apps/motion_brain/motion_brain_app.h"
#include "bluefoot/exi/packets.h"
#include "bluefoot/ring_buffer/byte_ring.h"

namespace bluefoot::apps::peer {

class MemUart final : public hal::Uart {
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
  uint32_t rx_errors() const override { return 0; }
  uint32_t baud() const override { return 223400; }
  ring_buffer::ByteRing<512> rx, tx;
};

class StepClock final : public hal::Clock {
 public:
  uint64_t now_us() const override { return t_us; }
  uint64_t t_us = 0;
};

/// A level, resting IMU: gravity on both accelerometers, a 45 uT field, a new sample each period
/// (so the attitude EKF runs its prediction and both updates every step, as on the robot).
class LevelImu final : public hal::Imu {
 public:
  explicit LevelImu(const StepClock& clock) : clock_(clock) {}
  void request_sample() override {}
  bool read_sample(hal::ImuSample& out) override {
    if (clock_.t_us == last_us_)
      return false;
    last_us_ = clock_.t_us;
    out = hal::ImuSample{};
    out.stamp_us = clock_.t_us;
    out.accel1_mps2[2] = 9.81f;
    out.accel2_mps2[2] = 9.81f;
    out.mag_T[0] = 20e-6f;
    out.mag_T[2] = -45e-6f;
    out.valid = true;
    return true;
  }

 private:
  const StepClock& clock_;
  uint64_t last_us_ = 0;
};

/// The TM4C's end: feedback in, commands out, one call per 10 ms period.
class ScriptedPeer {
 public:
  ScriptedPeer() : imu_(clock_), dec_(&ScriptedPeer::on_command, this) {
    const RobotModel& m = bluefoot_default_model();
    for (int k = 0; k < kJointCount; ++k)
      q_[k] = m.standing_q_rad[k % 4];
    hal_ = hal::Hal{};
    hal_.uart[static_cast<int>(hal::UartId::kLowerBrain)] = &tm4c_;
    hal_.uart[static_cast<int>(hal::UartId::kUpperBrain)] = &odroid_;
    hal_.clock = &clock_;
    hal_.imu = &imu_;
  }
  const hal::Hal& hal() const { return hal_; }
  void script(const char* text) {
    exi::Tm4cToRm48Script s{};
    s.script_len = static_cast<uint8_t>(std::strlen(text));
    std::memcpy(s.script, text, s.script_len);
    send(s);
  }
  /// One period: the feedback arrives, `app` steps, its packets leave.
  void period(MotionBrainApp& app) {
    exi::Tm4cToRm48 p{};
    p.status.feedback_toggles = 0xF;
    p.status.power_toggles = 0x0F;  // the TM4C has the legs powered
    for (int k = 0; k < kJointCount; ++k) {
      p.joint_position_100urad[k] = static_cast<int16_t>(std::lround(q_[k] * 1e4F));
    }
    send(p);
    clock_.t_us += 10000;
    app.step();
    uint8_t b = 0;
    while (tm4c_.tx.pop(b))
      dec_.push(b);
    while (odroid_.tx.pop(b)) {
    }
  }
  uint32_t commands() const { return commands_; }

 private:
  static void on_command(void* ctx, const exi::Frame& f) {
    auto* self = static_cast<ScriptedPeer*>(ctx);
    exi::Rm48ToTm4c c{};
    if (exi::decode(f, &c)) {
      ++self->commands_;
      if (c.status.master_toggles == 2) {
        for (int k = 0; k < kJointCount; ++k) {
          self->q_[k] = static_cast<float>(c.joint_command_100urad[k]) * 1e-4F;
        }
      }
    }
  }
  template <typename P>
  void send(const P& p) {
    uint8_t buf[exi::kMaxFrame];
    const size_t n = exi::encode(p, seq_++, buf, sizeof(buf));
    for (size_t i = 0; i < n; ++i)
      tm4c_.rx.push(buf[i]);
  }

  MemUart tm4c_, odroid_;
  StepClock clock_;
  LevelImu imu_;
  hal::Hal hal_;
  exi::StreamDecoder dec_;
  float q_[kJointCount];
  uint8_t seq_ = 0;
  uint32_t commands_ = 0;
};

}  // namespace bluefoot::apps::peer
