#include "bluefoot/tm4c123/uart_driver.h"

#include "bluefoot/mmio/mmio.h"
#include "bluefoot/tm4c123/gpio_driver.h"
#include "bluefoot/tm4c123/nvic.h"
#include "bluefoot/tm4c123/regs/gpio.h"
#include "bluefoot/tm4c123/regs/sysctl.h"
#include "bluefoot/tm4c123/regs/uart.h"
#include "bluefoot/tm4c123/sysctl.h"

namespace bluefoot::tm4c123 {

using namespace reg;  // NOLINT: register names as the datasheet spells them

bool Tm4cUart::init() {
  const uint32_t port_bit = 1U << gpio_port_index(cfg_.gpio_base);
  if (!sysctl_enable(SYSCTL_RCGCUART, SYSCTL_PRUART, cfg_.rcgc_bit) ||
      !sysctl_enable(SYSCTL_RCGCGPIO, SYSCTL_PRGPIO, port_bit)) {
    return false;
  }
  // Pin muxing (datasheet 10.3): alternate function, PCTL nibble, digital enable, analog off.
  const uint32_t pins = (1U << cfg_.rx_pin) | (1U << cfg_.tx_pin);
  const uint32_t g = cfg_.gpio_base;
  gpio_pin_unlock_if_needed(g, cfg_.rx_pin);
  gpio_pin_unlock_if_needed(g, cfg_.tx_pin);
  BF_MMIO32(g + GPIOAFSEL) |= pins;
  const uint32_t pctl_mask = (0xFU << (4U * cfg_.rx_pin)) | (0xFU << (4U * cfg_.tx_pin));
  const uint32_t pctl_val = (static_cast<uint32_t>(cfg_.pctl) << (4U * cfg_.rx_pin)) |
                            (static_cast<uint32_t>(cfg_.pctl) << (4U * cfg_.tx_pin));
  BF_MMIO32(g + GPIOPCTL) = (BF_MMIO32(g + GPIOPCTL) & ~pctl_mask) | pctl_val;
  BF_MMIO32(g + GPIOAMSEL) &= ~pins;
  BF_MMIO32(g + GPIODEN) |= pins;
  if (cfg_.half_duplex) {
    const uint32_t dir_port_bit = 1U << gpio_port_index(cfg_.dir_gpio_base);
    if (!sysctl_enable(SYSCTL_RCGCGPIO, SYSCTL_PRGPIO, dir_port_bit)) {
      return false;
    }
    const uint32_t d = cfg_.dir_gpio_base;
    const uint32_t dir = 1U << cfg_.dir_pin;
    BF_MMIO32(d + GPIOAFSEL) &= ~dir;
    BF_MMIO32(d + GPIOAMSEL) &= ~dir;
    BF_MMIO32(d + GPIODIR) |= dir;
    BF_MMIO32(d + GPIODEN) |= dir;
    set_direction_tx(false);  // listen until there is something to send
  }
  // UART set-up (datasheet 14.4): disable, divisors, then LCRH (which latches the divisors
  // [U: "write LCRH after IBRD/FBRD", docs/hardware_facts.md 2]), clock source, FIFO levels,
  // interrupts.
  const uint32_t u = cfg_.base;
  BF_MMIO32(u + UARTCTL) &= ~UARTCTL_UARTEN;
  const BaudDivisor div = uart_baud_divisor(clock_hz_, cfg_.baud);
  BF_MMIO32(u + UARTIBRD) = div.ibrd;
  BF_MMIO32(u + UARTFBRD) = div.fbrd;
  BF_MMIO32(u + UARTLCRH) = UARTLCRH_WLEN_8 | UARTLCRH_FEN;  // 8N1, FIFOs on
  BF_MMIO32(u + UARTCC) = 0U;                                // system clock
  BF_MMIO32(u + UARTIFLS) = UARTIFLS_RX4_8 | UARTIFLS_TX1_8;
  BF_MMIO32(u + UARTICR) = 0x7F2U;  // clear anything pending
  BF_MMIO32(u + UARTIM) = UART_INT_RX | UART_INT_RT | UART_INT_OE;
  nvic_enable(cfg_.irq_vector);
  // Enables last. EOT on the half-duplex bus: the TX interrupt then means "shift register empty".
  BF_MMIO32(u + UARTCTL) =
      UARTCTL_RXE | UARTCTL_TXE | UARTCTL_UARTEN | (cfg_.half_duplex ? UARTCTL_EOT : 0U);
  return true;
}

void Tm4cUart::drain_rx() {
  const uint32_t u = cfg_.base;
  // Bounded: the hardware FIFO holds 16 entries; a stuck flag cannot loop forever.
  for (int i = 0; i < 32 && (BF_MMIO32(u + UARTFR) & UARTFR_RXFE) == 0U; ++i) {
    const uint32_t dr = BF_MMIO32(u + UARTDR);
    if ((dr & UARTDR_OE) != 0U) {
      count_overrun();  // the hardware FIFO overflowed before this byte: at least one byte lost
    }
    if ((dr & (UARTDR_FE | UARTDR_PE | UARTDR_BE)) != 0U) {
      count_rx_error();
      continue;
    }
    receive(static_cast<uint8_t>(dr & UARTDR_DATA_M));  // a full ring drops and counts it
  }
}

void Tm4cUart::refill_tx() {
  const uint32_t u = cfg_.base;
  uint8_t b = 0;
  for (int i = 0; i < 16 && (BF_MMIO32(u + UARTFR) & UARTFR_TXFF) == 0U; ++i) {
    if (!tx_.pop(b)) {
      break;
    }
    BF_MMIO32(u + UARTDR) = b;
  }
  // Keep the TX interrupt only while there is something left to send or to turn around.
  if (!tx_.empty() || (cfg_.half_duplex && transmitting_)) {
    BF_MMIO32(u + UARTIM) |= UART_INT_TX;
  } else {
    BF_MMIO32(u + UARTIM) &= ~UART_INT_TX;
  }
}

void Tm4cUart::turn_around_if_done() {
  if (!cfg_.half_duplex || !transmitting_ || !tx_.empty()) {
    return;
  }
  // BUSY stays set while the FIFO holds data or the shift register sends a frame (TXFE alone
  // would switch one byte early).
  if ((BF_MMIO32(cfg_.base + UARTFR) & UARTFR_BUSY) == 0U) {
    set_direction_tx(false);
    transmitting_ = false;
    BF_MMIO32(cfg_.base + UARTIM) &= ~UART_INT_TX;
  }
}

void Tm4cUart::set_direction_tx(bool tx) {
  const uint32_t mask = 1U << cfg_.dir_pin;
  BF_MMIO32(cfg_.dir_gpio_base + GPIODATA_MASKED(mask)) = tx ? mask : 0U;
}

void Tm4cUart::isr() {
  const uint32_t u = cfg_.base;
  const uint32_t mis = BF_MMIO32(u + UARTMIS);
  BF_MMIO32(u + UARTICR) = mis;
  if ((mis & UART_INT_OE) != 0U) {
    count_overrun();
  }
  drain_rx();
  refill_tx();
  turn_around_if_done();
}

size_t Tm4cUart::write(const uint8_t* data, size_t len) {
  if (len == 0U) {
    return 0U;
  }
  // The ISR pops the ring and may turn the bus around: mask it for the whole hand-over, so the
  // direction pin cannot be switched to receive between the check below and the first byte.
  const uint32_t irq = cfg_.irq_vector;
  nvic_disable(irq);
  if (cfg_.half_duplex && !transmitting_) {
    transmitting_ = true;
    set_direction_tx(true);  // drive the bus before the first start bit
  }
  const size_t n = tx_.write(data, len);
  refill_tx();
  nvic_enable(irq);
  return n;
}

bool Tm4cUart::tx_complete() const {
  return tx_.empty() && (BF_MMIO32(cfg_.base + UARTFR) & UARTFR_BUSY) == 0U &&
         !(cfg_.half_duplex && transmitting_);
}

}  // namespace bluefoot::tm4c123
