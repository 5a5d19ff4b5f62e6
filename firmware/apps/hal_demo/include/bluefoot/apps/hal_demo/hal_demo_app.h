// The HAL demo application (issue 4): one of two processors that exchange EXI packets over one
// UART each period. The TM4C side reads the servo-net battery through the ADC and the foot
// contacts through GPIO and reports them in the status vector with a joint-position pattern;
// the RM48 side answers with a command pattern. Each side toggles its status LED per packet
// sent and checks every packet it receives (the pattern from the sequence number), so faults
// on the link show up in the EXI decoder's counters and in content_errors. A step on a tick:
// no waiting, no heap.
#pragma once

#include <cstdint>

#include "bluefoot/exi/stream_decoder.h"
#include "bluefoot/hal/hal.h"

namespace bluefoot::apps {

enum class DemoRole : uint8_t {
  kLowerBrain = 0,   ///< TM4C: sends Tm4cToRm48 on UartId::kMotionBrain
  kMotionBrain = 1,  ///< RM48: sends Rm48ToTm4c on UartId::kLowerBrain
};

struct DemoCounters {
  uint32_t steps;
  uint32_t frames_sent;
  uint32_t bytes_refused;    ///< the UART's ring was full (counted, never silent)
  uint32_t frames_received;  ///< decoded and of the expected type
  uint32_t content_errors;   ///< decoded but not the pattern its sequence number implies
  uint32_t wrong_type;       ///< a valid frame of a type this side does not expect
  uint8_t last_battery_dV;   ///< RM48 side: battery seen in the TM4C's status vector, 0.1 V
  uint8_t last_contacts;     ///< RM48 side: foot contact bits seen
};

class HalDemoApp {
 public:
  /// `hal` must hold the UART of `role` (and, for the TM4C side, the ADC and GPIO).
  /// `divider` is the board's battery divider (pin volts per battery volt).
  HalDemoApp(const hal::Hal& hal, DemoRole role, float divider);
  /// One period: read and decode what arrived, then send one packet.
  void step();
  const DemoCounters& counters() const { return counters_; }
  const exi::DecoderCounters& decoder_counters() const { return decoder_.counters(); }

 private:
  static void on_frame(void* context, const exi::Frame& frame);
  void handle(const exi::Frame& frame);
  void send();

  hal::Hal hal_;
  DemoRole role_;
  float divider_;
  hal::Uart* uart_;
  exi::StreamDecoder decoder_;
  DemoCounters counters_{};
  uint8_t seq_ = 0;
  bool led_ = false;
};

/// The joint pattern of the packet with sequence number `seq`, joint `j`, 0.1 mrad.
int16_t demo_pattern(uint8_t seq, int j, DemoRole sender);

}  // namespace bluefoot::apps
