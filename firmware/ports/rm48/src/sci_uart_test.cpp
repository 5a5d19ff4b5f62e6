// RM48 SCI driver and RTI clock against the register file.
#include "bluefoot/rm48/sci_uart.h"

#include <gtest/gtest.h>

#include "bluefoot/mmio/register_file.h"
#include "bluefoot/rm48/regs/sci.h"
#include "bluefoot/rm48/regs/vim.h"

using bluefoot::mmio::RegisterFile;
using namespace bluefoot::rm48;       // NOLINT
using namespace bluefoot::rm48::reg;  // NOLINT

namespace {

TEST(SciBaud, MatchesHalcogensFormula) {
  EXPECT_EQ(sci_baud_value(80000000, 9600), 520U);  // docs/hardware_facts.md 3 example
  // 110 MHz / (16 * 223400) = 30.77 -> 31 - 1 = 30 (actual 221 774 bit/s, -0.73 %).
  EXPECT_EQ(sci_baud_value(110000000, 223400), 30U);
  EXPECT_EQ(sci_baud_value(110000000, 115200), 59U);
}

TEST(Sci, InitHoldsResetWhileConfiguringAndReleasesItLast) {
  RegisterFile::reset();
  Rm48Sci sci({SCILIN_BASE, VIM_CH_LIN_LVL0, 223400}, 110000000);
  sci.init();
  const uint32_t b = SCILIN_BASE;
  EXPECT_EQ(RegisterFile::peek(b + SCIGCR0), SCIGCR0_RESET_OUT);
  EXPECT_EQ(RegisterFile::peek(b + SCIBRS), 30U);
  EXPECT_EQ(RegisterFile::peek(b + SCIFORMAT), 7U);
  const uint32_t gcr1 = RegisterFile::peek(b + SCIGCR1);
  EXPECT_EQ(gcr1, SCIGCR1_TXENA | SCIGCR1_RXENA | SCIGCR1_CLOCK | SCIGCR1_TIMING | SCIGCR1_SWNRST);
  EXPECT_EQ(gcr1 & (SCIGCR1_STOP | SCIGCR1_PARITY_ENA), 0U);  // 8N1
  const size_t release = RegisterFile::last_write(b + SCIGCR1);
  EXPECT_LT(RegisterFile::find_write(b + SCIBRS), release);
  EXPECT_LT(RegisterFile::find_write(b + SCIFORMAT), release);
  for (size_t i = release + 1; i < RegisterFile::write_count(); ++i) {
    const uint32_t a = RegisterFile::write_at(i).addr;
    EXPECT_FALSE(a >= b && a < b + 0x100) << "SCI written after SWnRST";
  }
  EXPECT_NE(RegisterFile::peek(VIM_REQENASET0) & (1U << VIM_CH_LIN_LVL0), 0U);
}

TEST(Sci, ReceivesThroughRdAndTransmitsOneBytePerTxReady) {
  RegisterFile::reset();
  Rm48Sci sci({SCI_BASE, VIM_CH_SCI_LVL0, 223400}, 110000000);
  sci.init();
  const uint32_t b = SCI_BASE;
  RegisterFile::poke(b + SCIFLR, SCIFLR_RXRDY);
  RegisterFile::poke(b + SCIRD, 0x5A);
  sci.isr();
  uint8_t out[4] = {};
  ASSERT_EQ(sci.read(out, 4), 1U);
  EXPECT_EQ(out[0], 0x5A);
  // Transmitter busy: write() queues and arms the TX interrupt; nothing in TD yet.
  RegisterFile::poke(b + SCIFLR, 0);
  const uint8_t msg[3] = {1, 2, 3};
  ASSERT_EQ(sci.write(msg, 3), 3U);
  EXPECT_EQ(RegisterFile::find_write(b + SCITD), RegisterFile::write_count());
  EXPECT_FALSE(sci.tx_complete());
  for (uint8_t expect = 1; expect <= 3; ++expect) {
    RegisterFile::poke(b + SCIFLR, SCIFLR_TXRDY);
    sci.isr();
    EXPECT_EQ(RegisterFile::peek(b + SCITD), expect);
  }
  RegisterFile::poke(b + SCIFLR, SCIFLR_TXRDY | SCIFLR_TXEMPTY);
  sci.isr();
  EXPECT_TRUE(sci.tx_complete());
  // Overrun flag: counted and cleared.
  RegisterFile::poke(b + SCIFLR, SCIFLR_OE);
  sci.isr();
  EXPECT_EQ(sci.rx_overruns(), 1U);
  // Safe state: no more bytes accepted.
  sci.block_tx();
  EXPECT_EQ(sci.write(msg, 3), 0U);
}

}  // namespace
