#include "run/servo_bus_endpoint.h"

#include <cmath>
#include <utility>

namespace bluefoot::sim {

namespace {
// Bus history kept for late decisions: far longer than any byte waits (one tick).
constexpr int64_t kHistoryNs = 100'000'000;
}  // namespace

ServoBusEndpoint::ServoBusEndpoint(lcm::LCM& lcm, std::string from_master, std::string to_master,
                                   const LineConfig& config, const ServoModel& servo,
                                   ports::host::HostGpio& master_gpio)
    : lcm_(lcm),
      to_master_(std::move(to_master)),
      master_gpio_(master_gpio),
      bus_(servo),
      line_(config),
      wire_(line_.byte_time_ns()) {
  master_gpio_.watch(hal::DigitalOut::kServoBusTxEnable);
  sub_ = lcm_.subscribe(from_master, &ServoBusEndpoint::on_bytes, this);
}

ServoBusEndpoint::~ServoBusEndpoint() {
  lcm_.unsubscribe(sub_);
}

int64_t ServoBusEndpoint::start_of(const LineByte& b) const {
  // Both directions share the line's rate and latency (0 on the servo bus).
  return b.arrival_ns - line_.config().latency_ns -
         static_cast<int64_t>(std::llround(line_.byte_time_ns()));
}

void ServoBusEndpoint::on_bytes(const lcm::ReceiveBuffer*, const std::string&,
                                const bluefoot::lcmt_uart_bytes* m) {
  for (size_t i = 0; i < m->data.size() && i < m->arrival_ns.size(); ++i) {
    const LineByte b{m->data[i], m->arrival_ns[i]};
    wire_.note_master_byte(start_of(b));
    from_master_.push_back(b);
  }
}

void ServoBusEndpoint::release_responses(int64_t before_ns) {
  auto& q = bus_.responses();
  while (!q.empty() && q.front().release_ns < before_ns) {
    Ax12Bus::Response& r = q.front();
    if (filter_ && r.bytes.size() > 2 && !filter_(r.bytes[2], r.bytes, r.release_ns)) {
      q.pop_front();
      continue;
    }
    const size_t first = batch_.size();
    line_.send_at(r.bytes.data(), r.bytes.size(), r.release_ns, batch_);
    for (size_t i = first; i < batch_.size(); ++i) {
      wire_.note_device_byte(start_of(batch_[i]));
    }
    q.pop_front();
  }
}

void ServoBusEndpoint::pump(int64_t now_ns, int64_t until_ns) {
  // The master writes the pin only at its step times and its UART turns it around at the last
  // stop bit (already pumped for this tick), so the pin is known on [.., until).
  ports::host::OutputEdge e{};
  while (master_gpio_.pop_edge(e)) {
    wire_.set_direction(static_cast<int64_t>(e.t_ns), e.value);
  }
  batch_.clear();
  // In time order: a status packet that starts before a master byte ends can collide with it.
  while (!from_master_.empty() && from_master_.front().arrival_ns <= until_ns) {
    LineByte b = from_master_.front();
    from_master_.pop_front();
    release_responses(b.arrival_ns);
    const WireFate fate = wire_.master_to_devices(start_of(b), b.value);
    if (fate == WireFate::kDelivered || fate == WireFate::kTruncated) {
      bus_.receive(b.value, b.arrival_ns);
    }
  }
  release_responses(until_ns);
  wire_.forget_before(now_ns - kHistoryNs);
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

bool ServoBusEndpoint::reaches_master(const LineByte& b) {
  return wire_.device_to_master(start_of(b)) == WireFate::kDelivered;
}

bluefoot::lcmt_link_stats ServoBusEndpoint::stats(int64_t utime, int64_t rx_overruns) const {
  // The servos have no transmit queue of their own: what they wrote is what the line sent.
  return link_stats_message(utime, to_master_, line_, line_.stats().bytes_sent, rx_overruns,
                            &wire_.to_master());
}

}  // namespace bluefoot::sim
