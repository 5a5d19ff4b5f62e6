// TM4C123 UART behind hal::Uart: interrupt-driven receive into a ring, transmit from a ring, and
// for the AX-12 bus the half-duplex direction pin, switched back to receive only once UARTFR.BUSY
// is clear (the last stop bit has left; docs/hardware_facts.md 1 "Half-duplex on TM4C").
#pragma once

#include <cstdint>

#include "bluefoot/ports/ring_uart.h"

namespace bluefoot::tm4c123 {

/// UARTIBRD/UARTFBRD for ClkDiv 16: BRD = clk / (16 baud), FBRD = round(frac(BRD) * 64).
struct BaudDivisor {
  uint32_t ibrd;
  uint32_t fbrd;
};
constexpr BaudDivisor uart_baud_divisor(uint32_t clock_hz, uint32_t baud) {
  // 64 * clk / (16 * baud) = 4 * clk / baud, rounded; 64-bit so 80 MHz * 4 cannot overflow.
  const uint64_t div64 = (4ULL * clock_hz + baud / 2U) / baud;
  return BaudDivisor{static_cast<uint32_t>(div64 >> 6), static_cast<uint32_t>(div64 & 0x3FU)};
}

/// Which UART, on which pins, at what rate: one entry of the board description.
struct UartConfig {
  uint32_t base;           ///< UARTn_BASE
  uint32_t rcgc_bit;       ///< bit n of RCGCUART / PRUART
  uint32_t irq_vector;     ///< INT_UARTn
  uint32_t baud;           ///< bit/s
  uint32_t gpio_base;      ///< port of the RX/TX pins
  uint8_t rx_pin;          ///< pin number 0..7
  uint8_t tx_pin;          ///< pin number 0..7
  uint8_t pctl;            ///< GPIOPCTL function of both pins
  bool half_duplex;        ///< drives `dir_gpio_base`/`dir_pin` high while transmitting
  uint32_t dir_gpio_base;  ///< port of the direction pin (half duplex only)
  uint8_t dir_pin;         ///< pin number of the direction pin
};

/// The receive/transmit rings and loss counters are RingUart's (512 B each).
class Tm4cUart final : public ports::RingUart<512> {
 public:
  Tm4cUart(const UartConfig& config, uint32_t clock_hz) : cfg_(config), clock_hz_(clock_hz) {}

  /// Clock gating, pin muxing, divisors, frame format, interrupts; UARTEN, RXE, TXE last.
  /// False if a peripheral did not report ready.
  bool init();
  /// The UART's interrupt handler: drain RX, refill TX, half-duplex turn-around.
  void isr();

  size_t write(const uint8_t* data, size_t len) override;
  bool tx_complete() const override;
  uint32_t baud() const override { return cfg_.baud; }

 private:
  void drain_rx();
  void refill_tx();
  void turn_around_if_done();
  void set_direction_tx(bool tx);

  UartConfig cfg_;
  uint32_t clock_hz_;
  volatile bool transmitting_ = false;
};

}  // namespace bluefoot::tm4c123
