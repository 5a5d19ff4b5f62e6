// RM48 SCI and LIN-in-SCI-mode (TRM SPNU503 ch. "SCI/LIN"; HALCoGen reg_sci.h;
// docs/hardware_facts.md 3).
#pragma once

#include <cstdint>

namespace bluefoot::rm48::reg {

constexpr uint32_t SCILIN_BASE = 0xFFF7E400U;  ///< scilinREG, "SCI1"/LIN [S]
constexpr uint32_t SCI_BASE = 0xFFF7E500U;     ///< sciREG, "SCI2" [S]

constexpr uint32_t SCIGCR0 = 0x00U;
constexpr uint32_t SCIGCR1 = 0x04U;
constexpr uint32_t SCIGCR2 = 0x08U;
constexpr uint32_t SCISETINT = 0x0CU;
constexpr uint32_t SCICLEARINT = 0x10U;
constexpr uint32_t SCISETINTLVL = 0x14U;
constexpr uint32_t SCICLEARINTLVL = 0x18U;
constexpr uint32_t SCIFLR = 0x1CU;
constexpr uint32_t SCIINTVECT0 = 0x20U;
constexpr uint32_t SCIFORMAT = 0x28U;  ///< character length - 1
constexpr uint32_t SCIBRS = 0x2CU;     ///< BAUD
constexpr uint32_t SCIED = 0x30U;
constexpr uint32_t SCIRD = 0x34U;
constexpr uint32_t SCITD = 0x38U;
constexpr uint32_t SCIPIO0 = 0x3CU;  ///< FUN: pin function (bit 1 RX, bit 2 TX) [U bit numbers]

constexpr uint32_t SCIGCR0_RESET_OUT = 0x1U;
constexpr uint32_t SCIGCR1_TXENA = 1U << 25;
constexpr uint32_t SCIGCR1_RXENA = 1U << 24;
constexpr uint32_t SCIGCR1_SWNRST = 1U << 7;
constexpr uint32_t SCIGCR1_CLOCK = 1U << 5;  ///< internal baud clock
constexpr uint32_t SCIGCR1_STOP = 1U << 4;   ///< 2 stop bits when set
constexpr uint32_t SCIGCR1_PARITY_ENA = 1U << 2;
constexpr uint32_t SCIGCR1_TIMING = 1U << 1;  ///< asynchronous

constexpr uint32_t SCIFLR_IDLE = 0x4U;
constexpr uint32_t SCIFLR_TXRDY = 0x100U;
constexpr uint32_t SCIFLR_RXRDY = 0x200U;
constexpr uint32_t SCIFLR_TXEMPTY = 0x800U;  ///< TX buffer and shift register empty [U bit]
constexpr uint32_t SCIFLR_PE = 0x01000000U;
constexpr uint32_t SCIFLR_OE = 0x02000000U;
constexpr uint32_t SCIFLR_FE = 0x04000000U;

constexpr uint32_t SCIINT_TX = 0x100U;
constexpr uint32_t SCIINT_RX = 0x200U;
constexpr uint32_t SCIINT_ERRORS = SCIFLR_PE | SCIFLR_OE | SCIFLR_FE;

constexpr uint32_t SCIPIO0_RX_FUNC = 0x2U;
constexpr uint32_t SCIPIO0_TX_FUNC = 0x4U;

/// BAUD = round(VCLK / (16 baud)) - 1 (HALCoGen sciSetBaudrate; docs/hardware_facts.md 3).
constexpr uint32_t sci_baud_value(uint32_t vclk_hz, uint32_t baud) {
  return (vclk_hz + 8U * baud) / (16U * baud) - 1U;
}

}  // namespace bluefoot::rm48::reg
