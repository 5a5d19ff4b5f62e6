#include "link/uart_line.h"

#include <gtest/gtest.h>

#include <cmath>

namespace bluefoot::sim {
namespace {

using ports::host::HostUart;

// Feeds `n` bytes through a line in 1 ms ticks, keeping the transmitter's ring topped up.
std::vector<LineByte> run_line(UartLine& line, HostUart& tx, int64_t n, int64_t* ticks = nullptr) {
  std::vector<LineByte> out;
  int64_t written = 0;
  int64_t t_ns = 0;
  while (written < n || tx.tx_pending() > 0) {
    while (written < n) {
      const uint8_t b = static_cast<uint8_t>(written & 0xFF);
      if (tx.write(&b, 1) != 1) {
        break;
      }
      ++written;
    }
    line.pump(tx, t_ns, t_ns + 1000000, out);
    t_ns += 1000000;
  }
  if (ticks != nullptr) {
    *ticks = t_ns / 1000000;
  }
  return out;
}

TEST(UartLine, BytesArriveInOrderAtTheBaudRate) {
  LineConfig cfg;
  cfg.baud_bps = 1000000;
  cfg.latency_ns = 250000;
  UartLine line(cfg);
  HostUart tx(cfg.baud_bps);
  const std::vector<LineByte> out = run_line(line, tx, 300);
  ASSERT_EQ(out.size(), 300u);
  for (size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i].value, static_cast<uint8_t>(i & 0xFF));
    // 10 bits per byte at 1 Mbps: byte i's stop bit at (i + 1) * 10 us, plus the latency.
    EXPECT_EQ(out[i].arrival_ns, static_cast<int64_t>(i + 1) * 10000 + 250000) << i;
  }
}

TEST(UartLine, ThroughputIsTheBaudRateOverTenBits) {
  LineConfig cfg;
  cfg.baud_bps = 57600;
  UartLine line(cfg);
  HostUart tx(cfg.baud_bps);
  int64_t ticks = 0;
  const std::vector<LineByte> out = run_line(line, tx, 5760, &ticks);
  ASSERT_EQ(out.size(), 5760u);
  // 5760 bytes at 5760 bytes/s take one second.
  EXPECT_NEAR(static_cast<double>(out.back().arrival_ns), 1e9, 1.0);
  EXPECT_EQ(ticks, 1000);
}

TEST(UartLine, TxCompleteOnlyAfterTheLastStopBit) {
  LineConfig cfg;
  cfg.baud_bps = 9600;  // 1.04 ms per byte: one byte spans a tick boundary
  UartLine line(cfg);
  HostUart tx(cfg.baud_bps);
  std::vector<LineByte> out;
  const uint8_t b = 1;
  tx.write(&b, 1);
  line.pump(tx, 0, 1000000, out);
  EXPECT_FALSE(tx.tx_complete());
  line.pump(tx, 1000000, 2000000, out);
  EXPECT_TRUE(tx.tx_complete());
}

TEST(UartLine, BitErrorsAtTheConfiguredRate) {
  LineConfig cfg;
  cfg.baud_bps = 1000000;
  cfg.faults.bit_error_rate = 1e-3;
  cfg.seed = 42;
  UartLine line(cfg);
  HostUart tx(cfg.baud_bps);
  const int64_t n = 200000;
  const std::vector<LineByte> out = run_line(line, tx, n);
  ASSERT_EQ(static_cast<int64_t>(out.size()), n);
  int64_t flipped = 0;
  for (size_t i = 0; i < out.size(); ++i) {
    flipped += __builtin_popcount(out[i].value ^ static_cast<uint8_t>(i & 0xFF));
  }
  EXPECT_EQ(flipped, line.stats().bits_flipped);
  const double expected = 8.0 * static_cast<double>(n) * 1e-3;  // 1600
  EXPECT_NEAR(static_cast<double>(flipped), expected, 5.0 * std::sqrt(expected));
}

TEST(UartLine, DropsAtTheConfiguredRateAndSeedsReproduce) {
  LineConfig cfg;
  cfg.baud_bps = 1000000;
  cfg.faults.drop_probability = 0.02;
  cfg.seed = 7;
  UartLine a(cfg), b(cfg);
  cfg.seed = 8;
  UartLine c(cfg);
  HostUart ta(1000000), tb(1000000), tc(1000000);
  const int64_t n = 100000;
  const auto oa = run_line(a, ta, n);
  const auto ob = run_line(b, tb, n);
  const auto oc = run_line(c, tc, n);
  const double expected = 0.02 * static_cast<double>(n);
  const double sd = std::sqrt(expected * 0.98);
  EXPECT_NEAR(static_cast<double>(a.stats().bytes_dropped), expected, 5.0 * sd);
  EXPECT_EQ(static_cast<int64_t>(oa.size()) + a.stats().bytes_dropped, n);
  ASSERT_EQ(oa.size(), ob.size());
  for (size_t i = 0; i < oa.size(); ++i) {
    ASSERT_EQ(oa[i].arrival_ns, ob[i].arrival_ns);
  }
  EXPECT_NE(a.stats().bytes_dropped, c.stats().bytes_dropped);
}

TEST(UartLine, CutWindowLosesExactlyTheBytesInside) {
  LineConfig cfg;
  cfg.baud_bps = 1000000;
  cfg.faults.cut_start_ns = 10000000;  // 10 ms .. 20 ms: 1000 byte times at 10 us
  cfg.faults.cut_end_ns = 20000000;
  UartLine line(cfg);
  HostUart tx(cfg.baud_bps);
  const auto out = run_line(line, tx, 5000);
  EXPECT_EQ(line.stats().bytes_cut, 1000);
  EXPECT_EQ(out.size(), 4000u);
  for (const LineByte& b : out) {
    EXPECT_TRUE(b.arrival_ns <= 10000000 || b.arrival_ns > 20000000);
  }
}

}  // namespace
}  // namespace bluefoot::sim
