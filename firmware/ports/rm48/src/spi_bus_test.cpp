// RM48 SPI bus against the register file: set-up values and order, chip-select hold, errors.
#include "bluefoot/rm48/spi_bus.h"

#include <gtest/gtest.h>

#include <deque>
#include <vector>

#include "bluefoot/mmio/register_file.h"
#include "bluefoot/rm48/regs/spi.h"

using bluefoot::mmio::RegisterFile;
using namespace bluefoot::rm48;       // NOLINT
using namespace bluefoot::rm48::reg;  // NOLINT

namespace {

/// A loop-back slave: every word written to SPIDAT1 comes back in SPIBUF, inverted.
struct Slave {
  std::vector<uint32_t> dat1;
  std::deque<uint32_t> buf;
  bool dead = false;
  static void on_dat1(void* ctx, uint32_t, uint32_t v, uint32_t* stored) {
    auto* s = static_cast<Slave*>(ctx);
    s->dat1.push_back(v);
    if (!s->dead) {
      s->buf.push_back(~v & 0xFFU);
    }
    *stored = v;
  }
  static uint32_t on_buf(void* ctx, uint32_t, uint32_t) {
    auto* s = static_cast<Slave*>(ctx);
    if (s->buf.empty()) {
      return SPIBUF_RXEMPTY;
    }
    const uint32_t v = s->buf.front();
    s->buf.pop_front();
    return v;
  }
};

const SpiConfig kImuBus{MIBSPI1_BASE, 1000000U, true, false, 0};

TEST(SpiBus, PrescalerNeverExceedsTheRequestedClock) {
  EXPECT_EQ(spi_prescale(110000000, 1000000), 109U);  // 1.000 MHz
  EXPECT_EQ(spi_prescale(110000000, 8000000), 13U);   // 7.86 MHz, not 8.46
  EXPECT_EQ(spi_prescale(110000000, 100), 255U);      // clamped to the 8-bit field
}

TEST(SpiBus, InitConfiguresFormatAndPinsBeforeEnabling) {
  RegisterFile::reset();
  Rm48SpiBus bus(kImuBus, 110000000);
  bus.init();
  const uint32_t b = MIBSPI1_BASE;
  EXPECT_EQ(RegisterFile::peek(b + SPIGCR0), SPIGCR0_NRESET);
  EXPECT_EQ(RegisterFile::peek(b + SPIFMT0), SPIFMT0_POLARITY | (109U << 8) | 8U);
  EXPECT_EQ(RegisterFile::peek(b + MIBSPIE), 0U);
  EXPECT_EQ(RegisterFile::peek(b + SPIDEF), 0xFFU);
  EXPECT_EQ(RegisterFile::peek(b + SPIGCR1), SPIGCR1_SPIEN | SPIGCR1_CLKMOD | SPIGCR1_MASTER);
  const size_t enable = RegisterFile::last_write(b + SPIGCR1);
  EXPECT_EQ(enable + 1, RegisterFile::write_count());
  EXPECT_EQ(RegisterFile::write_at(RegisterFile::find_write(b + SPIGCR1)).value & SPIGCR1_SPIEN,
            0U);
}

TEST(SpiBus, TransferHoldsChipSelectUntilTheLastByte) {
  RegisterFile::reset();
  Slave slave;
  RegisterFile::set_write_hook(MIBSPI1_BASE + SPIDAT1, Slave::on_dat1, &slave);
  RegisterFile::set_read_hook(MIBSPI1_BASE + SPIBUF, Slave::on_buf, &slave);
  Rm48SpiBus bus(kImuBus, 110000000);
  bus.init();
  const uint8_t tx[3] = {0x8F, 0x00, 0x55};
  uint8_t rx[3] = {};
  ASSERT_TRUE(bus.transfer(tx, rx, 3));
  ASSERT_EQ(slave.dat1.size(), 3U);
  EXPECT_NE(slave.dat1[0] & SPIDAT1_CSHOLD, 0U);
  EXPECT_NE(slave.dat1[1] & SPIDAT1_CSHOLD, 0U);
  EXPECT_EQ(slave.dat1[2] & SPIDAT1_CSHOLD, 0U);
  EXPECT_EQ((slave.dat1[0] >> SPIDAT1_CSNR_S) & 0xFFU, 0xFEU);  // SCS0 active (low)
  EXPECT_EQ(slave.dat1[0] & 0xFFU, 0x8FU);
  EXPECT_EQ(rx[0], 0x70);
  EXPECT_EQ(rx[2], 0xAA);
}

TEST(SpiBus, ASilentBusTimesOutReleasesTheSelectAndCounts) {
  RegisterFile::reset();
  Slave slave;
  slave.dead = true;
  RegisterFile::set_write_hook(MIBSPI1_BASE + SPIDAT1, Slave::on_dat1, &slave);
  RegisterFile::set_read_hook(MIBSPI1_BASE + SPIBUF, Slave::on_buf, &slave);
  Rm48SpiBus bus(kImuBus, 110000000);
  bus.init();
  const uint8_t tx[4] = {1, 2, 3, 4};
  const size_t reads_before = RegisterFile::read_count();
  EXPECT_FALSE(bus.transfer(tx, nullptr, 4, 100));
  EXPECT_LE(RegisterFile::read_count() - reads_before, 101U);
  EXPECT_EQ(bus.errors(), 1U);
  ASSERT_EQ(slave.dat1.size(), 2U);
  EXPECT_EQ(slave.dat1.back() & SPIDAT1_CSHOLD, 0U);
}

}  // namespace
