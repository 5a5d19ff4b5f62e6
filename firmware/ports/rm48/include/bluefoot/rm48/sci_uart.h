// RM48 SCI / LIN-in-SCI-mode behind hal::Uart: interrupt-driven receive into a ring, transmit
// from a ring one byte per TX-ready interrupt (the SCI has a one-byte buffer, no FIFO).
#pragma once

#include <cstdint>

#include "bluefoot/hal/uart.h"
#include "bluefoot/ring_buffer/byte_ring.h"

namespace bluefoot::rm48 {

struct SciConfig {
  uint32_t base;         ///< SCI_BASE or SCILIN_BASE
  uint32_t vim_channel;  ///< its level-0 interrupt channel
  uint32_t baud;         ///< bit/s
};

class Rm48Sci final : public hal::Uart {
 public:
  static constexpr uint32_t kRingBytes = 1024;

  Rm48Sci(const SciConfig& config, uint32_t vclk_hz) : cfg_(config), vclk_hz_(vclk_hz) {}

  /// Out of reset, software reset held, async 8N1 internal clock, BAUD, pin functions, RX
  /// interrupt; SWnRST released last (hardware.md 3).
  void init();
  void isr();
  /// Safe state: stop sending (already queued bytes are dropped, counted as not accepted).
  void block_tx() { blocked_ = true; }

  size_t write(const uint8_t* data, size_t len) override;
  size_t read(uint8_t* out, size_t max_len) override;
  size_t available() const override;
  bool tx_complete() const override;
  uint32_t rx_overruns() const override { return overruns_; }
  uint32_t baud() const override { return cfg_.baud; }
  uint32_t rx_errors() const { return rx_errors_; }

 private:
  void send_next();

  SciConfig cfg_;
  uint32_t vclk_hz_;
  ring_buffer::ByteRing<kRingBytes> rx_;
  ring_buffer::ByteRing<kRingBytes> tx_;
  volatile uint32_t overruns_ = 0;
  volatile uint32_t rx_errors_ = 0;
  volatile bool blocked_ = false;
};

}  // namespace bluefoot::rm48
