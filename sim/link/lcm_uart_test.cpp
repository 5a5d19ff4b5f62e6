#include "link/lcm_uart.h"

#include <gtest/gtest.h>

#include "harness/sil_harness.h"

namespace bluefoot::sim {
namespace {

TEST(LcmUart, BytesCrossMemqAndArriveAtTheirTime) {
  lcm::LCM lcm("memq://");
  ASSERT_TRUE(lcm.good());
  ports::host::HostUart tx(223400), rx(223400);
  LineConfig cfg;
  cfg.baud_bps = 223400;
  LcmUartSender sender(lcm, "UART_TEST", cfg, &tx);
  LcmUartReceiver receiver(lcm, "UART_TEST", &rx);
  const uint8_t msg[5] = {1, 2, 3, 4, 5};
  ASSERT_EQ(tx.write(msg, 5), 5u);
  sender.pump(0, 1000000);
  while (lcm.handleTimeout(0) > 0) {
  }
  EXPECT_EQ(receiver.received(), 1);
  // 5 bytes at 223.4 kbaud: the last stop bit at 5 * 44.76 us = 224 us.
  receiver.deliver(200000);
  EXPECT_EQ(rx.available(), 4u);
  receiver.deliver(230000);
  uint8_t out[8];
  ASSERT_EQ(rx.read(out, 8), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(out[i], msg[i]);
  }
  EXPECT_EQ(receiver.sequence_gaps(), 0);
}

TEST(SilHarness, ProcessorsStepAtTheirRatesAndTalk) {
  lcm::LCM lcm("memq://");
  SilHarness h(lcm);
  SimProcessor& a = h.add_processor("a", 10000);  // 100 Hz
  SimProcessor& b = h.add_processor("b", 20000);  // 50 Hz
  LineConfig cfg;
  cfg.baud_bps = 115200;
  h.connect("UART_A_B", "a", hal::UartId::kMotionBrain, "b", hal::UartId::kLowerBrain, cfg);
  hal::Hal ha = a.board.hal();
  hal::Hal hb = b.board.hal();
  uint8_t counter = 0;
  int64_t got = 0;
  a.step = [&] {
    ha.uart_for(hal::UartId::kMotionBrain)->write(&counter, 1);
    ++counter;
  };
  b.step = [&] {
    uint8_t buf[16];
    const size_t n = hb.uart_for(hal::UartId::kLowerBrain)->read(buf, sizeof(buf));
    for (size_t i = 0; i < n; ++i) {
      EXPECT_EQ(buf[i], static_cast<uint8_t>(got & 0xFF));
      ++got;
    }
  };
  for (int i = 0; i < 1000; ++i) {
    h.step();
  }
  EXPECT_EQ(a.steps, 100);
  EXPECT_EQ(b.steps, 50);
  // b reads at 0, 20, ..., 980 ms; by 980 ms it has every byte written up to 970 ms.
  EXPECT_EQ(got, 98);
}

}  // namespace
}  // namespace bluefoot::sim
