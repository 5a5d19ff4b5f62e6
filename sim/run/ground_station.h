// The simulated ground station (thesis 3.1.2): the operator's end of the XBee link (Table 2,
// 57 600 baud). It sends GsToTm4c at 10 Hz: standby, then at each enable time one standby packet
// and from the next one "online" with the four legs' power toggles (the explicit enable the lower
// brain's safety routine asks for, docs/lower_brain.md "Re-enable"). Until the TM4C first reports
// the legs powered, the operator repeats the start-up enable every 0.5 s while the TM4C's reports
// say unpowered (its packet may be lost on a noisy link); later enables are sent once. The command
// segment in force rides in the packets as a script for the TM4C to route to the RM48: in the first
// three packets of a segment and once a second after (a joystick's repeat; every script command
// sets a state, so a repeat changes nothing). Not in every packet: a 62-byte packet is lost 3 times
// as often as a 17-byte one on a noisy link, and ten lost in a row trip the ground-link timeout
// (docs/lower_brain.md). It checks the Tm4cToGs it receives with its own EXI decoder. A plain
// application class with a step(): it runs on a HostBoard like the firmware.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bluefoot/exi/packets.h"
#include "bluefoot/exi/stream_decoder.h"
#include "bluefoot/hal/hal.h"
#include "scenario/scenario.h"

namespace bluefoot::sim {

/// The script text that a command segment sends (docs/gait.md, "Script commands"): the segment's
/// own `script:`, else `walk vx=.. vy=.. wz=.. gait=..`, or `stand` when it asks for no motion.
std::string command_script(const CommandSegment& seg);

/// What the ground station received.
struct GroundStationRx {
  uint32_t bytes = 0;
  uint32_t packets = 0;     ///< Tm4cToGs accepted
  uint32_t wrong_type = 0;  ///< valid frames of another type
  exi::Tm4cToGs last{};
};

class GroundStation {
 public:
  /// GsToTm4c period: 10 Hz, the rate of the thesis's ground-station loop (3.1.2).
  static constexpr int64_t kPeriod_us = 100000;
  /// Power toggles sent while online: the servo power of the four legs (Table 5 bits 0-3).
  static constexpr uint8_t kLegPowerToggles = 0x0F;
  /// A segment's script goes in its first kScriptBurst packets, then once every kScriptRepeat_us.
  static constexpr int kScriptBurst = 3;
  static constexpr int64_t kScriptRepeat_us = 1000000;
  /// The start-up enable is repeated this long after the last try until the legs are powered.
  static constexpr int64_t kStartRetry_us = 500000;
  /// A Tm4cToGs sent this long after the enable reflects it (10 Hz feedback plus the line).
  static constexpr int64_t kReportDelay_us = 200000;

  /// `enable_at_s`: when the operator first commands online (it sends standby until then).
  GroundStation(const hal::Hal& hal, std::vector<CommandSegment> commands, double enable_at_s);
  /// A later explicit enable (standby for one packet, then online), e.g. after a trip.
  void schedule_enable(double at_s);
  /// From `at_s` on the operator commands standby (no enable until the next scheduled one).
  void schedule_standby(double at_s);
  void step();

  const GroundStationRx& rx() const { return rx_; }
  const exi::DecoderCounters& decoder() const { return decoder_.counters(); }
  uint32_t sent() const { return sent_; }
  uint32_t scripts_sent() const { return scripts_; }

 private:
  static void on_frame(void* ctx, const exi::Frame& f);
  /// The master state to send at `t_us` (1 standby, 2 online); advances the enables done.
  uint8_t next_master_state(int64_t t_us);

  hal::Hal hal_;
  std::vector<CommandSegment> commands_;
  std::vector<int64_t> enable_us_;    ///< sorted (whole microseconds: no rounding at a packet)
  std::vector<int64_t> standby_us_;   ///< sorted
  size_t enables_done_ = 0;           ///< enables that have reached "online"
  bool sent_online_ = false;          ///< the last packet said online
  int64_t online_since_us_ = 0;       ///< when the last standby -> online transition was sent
  bool powered_seen_ = false;         ///< a Tm4cToGs has reported leg power on
  int64_t unpowered_report_us_ = -1;  ///< when the last Tm4cToGs reporting no leg power arrived
  size_t segment_ = 0;
  int segment_packets_ = 0;      ///< packets of the segment in force that carried its script
  int64_t last_script_us_ = -1;  ///< when its script was last sent
  exi::StreamDecoder decoder_;
  GroundStationRx rx_;
  uint8_t seq_ = 0;
  uint32_t sent_ = 0, scripts_ = 0;
};

}  // namespace bluefoot::sim
