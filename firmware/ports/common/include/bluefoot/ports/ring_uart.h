// The part of a chip UART driver that is the same on every chip: the receive and transmit rings
// between the UART's interrupt handler and hal::Uart's callers, and the counted losses. A chip
// driver derives from it and adds only what touches its registers: init, the ISR, write() and
// tx_complete().
#pragma once

#include <cstddef>
#include <cstdint>

#include "bluefoot/hal/uart.h"
#include "bluefoot/ring_buffer/byte_ring.h"

namespace bluefoot::ports {

/// hal::Uart over two SPSC byte rings of `N` bytes each (a power of two).
template <size_t N>
class RingUart : public hal::Uart {
 public:
  static constexpr size_t kRingBytes = N;  ///< capacity of each ring, bytes

  size_t read(uint8_t* out, size_t max_len) final { return rx_.read(out, max_len); }
  size_t available() const final { return rx_.size(); }
  uint32_t rx_overruns() const final { return overruns_; }
  uint32_t rx_errors() const final { return rx_errors_; }

 protected:
  RingUart() = default;
  ~RingUart() = default;

  /// ISR side: one received byte into the ring; a full ring drops it and counts an overrun.
  void receive(uint8_t byte) {
    if (!rx_.push(byte)) {
      ++overruns_;
    }
  }
  /// ISR side: the hardware lost at least one byte (overrun flag).
  void count_overrun() { ++overruns_; }
  /// ISR side: a frame arrived with a framing, parity or break error and was dropped.
  void count_rx_error() { ++rx_errors_; }

  ring_buffer::ByteRing<kRingBytes> tx_;  ///< filled by write(), drained by the ISR

 private:
  ring_buffer::ByteRing<kRingBytes> rx_;  ///< filled by the ISR, drained by read()
  volatile uint32_t overruns_ = 0;
  volatile uint32_t rx_errors_ = 0;
};

}  // namespace bluefoot::ports
