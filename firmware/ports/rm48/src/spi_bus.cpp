#include "bluefoot/rm48/spi_bus.h"

#include "bluefoot/mmio/mmio.h"
#include "bluefoot/rm48/regs/spi.h"

namespace bluefoot::rm48 {

using namespace reg;  // NOLINT: register names as the datasheet spells them

void Rm48SpiBus::init() {
  const uint32_t b = cfg_.base;
  BF_MMIO32(b + SPIGCR0) = 0U;  // module in reset
  BF_MMIO32(b + SPIGCR0) = SPIGCR0_NRESET;
  BF_MMIO32(b + SPIGCR1) = SPIGCR1_CLKMOD | SPIGCR1_MASTER;  // SPIEN stays 0 while configuring
  BF_MMIO32(b + MIBSPIE) = 0U;                               // compatibility mode
  BF_MMIO32(b + SPIFMT0) = (cfg_.cpol ? SPIFMT0_POLARITY : 0U) | (cfg_.cpha ? SPIFMT0_PHASE : 0U) |
                           (spi_prescale(vclk_hz_, cfg_.sck_hz) << SPIFMT0_PRESCALE_S) | 8U;
  BF_MMIO32(b + SPIDELAY) = 0U;
  BF_MMIO32(b + SPIDEF) = 0xFFU;  // every chip select idles high (inactive)
  BF_MMIO32(b + SPIPC0) = SPIPC0_SOMI | SPIPC0_SIMO | SPIPC0_CLK | (SPIPC0_SCS0 << cfg_.cs_index);
  BF_MMIO32(b + SPIINT0) = 0U;              // polled
  BF_MMIO32(b + SPIGCR1) |= SPIGCR1_SPIEN;  // enable last
}

bool Rm48SpiBus::transfer(const uint8_t* tx, uint8_t* rx, size_t n, uint32_t max_polls) {
  const uint32_t b = cfg_.base;
  // CSNR: the pattern of chip-select levels during the word; our pin low, the others high.
  const uint32_t csnr = (0xFFU & ~(1U << cfg_.cs_index)) << SPIDAT1_CSNR_S;
  for (size_t i = 0; i < n; ++i) {
    const bool last = i + 1U == n;
    BF_MMIO32(b + SPIDAT1) = csnr | (last ? 0U : SPIDAT1_CSHOLD) | (tx != nullptr ? tx[i] : 0U);
    uint32_t buf = SPIBUF_RXEMPTY;
    for (uint32_t k = 0; k < max_polls && (buf & SPIBUF_RXEMPTY) != 0U; ++k) {
      buf = BF_MMIO32(b + SPIBUF);
    }
    if ((buf & (SPIBUF_RXEMPTY | SPIBUF_RXOVR | SPIBUF_ERRORS)) != 0U) {
      ++errors_;
      if (!last) {
        BF_MMIO32(b + SPIDAT1) = csnr;  // one more word without CSHOLD releases the select
      }
      return false;
    }
    if (rx != nullptr) {
      rx[i] = static_cast<uint8_t>(buf & 0xFFU);
    }
  }
  return true;
}

}  // namespace bluefoot::rm48
