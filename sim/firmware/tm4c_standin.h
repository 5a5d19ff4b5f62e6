// The TM4C's side of the RM48 link, played by the simulator until the lower brain application
// (firmware/apps/lower_brain) lands. It does only what the TM4C does on that link, byte for byte
// over the simulated 223.4 kbaud UART: it decodes Rm48ToTm4c and turns the joint commands into
// servo goals at the servo bus rate (50 Hz; a standby master toggle leaves the servos alone),
// and it sends Tm4cToRm48 with the joint positions (read back at the bus rate, quantised to the
// AX-12A's steps) and the foot contacts. It also routes the scenario's commands as the ground
// station's scripts (Tm4cToRm48Script), resent once a second as a joystick would.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bluefoot/exi/stream_decoder.h"
#include "harness/sil_harness.h"
#include "scenario/scenario.h"
#include "world/world.h"

namespace bluefoot::sim {

/// The script text that a command segment sends (docs/gait.md, "Scenario commands").
std::string command_script(const CommandSegment& seg);

class Tm4cStandIn {
 public:
  Tm4cStandIn(SimProcessor& p, World& world, const RobotModel& model,
              std::vector<CommandSegment> commands, int64_t servo_period_us);
  /// One 10 ms period of the TM4C side.
  void step();
  const exi::DecoderCounters& decoder() const { return dec_.counters(); }
  uint32_t commands_received() const { return commands_; }
  uint32_t scripts_sent() const { return scripts_; }

 private:
  static void on_frame(void* ctx, const exi::Frame& f);
  void send(const uint8_t* buf, size_t n);

  SimProcessor& p_;
  World& world_;
  const RobotModel& model_;
  std::vector<CommandSegment> commands_list_;
  int64_t servo_period_us_;
  exi::StreamDecoder dec_;
  bool have_command_ = false;
  bool drive_ = false;
  double goal_[kJointCount] = {};
  int16_t feedback_[kJointCount] = {};
  size_t segment_ = 0;
  int64_t last_script_us_ = -1;
  uint8_t seq_ = 0;
  uint32_t commands_ = 0, scripts_ = 0, refused_ = 0;
};

}  // namespace bluefoot::sim
