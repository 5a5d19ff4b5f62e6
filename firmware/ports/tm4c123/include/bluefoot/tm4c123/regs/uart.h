// TM4C123GH6PM UART (datasheet ch. 14; TivaWare inc/hw_uart.h; docs/hardware_facts.md 2).
// PL011-compatible: QEMU's pl011_luminary has the same offsets and bits except CTL.EOT/HSE, 9BIT,
// PP, CC.
#pragma once

#include <cstdint>

namespace bluefoot::tm4c123::reg {

constexpr uint32_t UART0_BASE = 0x4000C000U;
constexpr uint32_t UART1_BASE = 0x4000D000U;
constexpr uint32_t UART2_BASE = 0x4000E000U;

constexpr uint32_t UARTDR = 0x000U;
constexpr uint32_t UARTRSR = 0x004U;  ///< also UARTECR on write
constexpr uint32_t UARTFR = 0x018U;
constexpr uint32_t UARTIBRD = 0x024U;
constexpr uint32_t UARTFBRD = 0x028U;
constexpr uint32_t UARTLCRH = 0x02CU;
constexpr uint32_t UARTCTL = 0x030U;
constexpr uint32_t UARTIFLS = 0x034U;
constexpr uint32_t UARTIM = 0x038U;
constexpr uint32_t UARTRIS = 0x03CU;
constexpr uint32_t UARTMIS = 0x040U;
constexpr uint32_t UARTICR = 0x044U;
constexpr uint32_t UARTCC = 0xFC8U;  ///< clock source; 0 = system clock (reset value)

// UARTDR receive error bits (read with the data byte)
constexpr uint32_t UARTDR_OE = 0x800U;
constexpr uint32_t UARTDR_BE = 0x400U;
constexpr uint32_t UARTDR_PE = 0x200U;
constexpr uint32_t UARTDR_FE = 0x100U;
constexpr uint32_t UARTDR_DATA_M = 0x0FFU;

constexpr uint32_t UARTFR_TXFE = 0x80U;
constexpr uint32_t UARTFR_RXFF = 0x40U;
constexpr uint32_t UARTFR_TXFF = 0x20U;
constexpr uint32_t UARTFR_RXFE = 0x10U;
constexpr uint32_t UARTFR_BUSY = 0x08U;

constexpr uint32_t UARTLCRH_WLEN_8 = 0x60U;
constexpr uint32_t UARTLCRH_FEN = 0x10U;
constexpr uint32_t UARTLCRH_STP2 = 0x08U;
constexpr uint32_t UARTLCRH_PEN = 0x02U;

constexpr uint32_t UARTCTL_RXE = 0x200U;
constexpr uint32_t UARTCTL_TXE = 0x100U;
constexpr uint32_t UARTCTL_HSE = 0x020U;
constexpr uint32_t UARTCTL_EOT = 0x010U;  ///< TXRIS only when the last stop bit has left
constexpr uint32_t UARTCTL_UARTEN = 0x001U;

// UARTIFLS: interrupt FIFO levels. RX at 1/2 full (8 of 16), TX at 1/8 full (2 of 16).
constexpr uint32_t UARTIFLS_RX4_8 = 0x10U;
constexpr uint32_t UARTIFLS_TX1_8 = 0x00U;

// UARTIM / UARTRIS / UARTMIS / UARTICR bits
constexpr uint32_t UART_INT_OE = 0x400U;
constexpr uint32_t UART_INT_BE = 0x200U;
constexpr uint32_t UART_INT_PE = 0x100U;
constexpr uint32_t UART_INT_FE = 0x080U;
constexpr uint32_t UART_INT_RT = 0x040U;  ///< receive time-out
constexpr uint32_t UART_INT_TX = 0x020U;
constexpr uint32_t UART_INT_RX = 0x010U;

}  // namespace bluefoot::tm4c123::reg
