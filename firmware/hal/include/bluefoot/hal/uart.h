// The UART every firmware application talks through (style: ArduPilot AP_HAL::UARTDriver,
// narrowed). Non-blocking both ways: the port buffers in interrupt-fed rings (chips) or in the
// simulated link (SIL).
#pragma once

#include <cstddef>
#include <cstdint>

namespace bluefoot::hal {

/// Logical UARTs of thesis Table 2. Which physical peripheral each one is lives in the board file.
enum class UartId : uint8_t {
  kGroundStation = 0,  ///< TM4C UART0 <-> XBee, 57 600 baud
  kMotionBrain = 1,    ///< TM4C UART1 -> RM48 (seen from the TM4C), 223 400 baud nominal
  kServoBus = 2,       ///< TM4C UART2, AX-12A half-duplex bus, 1 Mbps
  kLowerBrain = 3,     ///< RM48 LIN/SCI1 -> TM4C (seen from the RM48)
  kUpperBrain = 4,     ///< RM48 SCI2 -> ODROID through USB-serial
  kCount = 5,
};

class Uart {
 public:
  /// Queue up to `len` bytes for transmission; returns how many were accepted (never blocks).
  virtual size_t write(const uint8_t* data, size_t len) = 0;
  /// Move up to `max_len` received bytes into `out`; returns how many (never blocks).
  virtual size_t read(uint8_t* out, size_t max_len) = 0;
  /// Received bytes waiting to be read.
  virtual size_t available() const = 0;
  /// True once every queued byte, including the last stop bit, has left the shift register.
  /// A half-duplex bus turns its direction pin back to receive only when this is true.
  virtual bool tx_complete() const = 0;
  /// Bytes lost because a receive ring was full or the hardware overran (counted, never silent).
  virtual uint32_t rx_overruns() const = 0;
  /// Frames received with a framing, parity or break error (dropped, counted, never delivered).
  virtual uint32_t rx_errors() const = 0;
  /// Line rate in bit/s.
  virtual uint32_t baud() const = 0;

 protected:
  ~Uart() = default;  // not deleted through the interface: no heap, no virtual destructor
};

}  // namespace bluefoot::hal
