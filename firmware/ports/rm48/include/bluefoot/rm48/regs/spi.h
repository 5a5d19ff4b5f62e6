// RM48 MibSPI in compatibility (plain SPI) mode (TRM SPNU503 "SPI"; HALCoGen reg_spi.h names).
// The IMU bus is assumed to be MibSPI1 (board file). EVERY offset and bit here is [U]: from
// HALCoGen's register header as remembered, not checked against SPNU503.
#pragma once

#include <cstdint>

namespace bluefoot::rm48::reg {

constexpr uint32_t MIBSPI1_BASE = 0xFFF7F400U;  ///< [U]
constexpr uint32_t MIBSPI3_BASE = 0xFFF7F800U;  ///< [U] (the second accelerometer's bus)

constexpr uint32_t SPIGCR0 = 0x00U;  ///< bit 0 nRESET
constexpr uint32_t SPIGCR1 = 0x04U;  ///< SPIEN, CLKMOD, MASTER
constexpr uint32_t SPIINT0 = 0x08U;
constexpr uint32_t SPILVL = 0x0CU;
constexpr uint32_t SPIFLG = 0x10U;
constexpr uint32_t SPIPC0 = 0x14U;   ///< pin functions
constexpr uint32_t SPIDAT1 = 0x3CU;  ///< transmit data + control
constexpr uint32_t SPIBUF = 0x40U;   ///< receive data + status
constexpr uint32_t SPIDELAY = 0x48U;
constexpr uint32_t SPIDEF = 0x4CU;   ///< chip-select default levels
constexpr uint32_t SPIFMT0 = 0x50U;  ///< data format 0
constexpr uint32_t MIBSPIE = 0x70U;  ///< 0 = compatibility mode

constexpr uint32_t SPIGCR0_NRESET = 0x1U;
constexpr uint32_t SPIGCR1_SPIEN = 1U << 24;
constexpr uint32_t SPIGCR1_CLKMOD = 1U << 1;  ///< internal clock
constexpr uint32_t SPIGCR1_MASTER = 1U << 0;

constexpr uint32_t SPIPC0_SOMI = 1U << 11;
constexpr uint32_t SPIPC0_SIMO = 1U << 10;
constexpr uint32_t SPIPC0_CLK = 1U << 9;
constexpr uint32_t SPIPC0_SCS0 = 1U << 0;

constexpr uint32_t SPIFMT0_POLARITY = 1U << 17;
constexpr uint32_t SPIFMT0_PHASE = 1U << 16;
constexpr uint32_t SPIFMT0_PRESCALE_S = 8U;
constexpr uint32_t SPIFMT0_CHARLEN_M = 0x1FU;

constexpr uint32_t SPIDAT1_CSHOLD = 1U << 28;
constexpr uint32_t SPIDAT1_CSNR_S = 16U;  ///< chip-select pattern: 0 bits are driven active

constexpr uint32_t SPIBUF_RXEMPTY = 1U << 31;
constexpr uint32_t SPIBUF_RXOVR = 1U << 30;
constexpr uint32_t SPIBUF_ERRORS = 0x1F000000U;  ///< bit, desync, parity, timeout, length errors

/// SPICLK = VCLK / (PRESCALE + 1), rounded so the clock never exceeds `sck_hz`.
constexpr uint32_t spi_prescale(uint32_t vclk_hz, uint32_t sck_hz) {
  const uint32_t div = (vclk_hz + sck_hz - 1U) / sck_hz;
  return div == 0U ? 0U : (div - 1U > 255U ? 255U : div - 1U);
}

}  // namespace bluefoot::rm48::reg
