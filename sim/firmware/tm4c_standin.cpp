#include "firmware/tm4c_standin.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "bluefoot/exi/packets.h"
#include "world/servo_model.h"

namespace bluefoot::sim {

namespace {
constexpr int64_t kScriptRepeatUs = 1000000;  // a joystick resends its command (thesis 3.1.2)
constexpr uint8_t kMasterOnline = 2, kMasterSuspended = 3;
}  // namespace

std::string command_script(const CommandSegment& seg) {
  if (!seg.script.empty()) {
    return seg.script;
  }
  if (seg.speed_mps == 0.0 && seg.turn_radps == 0.0 && seg.lateral_mps == 0.0) {
    return "stand";
  }
  char buf[128];
  std::snprintf(buf, sizeof(buf), "walk vx=%.4f vy=%.4f wz=%.4f gait=%s", seg.speed_mps,
                seg.lateral_mps, seg.turn_radps, seg.gait.c_str());
  return buf;
}

Tm4cStandIn::Tm4cStandIn(SimProcessor& p, World& world, const RobotModel& model,
                         std::vector<CommandSegment> commands, int64_t servo_period_us)
    : p_(p),
      world_(world),
      model_(model),
      commands_list_(std::move(commands)),
      servo_period_us_(servo_period_us),
      dec_(&Tm4cStandIn::on_frame, this) {}

void Tm4cStandIn::on_frame(void* ctx, const exi::Frame& f) {
  auto* self = static_cast<Tm4cStandIn*>(ctx);
  exi::Rm48ToTm4c c{};
  if (!exi::decode(f, &c)) {
    return;  // counted by the decoder's statistics as delivered; nothing else rides this link
  }
  ++self->commands_;
  const uint8_t state = c.status.master_toggles & exi::status_bits::kMasterTogglesStateMask;
  self->drive_ = state == kMasterOnline || state == kMasterSuspended;
  for (int k = 0; k < kJointCount; ++k) {
    self->goal_[k] = static_cast<double>(c.joint_command_100urad[k]) * 1e-4;
  }
  self->have_command_ = true;
}

void Tm4cStandIn::send(const uint8_t* buf, size_t n) {
  hal::Uart& u = p_.board.uart_at(hal::UartId::kMotionBrain);
  refused_ += static_cast<uint32_t>(n - u.write(buf, n));
}

void Tm4cStandIn::step() {
  const int64_t t_us = static_cast<int64_t>(p_.board.clock.now_us());
  hal::Uart& u = p_.board.uart_at(hal::UartId::kMotionBrain);
  uint8_t chunk[64];
  for (int i = 0; i < 32; ++i) {
    const size_t n = u.read(chunk, sizeof(chunk));
    if (n == 0)
      break;
    dec_.push(chunk, n);
  }
  // The servo bus: goals out and positions back once per bus period.
  if (t_us % servo_period_us_ == 0) {
    if (have_command_ && drive_) {
      for (int k = 0; k < kJointCount; ++k)
        world_.set_goal(k, goal_[k]);
    }
    for (int k = 0; k < kJointCount; ++k) {
      const double q =
          servo_rad_from_steps(model_.servo, servo_steps_from_rad(model_.servo, world_.q(k)));
      feedback_[k] = static_cast<int16_t>(std::lround(q * 1e4));
    }
  }
  uint8_t buf[exi::kMaxFrame];
  exi::Tm4cToRm48 fb{};
  uint8_t contacts = 0;
  for (int leg = 0; leg < kLegCount; ++leg) {
    contacts = static_cast<uint8_t>(contacts | (world_.foot_contact(leg) ? (1u << leg) : 0u));
  }
  fb.status.feedback_toggles = contacts;
  fb.status.network_info = 2u | (2u << exi::status_bits::kNetworkInfoLinksUpShift);
  std::memcpy(fb.joint_position_100urad, feedback_, sizeof(feedback_));
  send(buf, exi::encode(fb, seq_++, buf, sizeof(buf)));
  // The ground station's scripts: the segment in force, when it begins and once a second.
  while (segment_ + 1 < commands_list_.size() &&
         static_cast<double>(t_us) * 1e-6 >= commands_list_[segment_ + 1].time_s) {
    ++segment_;
    last_script_us_ = -1;
  }
  if (!commands_list_.empty() &&
      static_cast<double>(t_us) * 1e-6 >= commands_list_[segment_].time_s &&
      (last_script_us_ < 0 || t_us - last_script_us_ >= kScriptRepeatUs)) {
    const std::string s = command_script(commands_list_[segment_]);
    exi::Tm4cToRm48Script sp{};
    sp.status.network_info = fb.status.network_info;
    sp.script_len = static_cast<uint8_t>(std::min<size_t>(s.size(), sizeof(sp.script)));
    std::memcpy(sp.script, s.data(), sp.script_len);
    send(buf, exi::encode(sp, seq_++, buf, sizeof(buf)));  // one counter per link
    ++scripts_;
    last_script_us_ = t_us;
  }
}

}  // namespace bluefoot::sim
