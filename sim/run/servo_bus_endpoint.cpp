#include "run/servo_bus_endpoint.h"

#include <utility>

namespace bluefoot::sim {

ServoBusEndpoint::ServoBusEndpoint(lcm::LCM& lcm, std::string from_master, std::string to_master,
                                   const LineConfig& config, const ServoModel& servo)
    : lcm_(lcm), to_master_(std::move(to_master)), bus_(servo), line_(config) {
  sub_ = lcm_.subscribe(from_master, &ServoBusEndpoint::on_bytes, this);
}

ServoBusEndpoint::~ServoBusEndpoint() {
  lcm_.unsubscribe(sub_);
}

void ServoBusEndpoint::on_bytes(const lcm::ReceiveBuffer*, const std::string&,
                                const bluefoot::lcmt_uart_bytes* m) {
  for (size_t i = 0; i < m->data.size() && i < m->arrival_ns.size(); ++i) {
    bus_.receive(m->data[i], m->arrival_ns[i]);
  }
}

void ServoBusEndpoint::pump(int64_t until_ns) {
  batch_.clear();
  auto& q = bus_.responses();
  while (!q.empty() && q.front().release_ns < until_ns) {
    const Ax12Bus::Response& r = q.front();
    line_.send_at(r.bytes.data(), r.bytes.size(), r.release_ns, batch_);
    q.pop_front();
  }
  if (batch_.empty()) {
    return;
  }
  bluefoot::lcmt_uart_bytes msg;
  msg.utime = until_ns / 1000;
  msg.seq = seq_++;
  msg.num_bytes = static_cast<int32_t>(batch_.size());
  for (const LineByte& b : batch_) {
    msg.data.push_back(b.value);
    msg.arrival_ns.push_back(b.arrival_ns);
  }
  lcm_.publish(to_master_, &msg);
}

}  // namespace bluefoot::sim
