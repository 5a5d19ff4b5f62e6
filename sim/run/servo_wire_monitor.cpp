#include "run/servo_wire_monitor.h"

#include "bluefoot/ax12/parser.h"
#include "bluefoot/ax12/protocol.h"

namespace bluefoot::sim {

ServoWireMonitor::ServoWireMonitor(lcm::LCM& lcm, const std::string& channel, int servo_count,
                                   uint8_t first_id)
    : lcm_(lcm), servo_count_(servo_count), first_id_(first_id) {
  sub_ = lcm_.subscribe(channel, &ServoWireMonitor::on_bytes, this);
}

ServoWireMonitor::~ServoWireMonitor() {
  lcm_.unsubscribe(sub_);
}

void ServoWireMonitor::on_bytes(const lcm::ReceiveBuffer*, const std::string&,
                                const bluefoot::lcmt_uart_bytes* m) {
  for (size_t i = 0; i < m->data.size() && i < m->arrival_ns.size(); ++i) {
    on_byte(m->data[i], m->arrival_ns[i]);
  }
}

void ServoWireMonitor::on_byte(uint8_t b, int64_t t_ns) {
  // Hunt for FF FF ID (ID != FF), then LEN + 4 bytes in all.
  buf_.push_back(b);
  if (buf_.size() == 1 && b != ax12::kHeader) {
    buf_.clear();
    return;
  }
  if (buf_.size() == 2 && b != ax12::kHeader) {
    buf_.clear();
    return;
  }
  if (buf_.size() == 3 && b == ax12::kHeader) {
    buf_.erase(buf_.begin());  // FF FF FF: the first was not a header
    return;
  }
  if (buf_.size() >= 4 && buf_.size() == buf_[3] + 4u) {
    on_packet(buf_.data(), buf_.size(), t_ns);
    buf_.clear();
  }
}

void ServoWireMonitor::on_packet(const uint8_t* p, size_t n, int64_t t_ns) {
  ax12::Packet pkt{};
  if (ax12::parse_packet(p, n, &pkt) != ax12::ParseError::kOk) {
    ++bad_;
    return;
  }
  ++packets_;
  const uint32_t all = (servo_count_ >= 32 ? 0xFFFFFFFFu : (1u << servo_count_) - 1u);
  if (pkt.code == static_cast<uint8_t>(ax12::Instruction::kSyncWrite) && pkt.n_params >= 2 &&
      pkt.params[0] == ax12::kGoalPosition &&
      pkt.n_params == 2 + static_cast<size_t>(servo_count_) * (1u + pkt.params[1])) {
    if (in_cycle_ && read_mask_ == all) {
      ++full_cycles_;
      if (first_end_ns_ < 0) {
        first_end_ns_ = t_ns;
      }
      last_end_ns_ = t_ns;
    }
    ++sync_writes_;
    in_cycle_ = true;
    read_mask_ = 0;
    return;
  }
  if (in_cycle_ && pkt.code == static_cast<uint8_t>(ax12::Instruction::kRead) &&
      pkt.n_params == 2 && pkt.params[0] == ax12::kPresentPosition && pkt.id >= first_id_ &&
      pkt.id < first_id_ + servo_count_) {
    read_mask_ |= 1u << (pkt.id - first_id_);
  }
}

double ServoWireMonitor::cycle_hz() const {
  if (full_cycles_ < 2 || last_end_ns_ <= first_end_ns_) {
    return 0.0;
  }
  return static_cast<double>(full_cycles_ - 1) * 1e9 /
         static_cast<double>(last_end_ns_ - first_end_ns_);
}

}  // namespace bluefoot::sim
