// RingUart: what every chip UART driver inherits (receive ring, counted losses, read side).
#include "bluefoot/ports/ring_uart.h"

#include <gtest/gtest.h>

namespace {

/// The smallest driver: "ISR" calls from the test, write() straight into the TX ring.
class TestUart final : public bluefoot::ports::RingUart<8> {
 public:
  size_t write(const uint8_t* data, size_t len) override { return tx_.write(data, len); }
  bool tx_complete() const override { return tx_.empty(); }
  uint32_t baud() const override { return 115200; }
  using RingUart::count_overrun;
  using RingUart::count_rx_error;
  using RingUart::receive;
};

TEST(RingUart, DeliversReceivedBytesInOrderAndCountsWhatAFullRingDrops) {
  TestUart uart;
  for (uint8_t b = 1; b <= 10; ++b) {
    uart.receive(b);
  }
  EXPECT_EQ(uart.available(), 8U);
  EXPECT_EQ(uart.rx_overruns(), 2U);  // bytes 9 and 10: counted, never silent
  uint8_t out[16] = {};
  ASSERT_EQ(uart.read(out, 3), 3U);
  EXPECT_EQ(out[0], 1);
  EXPECT_EQ(out[2], 3);
  ASSERT_EQ(uart.read(out, sizeof out), 5U);
  EXPECT_EQ(out[4], 8);
  EXPECT_EQ(uart.available(), 0U);
  EXPECT_EQ(uart.read(out, sizeof out), 0U);
}

TEST(RingUart, HardwareOverrunsAndLineErrorsAreCountedApart) {
  TestUart uart;
  uart.count_overrun();
  uart.count_rx_error();
  uart.count_rx_error();
  EXPECT_EQ(uart.rx_overruns(), 1U);
  EXPECT_EQ(uart.rx_errors(), 2U);
  EXPECT_EQ(uart.available(), 0U);  // an errored frame is not delivered
}

TEST(RingUart, TransmitRingIsTheDriversOwn) {
  TestUart uart;
  const uint8_t data[12] = {};
  EXPECT_EQ(uart.write(data, sizeof data), 8U);  // ring capacity: the rest is not accepted
  EXPECT_FALSE(uart.tx_complete());
  bluefoot::hal::Uart& as_hal = uart;
  EXPECT_EQ(as_hal.available(), 0U);
  EXPECT_EQ(as_hal.baud(), 115200U);
}

}  // namespace
