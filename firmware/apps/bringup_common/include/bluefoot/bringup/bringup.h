// The bring-up application both chip images run until the real applications exist: one step()
// per control period decodes the EXI frames arriving on every UART and echoes each intact frame
// back unchanged (same type, sequence number and payload), pings servo 1 on the AX-12 bus,
// toggles the status LED, samples the inputs and the ADC, and writes a status line with the
// per-link frame counters. Written against the HAL only, so it runs in host tests too.
#pragma once

#include <cstddef>
#include <cstdint>

#include "bluefoot/exi/stream_decoder.h"
#include "bluefoot/hal/hal.h"

namespace bluefoot::bringup {

struct Config {
  uint32_t status_every_periods;  ///< status line and LED toggle every this many periods
  hal::UartId status_uart;        ///< where the status line goes
};

/// Counters of the bring-up application (reported in the status line).
constexpr int kLinks = static_cast<int>(hal::UartId::kCount);

struct Counters {
  uint32_t periods;
  uint32_t missed_periods;
  uint32_t echoed_frames[kLinks];    ///< intact EXI frames received and sent back
  uint32_t rejected_frames[kLinks];  ///< frames the decoder rejected (CRC, length, type, value)
  uint32_t echo_dropped[kLinks];     ///< intact frames not echoed: transmit ring full
  uint32_t servo_pings;
  uint32_t servo_reply_bytes;
};

class Bringup {
 public:
  Bringup(const hal::Hal& hal, const Config& config);

  /// One control period's work; `missed` = periods the port reports as overrun before this one.
  void step(uint32_t missed);
  const Counters& counters() const { return counters_; }

 private:
  struct Link {
    Bringup* app;
    int index;
  };
  static void on_frame(void* context, const exi::Frame& frame);
  void echo(hal::UartId id);
  void servo_bus();
  void status();

  const hal::Hal& hal_;
  exi::StreamDecoder decoders_[kLinks];
  Link links_[kLinks];
  Config cfg_;
  Counters counters_{};
  bool led_ = false;
};

/// The status line (ASCII, CR LF), into `out` (at most `cap` bytes); returns its length.
size_t format_status(const Counters& c, uint32_t inputs_mask, const uint32_t adc_mv[2], char* out,
                     size_t cap);

/// AX-12A PING of servo `id` (docs/hardware_facts.md 1: FF FF ID 02 01 CHK), into `out` (6 bytes).
void ax12_ping(uint8_t id, uint8_t out[6]);

}  // namespace bluefoot::bringup
