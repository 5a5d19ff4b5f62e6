// Simulated peers of the lower brain for SIL runs until the real applications run there: a
// ground station on the XBee link (GsToTm4c at 10 Hz: standby, then online with the legs' power
// toggles, the scenario's command segments as scripts) and an RM48 stand-in on the TM4C-RM48
// link (Rm48ToTm4c at 100 Hz with the stand controller's sit-and-rise pose). Each checks what it
// receives with its own EXI decoder. Plain application classes with a step(): they run on
// HostBoards like the firmware.
#pragma once

#include <cstdint>
#include <vector>

#include "bluefoot/exi/packets.h"
#include "bluefoot/exi/stream_decoder.h"
#include "bluefoot/hal/hal.h"
#include "control/stand_controller.h"
#include "scenario/scenario.h"

namespace bluefoot::sim {

/// What a peer's receiving side counted.
struct PeerRx {
  uint32_t bytes = 0;
  uint32_t packets = 0;  ///< of the expected types
  uint32_t wrong_type = 0;
  exi::Tm4cToGs last_gs{};
  exi::Tm4cToRm48 last_rm48{};
  uint32_t scripts = 0;  ///< Tm4cToRm48Script received (RM48 side)
};

class GroundStationPeer {
 public:
  /// `enable_at_s`: switches from standby to online (the lower brain's explicit enable).
  GroundStationPeer(const hal::Hal& hal, const std::vector<CommandSegment>& commands,
                    double enable_at_s);
  void step();
  const PeerRx& rx() const { return rx_; }
  const exi::DecoderCounters& decoder() const { return decoder_.counters(); }
  uint32_t sent() const { return sent_; }

 private:
  static void on_frame(void* ctx, const exi::Frame& f);
  hal::Hal hal_;
  std::vector<CommandSegment> commands_;
  size_t next_command_ = 0;
  double enable_at_s_;
  exi::StreamDecoder decoder_;
  PeerRx rx_;
  uint8_t seq_ = 0;
  uint32_t sent_ = 0;
};

class Rm48StandIn {
 public:
  Rm48StandIn(const hal::Hal& hal, const RobotModel& model, const StandControllerConfig& config);
  void step();
  const PeerRx& rx() const { return rx_; }
  const exi::DecoderCounters& decoder() const { return decoder_.counters(); }
  uint32_t sent() const { return sent_; }

 private:
  static void on_frame(void* ctx, const exi::Frame& f);
  hal::Hal hal_;
  StandController pose_;
  exi::StreamDecoder decoder_;
  PeerRx rx_;
  uint8_t seq_ = 0;
  uint32_t sent_ = 0;
};

}  // namespace bluefoot::sim
