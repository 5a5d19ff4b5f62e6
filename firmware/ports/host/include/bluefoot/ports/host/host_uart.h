// The host port's UART: a transmit ring the simulated line drains at the baud rate, and a receive
// ring the line fills when bytes arrive (sim/link). The application sees only hal::Uart.
#pragma once

#include <cstddef>
#include <cstdint>

#include "bluefoot/hal/uart.h"
#include "bluefoot/ports/host/host_gpio.h"
#include "bluefoot/ring_buffer/byte_ring.h"

namespace bluefoot::ports::host {

class HostUart final : public hal::Uart {
 public:
  /// Ring sizes, bytes (as the chip drivers' software rings).
  static constexpr size_t kTxRingBytes = 512;
  static constexpr size_t kRxRingBytes = 512;

  HostUart() = default;
  explicit HostUart(uint32_t baud_bps) : baud_bps_(baud_bps) {}

  // hal::Uart
  size_t write(const uint8_t* data, size_t len) override;
  size_t read(uint8_t* out, size_t max_len) override;
  size_t available() const override { return rx_.size(); }
  bool tx_complete() const override { return tx_.empty() && !line_busy_ && !transmitting_; }
  uint32_t rx_overruns() const override { return rx_overruns_; }
  uint32_t rx_errors() const override { return rx_errors_; }
  /// The simulated line delivered a frame with a framing error (dropped, counted).
  void count_rx_error() { ++rx_errors_; }
  uint32_t baud() const override { return baud_bps_; }

  // Simulator side (the line model in sim/link calls these between application steps).
  /// Sets the line rate, bit/s.
  void set_baud(uint32_t baud_bps) { baud_bps_ = baud_bps; }
  /// Bytes written by the application and not yet taken by the line.
  size_t tx_pending() const { return tx_.size(); }
  /// Takes the oldest byte waiting for the line; false if none.
  bool pop_tx(uint8_t& b) { return tx_.pop(b); }
  /// Hands a received byte to the application; counts an overrun (and loses the byte) if full.
  bool push_rx(uint8_t b);
  /// True while the last byte taken is still being shifted out (affects tx_complete()).
  void set_line_busy(bool busy) { line_busy_ = busy; }

  /// Half duplex, as the TM4C driver's `half_duplex` (Tm4cUart): write() drives `dir` to transmit
  /// before the first start bit, and the turn-around (line_idle_at) puts it back to receive
  /// exactly when the last stop bit has left. Without this the application drives the pin.
  void set_half_duplex(HostGpio* gpio, hal::DigitalOut dir) {
    dir_gpio_ = gpio;
    dir_ = dir;
  }
  /// The line has sent everything it took, the last stop bit at `t_ns` (the chip's EOT
  /// interrupt): a half-duplex UART with an empty ring turns its pin back to receive then.
  void line_idle_at(uint64_t t_ns);

 private:
  ring_buffer::ByteRing<kTxRingBytes> tx_;
  ring_buffer::ByteRing<kRxRingBytes> rx_;
  uint32_t baud_bps_ = 0;
  uint32_t rx_overruns_ = 0;
  uint32_t rx_errors_ = 0;
  bool line_busy_ = false;
  HostGpio* dir_gpio_ = nullptr;
  hal::DigitalOut dir_ = hal::DigitalOut::kServoBusTxEnable;
  bool transmitting_ = false;  ///< half duplex: the pin is in transmit for queued bytes
};

}  // namespace bluefoot::ports::host
