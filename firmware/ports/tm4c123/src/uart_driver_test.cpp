// TM4C123 UART driver against the simulated register file: the init sequence writes what the
// datasheet prescribes, bytes move through UARTDR honouring the flags, the half-duplex pin turns
// only after BUSY clears.
#include "bluefoot/tm4c123/uart_driver.h"

#include <gtest/gtest.h>

#include <deque>
#include <vector>

#include "../board/autopilot_board.h"
#include "bluefoot/mmio/register_file.h"
#include "bluefoot/tm4c123/regs/core.h"
#include "bluefoot/tm4c123/regs/gpio.h"
#include "bluefoot/tm4c123/regs/sysctl.h"
#include "bluefoot/tm4c123/regs/uart.h"

using bluefoot::mmio::RegisterFile;
using namespace bluefoot::tm4c123;       // NOLINT
using namespace bluefoot::tm4c123::reg;  // NOLINT

namespace {

/// A PL011-like model: RX FIFO popped by reads of UARTDR, TX bytes captured on writes.
struct UartModel {
  explicit UartModel(uint32_t b) : base(b) {}
  uint32_t base;
  std::deque<uint32_t> rx;
  std::deque<uint8_t> tx_fifo;
  std::vector<uint8_t> sent;
  bool busy_hold = false;  ///< the test keeps BUSY set (last frame still shifting out)

  static uint32_t read_dr(void* ctx, uint32_t, uint32_t) {
    auto* m = static_cast<UartModel*>(ctx);
    if (m->rx.empty()) {
      return 0;
    }
    const uint32_t v = m->rx.front();
    m->rx.pop_front();
    return v;
  }
  static void write_dr(void* ctx, uint32_t, uint32_t v, uint32_t* stored) {
    auto* m = static_cast<UartModel*>(ctx);
    m->tx_fifo.push_back(static_cast<uint8_t>(v));
    *stored = v;
  }
  static uint32_t read_fr(void* ctx, uint32_t, uint32_t) {
    auto* m = static_cast<UartModel*>(ctx);
    uint32_t fr = 0;
    fr |= m->rx.empty() ? UARTFR_RXFE : 0U;
    fr |= m->tx_fifo.size() >= 16 ? UARTFR_TXFF : 0U;
    fr |= m->tx_fifo.empty() ? UARTFR_TXFE : 0U;
    fr |= (!m->tx_fifo.empty() || m->busy_hold) ? UARTFR_BUSY : 0U;
    return fr;
  }
  /// The shift register sends everything in the FIFO.
  void shift_out() {
    while (!tx_fifo.empty()) {
      sent.push_back(tx_fifo.front());
      tx_fifo.pop_front();
    }
  }
  void attach() {
    RegisterFile::set_read_hook(base + UARTDR, read_dr, this);
    RegisterFile::set_write_hook(base + UARTDR, write_dr, this);
    RegisterFile::set_read_hook(base + UARTFR, read_fr, this);
  }
};

void peripherals_ready() {
  RegisterFile::poke(SYSCTL_PRUART, 0xFF);
  RegisterFile::poke(SYSCTL_PRGPIO, 0x3F);
}

class UartTest : public ::testing::Test {
 protected:
  void SetUp() override {
    RegisterFile::reset();
    peripherals_ready();
  }
};

TEST(UartBaudDivisor, MatchesTheDatasheetFormulaForEveryBoardRate) {
  // BRD = 80 MHz / (16 baud); FBRD = round(frac * 64) (docs/hardware_facts.md 2).
  EXPECT_EQ(uart_baud_divisor(80000000, 1000000).ibrd, 5U);
  EXPECT_EQ(uart_baud_divisor(80000000, 1000000).fbrd, 0U);
  EXPECT_EQ(uart_baud_divisor(80000000, 57600).ibrd, 86U);
  EXPECT_EQ(uart_baud_divisor(80000000, 57600).fbrd, 52U);
  EXPECT_EQ(uart_baud_divisor(80000000, 115200).ibrd, 43U);
  EXPECT_EQ(uart_baud_divisor(80000000, 115200).fbrd, 26U);
  EXPECT_EQ(uart_baud_divisor(80000000, 9600).ibrd, 520U);
  EXPECT_EQ(uart_baud_divisor(80000000, 9600).fbrd, 53U);
  EXPECT_EQ(uart_baud_divisor(16000000, 1000000).ibrd, 1U);
  EXPECT_EQ(uart_baud_divisor(16000000, 1000000).fbrd, 0U);
  // The RM48 link: 80e6 / (16 * 223400) = 22.38 -> 22, round(0.381 * 64) = 24.
  EXPECT_EQ(uart_baud_divisor(80000000, 223400).ibrd, 22U);
  EXPECT_EQ(uart_baud_divisor(80000000, 223400).fbrd, 24U);
}

TEST_F(UartTest, InitGatesClocksMuxesPinsSetsDivisorsAndEnablesLast) {
  Tm4cUart uart(board::kUartGroundStation, 80000000);
  ASSERT_TRUE(uart.init());
  const uint32_t u = UART0_BASE;
  EXPECT_NE(RegisterFile::peek(SYSCTL_RCGCUART) & 1U, 0U);
  EXPECT_NE(RegisterFile::peek(SYSCTL_RCGCGPIO) & 1U, 0U);  // port A
  EXPECT_EQ(RegisterFile::peek(GPIO_PORTA_BASE + GPIOAFSEL) & 0x3U, 0x3U);
  EXPECT_EQ(RegisterFile::peek(GPIO_PORTA_BASE + GPIOPCTL) & 0xFFU, 0x11U);
  EXPECT_EQ(RegisterFile::peek(GPIO_PORTA_BASE + GPIODEN) & 0x3U, 0x3U);
  EXPECT_EQ(RegisterFile::peek(u + UARTIBRD), 86U);
  EXPECT_EQ(RegisterFile::peek(u + UARTFBRD), 52U);
  EXPECT_EQ(RegisterFile::peek(u + UARTLCRH), UARTLCRH_WLEN_8 | UARTLCRH_FEN);
  EXPECT_EQ(RegisterFile::peek(u + UARTCTL), UARTCTL_RXE | UARTCTL_TXE | UARTCTL_UARTEN);
  // Order: clock gating before any UART register; the UART disabled before the divisors;
  // LCRH after IBRD/FBRD; the enable is the last UART write.
  const size_t gate = RegisterFile::find_write(SYSCTL_RCGCUART);
  const size_t disable = RegisterFile::find_write(u + UARTCTL);
  const size_t ibrd = RegisterFile::find_write(u + UARTIBRD);
  const size_t fbrd = RegisterFile::find_write(u + UARTFBRD);
  const size_t lcrh = RegisterFile::find_write(u + UARTLCRH);
  const size_t enable = RegisterFile::last_write(u + UARTCTL);
  EXPECT_LT(gate, disable);
  EXPECT_EQ(RegisterFile::write_at(disable).value & UARTCTL_UARTEN, 0U);
  EXPECT_LT(disable, ibrd);
  EXPECT_LT(ibrd, lcrh);
  EXPECT_LT(fbrd, lcrh);
  for (size_t i = enable + 1; i < RegisterFile::write_count(); ++i) {
    const uint32_t a = RegisterFile::write_at(i).addr;
    EXPECT_FALSE(a >= u && a < u + 0x1000) << "UART register written after the enable";
  }
  EXPECT_NE(RegisterFile::peek(NVIC_EN0) & (1U << (INT_UART0 - 16U)), 0U);
}

TEST_F(UartTest, InitFailsWhenThePeripheralNeverReportsReady) {
  RegisterFile::poke(SYSCTL_PRUART, 0);
  Tm4cUart uart(board::kUartGroundStation, 80000000);
  EXPECT_FALSE(uart.init());
  EXPECT_EQ(RegisterFile::peek(UART0_BASE + UARTCTL), 0U);  // never enabled
}

TEST_F(UartTest, ServoBusUnlocksPd7AndUsesEndOfTransmission) {
  Tm4cUart uart(board::kUartServoBus, 80000000);
  ASSERT_TRUE(uart.init());
  EXPECT_EQ(RegisterFile::peek(GPIO_PORTD_BASE + GPIOLOCK), GPIO_LOCK_KEY);
  EXPECT_NE(RegisterFile::peek(GPIO_PORTD_BASE + GPIOCR) & 0x80U, 0U);
  EXPECT_LT(RegisterFile::find_write(GPIO_PORTD_BASE + GPIOCR),
            RegisterFile::find_write(GPIO_PORTD_BASE + GPIOAFSEL));
  EXPECT_EQ(RegisterFile::peek(UART2_BASE + UARTIBRD), 5U);
  EXPECT_EQ(RegisterFile::peek(UART2_BASE + UARTFBRD), 0U);
  EXPECT_NE(RegisterFile::peek(UART2_BASE + UARTCTL) & UARTCTL_EOT, 0U);
}

TEST_F(UartTest, ReceiveMovesBytesIntoTheRingAndCountsErrorsAndOverruns) {
  UartModel m(UART0_BASE);
  m.attach();
  Tm4cUart uart(board::kUartGroundStation, 80000000);
  ASSERT_TRUE(uart.init());
  m.rx = {0x41, 0x42, UARTDR_FE | 0x43, UARTDR_OE | 0x44};
  uart.isr();
  EXPECT_EQ(uart.available(), 3U);  // the framing-error byte is dropped
  EXPECT_EQ(uart.rx_errors(), 1U);
  EXPECT_EQ(uart.rx_overruns(), 1U);
  uint8_t out[8] = {};
  ASSERT_EQ(uart.read(out, sizeof(out)), 3U);
  EXPECT_EQ(out[0], 0x41);
  EXPECT_EQ(out[1], 0x42);
  EXPECT_EQ(out[2], 0x44);
  // A full ring drops and counts, never overwrites.
  for (uint32_t i = 0; i < Tm4cUart::kRingBytes + 5; ++i) {
    m.rx.push_back(i & 0xFFU);
    if (m.rx.size() == 16) {
      uart.isr();
    }
  }
  uart.isr();
  EXPECT_EQ(uart.available(), Tm4cUart::kRingBytes);
  EXPECT_EQ(uart.rx_overruns(), 1U + 5U);
}

TEST_F(UartTest, TransmitFillsTheFifoOnlyWhileNotFull) {
  UartModel m(UART0_BASE);
  m.attach();
  Tm4cUart uart(board::kUartGroundStation, 80000000);
  ASSERT_TRUE(uart.init());
  uint8_t data[40];
  for (int i = 0; i < 40; ++i) {
    data[i] = static_cast<uint8_t>(i);
  }
  EXPECT_EQ(uart.write(data, 40), 40U);
  EXPECT_EQ(m.tx_fifo.size(), 16U);  // stopped at TXFF
  EXPECT_NE(RegisterFile::peek(UART0_BASE + UARTIM) & UART_INT_TX, 0U);
  EXPECT_FALSE(uart.tx_complete());
  for (int k = 0; k < 4; ++k) {
    m.shift_out();
    uart.isr();
  }
  m.shift_out();
  ASSERT_EQ(m.sent.size(), 40U);
  for (int i = 0; i < 40; ++i) {
    EXPECT_EQ(m.sent[i], i);
  }
  EXPECT_TRUE(uart.tx_complete());
  EXPECT_EQ(RegisterFile::peek(UART0_BASE + UARTIM) & UART_INT_TX, 0U);
}

TEST_F(UartTest, HalfDuplexPinTurnsToReceiveOnlyAfterBusyClears) {
  UartModel m(UART2_BASE);
  m.attach();
  Tm4cUart uart(board::kUartServoBus, 80000000);
  ASSERT_TRUE(uart.init());
  const uint32_t dir_data = GPIO_PORTD_BASE + GPIODATA_MASKED(1U << 2);
  EXPECT_EQ(RegisterFile::peek(dir_data), 0U);  // listening after init
  const uint8_t ping[6] = {0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB};
  const size_t before = RegisterFile::write_count();
  ASSERT_EQ(uart.write(ping, 6), 6U);
  // The UART interrupt is masked from before the direction switch until the FIFO is filled.
  const uint32_t irq_bit = 1U << ((INT_UART2 - 16U) % 32U);
  const uint32_t dis = NVIC_DIS0 + 4U * ((INT_UART2 - 16U) / 32U);
  const uint32_t en = NVIC_EN0 + 4U * ((INT_UART2 - 16U) / 32U);
  const size_t masked = RegisterFile::find_write(dis, before);
  const size_t unmasked = RegisterFile::find_write(en, before);
  ASSERT_LT(masked, RegisterFile::write_count());
  EXPECT_EQ(RegisterFile::write_at(masked).value, irq_bit);
  EXPECT_LT(masked, RegisterFile::find_write(dir_data, before));
  EXPECT_GT(unmasked, RegisterFile::last_write(UART2_BASE + UARTDR));
  EXPECT_EQ(RegisterFile::peek(dir_data), 1U << 2);  // driving before the first byte
  EXPECT_LT(RegisterFile::find_write(dir_data, 1), RegisterFile::find_write(UART2_BASE + UARTDR));
  // FIFO drained but the last frame is still in the shift register: BUSY set, pin stays.
  m.busy_hold = true;
  m.shift_out();
  uart.isr();
  EXPECT_EQ(RegisterFile::peek(dir_data), 1U << 2);
  EXPECT_FALSE(uart.tx_complete());
  // Stop bit out: BUSY clears, the EOT interrupt turns the bus around.
  m.busy_hold = false;
  uart.isr();
  EXPECT_EQ(RegisterFile::peek(dir_data), 0U);
  EXPECT_TRUE(uart.tx_complete());
  EXPECT_EQ(m.sent.size(), 6U);
}

}  // namespace
