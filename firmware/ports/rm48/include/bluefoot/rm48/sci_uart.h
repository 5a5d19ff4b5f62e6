// RM48 SCI / LIN-in-SCI-mode behind hal::Uart: interrupt-driven receive into a ring, transmit
// from a ring one byte per TX-ready interrupt (the SCI has a one-byte buffer, no FIFO).
#pragma once

#include <cstdint>

#include "bluefoot/ports/ring_uart.h"

namespace bluefoot::rm48 {

struct SciConfig {
  uint32_t base;         ///< SCI_BASE or SCILIN_BASE
  uint32_t vim_channel;  ///< its level-0 interrupt channel
  uint32_t baud;         ///< bit/s
};

/// The receive/transmit rings and loss counters are RingUart's (1 KiB each).
class Rm48Sci final : public ports::RingUart<1024> {
 public:
  Rm48Sci(const SciConfig& config, uint32_t vclk_hz) : cfg_(config), vclk_hz_(vclk_hz) {}

  /// Out of reset, software reset held, async 8N1 internal clock, BAUD, pin functions, RX
  /// interrupt; SWnRST released last (docs/hardware_facts.md 3).
  void init();
  void isr();
  /// Safe state: stop sending (already queued bytes are dropped, counted as not accepted).
  void block_tx() { blocked_ = true; }

  size_t write(const uint8_t* data, size_t len) override;
  bool tx_complete() const override;
  uint32_t baud() const override { return cfg_.baud; }

 private:
  void send_next();

  SciConfig cfg_;
  uint32_t vclk_hz_;
  volatile bool blocked_ = false;
};

}  // namespace bluefoot::rm48
