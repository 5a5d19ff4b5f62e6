// The two ends of a simulated UART direction carried over LCM: the sender owns the line model and
// publishes what the line delivers (lcmt_uart_bytes); the receiver holds those bytes until their
// arrival time and then hands them to the receiving processor's HostUart. Works the same over
// memq:// (in-process) and udpm:// (multi-process, ttl=0).
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include <bluefoot/lcmt_link_stats.hpp>
#include <bluefoot/lcmt_uart_bytes.hpp>
#include <lcm/lcm-cpp.hpp>

#include "bluefoot/ports/host/host_uart.h"
#include "link/half_duplex.h"
#include "link/uart_line.h"

namespace bluefoot::sim {

/// The LINK_STATS message of one direction of a line: what the line model counted, plus the
/// half-duplex wire's losses where the line is one (`half_duplex`, else nullptr: zeros).
bluefoot::lcmt_link_stats link_stats_message(int64_t utime, const std::string& channel,
                                             const UartLine& line, int64_t bytes_written,
                                             int64_t rx_overruns,
                                             const HalfDuplexCounters* half_duplex);

class LcmUartSender {
 public:
  /// `tx` is the transmitting processor's UART; it must outlive the sender.
  LcmUartSender(lcm::LCM& lcm, std::string channel, const LineConfig& config,
                ports::host::HostUart* tx);
  /// Runs the line over [now_ns, until_ns) and publishes one message if any byte arrived.
  void pump(int64_t now_ns, int64_t until_ns);
  /// Messages published so far (the lockstep clock waits for receivers to see them all).
  int64_t published() const { return seq_; }
  const std::string& channel() const { return channel_; }
  const UartLine& line() const { return line_; }
  /// Counters for lcmt_link_stats; `rx_overruns` comes from the receiving UART.
  bluefoot::lcmt_link_stats stats(int64_t utime, int64_t rx_overruns) const;
  /// On a half-duplex bus: the direction pin's losses of this direction, added to stats().
  void set_half_duplex_counters(const HalfDuplexCounters* c) { half_duplex_ = c; }

 private:
  lcm::LCM& lcm_;
  std::string channel_;
  UartLine line_;
  ports::host::HostUart* tx_;
  const HalfDuplexCounters* half_duplex_ = nullptr;
  int64_t seq_ = 0;
  int64_t written_before_ = 0;
  std::vector<LineByte> batch_;
  bluefoot::lcmt_uart_bytes msg_;
};

class LcmUartReceiver {
 public:
  /// `rx` is the receiving processor's UART; it must outlive the receiver.
  LcmUartReceiver(lcm::LCM& lcm, std::string channel, ports::host::HostUart* rx);
  ~LcmUartReceiver();
  LcmUartReceiver(const LcmUartReceiver&) = delete;
  LcmUartReceiver& operator=(const LcmUartReceiver&) = delete;

  /// Hands every byte that has arrived by `now_ns` to the UART (its overruns are counted there).
  void deliver(int64_t now_ns);
  /// Messages received so far.
  int64_t received() const { return received_; }
  /// Messages whose sequence number showed a gap (lost LCM messages: must stay 0).
  int64_t sequence_gaps() const { return gaps_; }
  const std::string& channel() const { return channel_; }
  const ports::host::HostUart& uart() const { return *rx_; }
  /// A gate every byte passes at its arrival (the half-duplex direction pin): false drops it.
  void set_gate(std::function<bool(const LineByte&)> gate) { gate_ = std::move(gate); }

 private:
  void on_bytes(const lcm::ReceiveBuffer* rbuf, const std::string& chan,
                const bluefoot::lcmt_uart_bytes* msg);

  lcm::LCM& lcm_;
  std::string channel_;
  ports::host::HostUart* rx_;
  lcm::Subscription* sub_ = nullptr;
  std::deque<LineByte> pending_;
  std::function<bool(const LineByte&)> gate_;
  int64_t received_ = 0;
  int64_t gaps_ = 0;
};

}  // namespace bluefoot::sim
