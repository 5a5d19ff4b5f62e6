#include "link/lcm_uart.h"

#include <utility>

namespace bluefoot::sim {

LcmUartSender::LcmUartSender(lcm::LCM& lcm, std::string channel, const LineConfig& config,
                             ports::host::HostUart* tx)
    : lcm_(lcm), channel_(std::move(channel)), line_(config), tx_(tx) {}

void LcmUartSender::pump(int64_t now_ns, int64_t until_ns) {
  batch_.clear();
  line_.pump(*tx_, now_ns, until_ns, batch_);
  if (batch_.empty()) {
    return;
  }
  msg_.utime = now_ns / 1000;
  msg_.seq = seq_++;
  msg_.num_bytes = static_cast<int32_t>(batch_.size());
  msg_.data.resize(batch_.size());
  msg_.arrival_ns.resize(batch_.size());
  for (size_t i = 0; i < batch_.size(); ++i) {
    msg_.data[i] = batch_[i].value;
    msg_.arrival_ns[i] = batch_[i].arrival_ns;
  }
  lcm_.publish(channel_, &msg_);
}

bluefoot::lcmt_link_stats link_stats_message(int64_t utime, const std::string& channel,
                                             const UartLine& line, int64_t bytes_written,
                                             int64_t rx_overruns,
                                             const HalfDuplexCounters* half_duplex) {
  bluefoot::lcmt_link_stats s;
  const LineStats& l = line.stats();
  s.utime = utime;
  s.link = channel;
  s.baud = static_cast<int32_t>(line.config().baud_bps);
  s.bytes_written = bytes_written;
  s.bytes_sent = l.bytes_sent;
  s.bytes_dropped = l.bytes_dropped;
  s.bytes_cut = l.bytes_cut;
  s.bytes_corrupted = l.bytes_corrupted;
  s.bits_flipped = l.bits_flipped;
  s.rx_overruns = rx_overruns;
  s.bytes_blocked = half_duplex != nullptr ? half_duplex->blocked : 0;
  s.bytes_truncated = half_duplex != nullptr ? half_duplex->truncated : 0;
  s.collisions = half_duplex != nullptr ? half_duplex->collisions : 0;
  return s;
}

bluefoot::lcmt_link_stats LcmUartSender::stats(int64_t utime, int64_t rx_overruns) const {
  return link_stats_message(utime, channel_, line_,
                            line_.stats().bytes_sent + static_cast<int64_t>(tx_->tx_pending()),
                            rx_overruns, half_duplex_);
}

LcmUartReceiver::LcmUartReceiver(lcm::LCM& lcm, std::string channel, ports::host::HostUart* rx)
    : lcm_(lcm), channel_(std::move(channel)), rx_(rx) {
  sub_ = lcm_.subscribe(channel_, &LcmUartReceiver::on_bytes, this);
}

LcmUartReceiver::~LcmUartReceiver() {
  if (sub_ != nullptr) {
    lcm_.unsubscribe(sub_);
  }
}

void LcmUartReceiver::on_bytes(const lcm::ReceiveBuffer*, const std::string&,
                               const bluefoot::lcmt_uart_bytes* msg) {
  if (msg->seq != received_) {
    ++gaps_;
  }
  ++received_;
  const size_t n = static_cast<size_t>(msg->num_bytes);
  for (size_t i = 0; i < n && i < msg->data.size() && i < msg->arrival_ns.size(); ++i) {
    pending_.push_back(LineByte{msg->data[i], msg->arrival_ns[i]});
  }
}

void LcmUartReceiver::deliver(int64_t now_ns) {
  while (!pending_.empty() && pending_.front().arrival_ns <= now_ns) {
    if (!gate_ || gate_(pending_.front())) {
      rx_->push_rx(pending_.front().value);
    }
    pending_.pop_front();
  }
}

}  // namespace bluefoot::sim
