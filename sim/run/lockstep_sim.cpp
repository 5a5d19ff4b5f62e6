#include "run/lockstep_sim.h"

#include <deque>

#include <bluefoot/lcmt_bus_message.hpp>
#include <bluefoot/lcmt_node_report.hpp>
#include <bluefoot/lcmt_uart_bytes.hpp>

#include "harness/board_io.h"
#include "link/table2_links.h"
#include "run/servo_bus_substeps.h"

namespace bluefoot::sim {

namespace {

constexpr const char* kReportChannel = "SIM_NODE_REPORT";

// A node's applications' messages on the simulator's bus travel on this channel.
std::string bus_channel(const std::string& node) {
  return "SIM_BUS_" + node;
}

void handle_all(lcm::LCM& lcm) {
  while (lcm.handleTimeout(0) > 0) {
  }
}

// True if a processor (not a device) sends on `channel`. Two processors joined by two device
// links (the RM48's and the ODROID's ends of Table 2's USB-serial line, each made with
// connect_device()) list each channel twice: once from its sender, once as a device's direction
// that no device drives. Only the sender's entry crosses.
bool processor_sends(const SilHarness& h, const std::string& channel) {
  for (const UartConnection& c : h.connections()) {
    if (c.channel == channel && !c.from.empty()) {
      return true;
    }
  }
  return false;
}

// The processor that receives on `channel` ("" if only a device does).
std::string receiving_processor(const SilHarness& h, const std::string& channel) {
  for (const UartConnection& c : h.connections()) {
    if (c.channel == channel && !c.to.empty()) {
      return c.to;
    }
  }
  return "";
}

bool is_local(SilHarness& h, const std::string& name) {
  if (name.empty()) {
    return true;  // a device of the world (the servos): always in the simulator's process
  }
  const SimProcessor* p = h.processor(name);
  return p != nullptr && p->local;
}

struct ReportCollector {
  std::map<std::string, NodeReport> reports;
  void on_report(const lcm::ReceiveBuffer*, const std::string&,
                 const bluefoot::lcmt_node_report* m) {
    auto it = reports.find(m->node);
    if (it != reports.end()) {
      it->second = NodeReport{true, m->ok != 0, m->baseline_json, m->final_json};
    }
  }
};

}  // namespace

// The lines that cross between the simulator's memq:// and the network.
struct LockstepSimMaster::Bridge {
  // memq -> net: what a sender here (the ground station) publishes for a node.
  struct Out {
    lcm::LCM* net;
    LockstepClock* clock;
    int64_t published = 0;
    void on(const lcm::ReceiveBuffer* rb, const std::string& ch) {
      net->publish(ch, rb->data, rb->data_size);
      clock->note_published(ch, ++published);
    }
  };
  // net -> memq: what a node publishes (for a receiver here, the servos, the log). Held until
  // flush(), which hands on every line's messages in the order of the harness's connections,
  // the order the in-process senders publish in: the log's order never depends on the network.
  struct In {
    std::string channel;
    lcm::LCM* memq;
    int64_t received = 0;
    std::vector<std::vector<uint8_t>> held;
    void on(const lcm::ReceiveBuffer* rb, const std::string&) {
      const auto* d = static_cast<const uint8_t*>(rb->data);
      held.emplace_back(d, d + rb->data_size);
      ++received;
    }
    void flush() {
      for (const auto& m : held) {
        memq->publish(channel, m.data(), static_cast<unsigned int>(m.size()));
      }
      held.clear();
    }
  };
  // The servos' replies -> net through the half-duplex gate, applied where the in-process
  // receiver applies it: to the bytes that have arrived by each time the master takes its RX.
  struct Gated {
    std::string channel;
    lcm::LCM* net;
    LockstepClock* clock;
    ServoBusEndpoint* servos;
    std::deque<LineByte> pending;
    int64_t seq = 0;
    void on(const lcm::ReceiveBuffer*, const std::string&, const bluefoot::lcmt_uart_bytes* m) {
      for (size_t i = 0; i < m->data.size() && i < m->arrival_ns.size(); ++i) {
        pending.push_back(LineByte{m->data[i], m->arrival_ns[i]});
      }
    }
    void gate(int64_t until_ns) {
      bluefoot::lcmt_uart_bytes msg;
      while (!pending.empty() && pending.front().arrival_ns <= until_ns) {
        if (servos->reaches_master(pending.front())) {
          msg.data.push_back(pending.front().value);
          msg.arrival_ns.push_back(pending.front().arrival_ns);
        }
        pending.pop_front();
      }
      if (msg.data.empty()) {
        return;
      }
      msg.utime = until_ns / 1000;
      msg.seq = seq++;
      msg.num_bytes = static_cast<int32_t>(msg.data.size());
      net->publish(channel, &msg);
      clock->note_published(channel, seq);
    }
  };
  // net -> memq: what a node's applications publish on the simulator's bus, handed on under
  // its own channel right after the node's step (where the in-process step publishes it).
  struct Bus {
    std::string channel;
    lcm::LCM* memq;
    int64_t received = 0;
    std::vector<bluefoot::lcmt_bus_message> held;
    void on(const lcm::ReceiveBuffer*, const std::string&, const bluefoot::lcmt_bus_message* m) {
      held.push_back(*m);
      ++received;
    }
    void flush() {
      for (const auto& m : held) {
        memq->publish(m.channel, m.data.data(), static_cast<unsigned int>(m.data.size()));
      }
      held.clear();
    }
  };
  std::vector<std::unique_ptr<Out>> out;
  std::vector<std::unique_ptr<In>> in;
  std::vector<std::unique_ptr<Bus>> bus;
  std::unique_ptr<Gated> gated;
  std::vector<std::pair<lcm::LCM*, lcm::Subscription*>> subs;
  ReportCollector reports;
};

LockstepSimMaster::LockstepSimMaster(Simulation& sim, lcm::LCM& net, std::vector<std::string> nodes)
    : sim_(sim),
      net_(net),
      nodes_(nodes),
      clock_(net, nodes, sim.harness().step_us()),
      bridge_(std::make_unique<Bridge>()) {
  SilHarness& h = sim_.harness();
  lcm::LCM& memq = sim_.lcm();
  const Table2Link& bus = table2_link(hal::UartId::kServoBus);
  for (const UartConnection& c : h.connections()) {
    const bool from_here = is_local(h, c.from);
    const bool to_here = is_local(h, c.to);
    if ((from_here && to_here) || (c.from.empty() && processor_sends(h, c.channel))) {
      continue;
    }
    if (from_here) {
      if (c.from.empty() && c.channel == bus.b_to_a && sim_.servo_bus() != nullptr) {
        bridge_->gated = std::make_unique<Bridge::Gated>(
            Bridge::Gated{c.channel, &net_, &clock_, sim_.servo_bus(), {}, 0});
        bridge_->subs.emplace_back(
            &memq, memq.subscribe(c.channel, &Bridge::Gated::on, bridge_->gated.get()));
        continue;
      }
      bridge_->out.push_back(std::make_unique<Bridge::Out>(Bridge::Out{&net_, &clock_, 0}));
      bridge_->subs.emplace_back(
          &memq, memq.subscribe(c.channel, &Bridge::Out::on, bridge_->out.back().get()));
    } else {
      bridge_->in.push_back(std::make_unique<Bridge::In>(Bridge::In{c.channel, &memq, 0, {}}));
      bridge_->subs.emplace_back(
          &net_, net_.subscribe(c.channel, &Bridge::In::on, bridge_->in.back().get()));
    }
  }
  for (const auto& n : nodes_) {
    bridge_->reports.reports[n] = NodeReport{};
    bridge_->bus.push_back(
        std::make_unique<Bridge::Bus>(Bridge::Bus{bus_channel(n), &memq, 0, {}}));
    bridge_->subs.emplace_back(
        &net_, net_.subscribe(bus_channel(n), &Bridge::Bus::on, bridge_->bus.back().get()));
  }
  bridge_->subs.emplace_back(
      &net_, net_.subscribe(kReportChannel, &ReportCollector::on_report, &bridge_->reports));
  const SimProcessor* master = sim_.servo_bus_master();
  if (master != nullptr && !master->local) {
    bus_node_ = master->name;
  }
  sim_.set_remote(this);
}

LockstepSimMaster::~LockstepSimMaster() {
  sim_.set_remote(nullptr);
  for (auto& [lcm, sub] : bridge_->subs) {
    lcm->unsubscribe(sub);
  }
}

bool LockstepSimMaster::connect() {
  return clock_.connect();
}

void LockstepSimMaster::fail(const std::string& what) {
  throw SimulationError(
      SimulationError::Kind::kLockstep,
      sim_.scenario().source + ": multi-process run: " + what +
          " at t = " + std::to_string(static_cast<double>(sim_.harness().now_us()) * 1e-6) + " s");
}

void LockstepSimMaster::take_outputs() {
  SilHarness& h = sim_.harness();
  for (const bluefoot::lcmt_board_io& io : clock_.outputs()) {
    SimProcessor* p = h.processor(io.processor);
    if (p != nullptr && !p->local) {
      apply_processor_outputs(io, *p);
    }
  }
}

void LockstepSimMaster::flush_lines() {
  for (auto& in : bridge_->in) {
    in->flush();
  }
}

void LockstepSimMaster::flush_bus() {
  for (auto& b : bridge_->bus) {
    b->flush();
  }
}

bool LockstepSimMaster::caught_up() {
  // Every message a node published on a line that ends here has arrived (and was handed on).
  const std::map<std::string, int64_t>& pub = clock_.published();
  for (const auto& in : bridge_->in) {
    auto it = pub.find(in->channel);
    if (it != pub.end() && in->received < it->second) {
      return false;
    }
  }
  for (const auto& b : bridge_->bus) {
    auto it = pub.find(b->channel);
    if (it != pub.end() && b->received < it->second) {
      return false;
    }
  }
  for (const auto& [channel, received] : expected_) {
    auto it = pub.find(channel);
    if (it != pub.end() && received() < it->second) {
      return false;
    }
  }
  return true;
}

void LockstepSimMaster::expect(const std::string& channel, std::function<int64_t()> received) {
  expected_.emplace_back(channel, std::move(received));
}

void LockstepSimMaster::step(int64_t t_us) {
  SilHarness& h = sim_.harness();
  if (bridge_->gated) {
    bridge_->gated->gate(t_us * 1000);  // what the master's RX takes at this tick's delivery
  }
  std::vector<bluefoot::lcmt_board_io> boards;
  for (const auto& p : h.processors()) {
    if (!p->local) {
      boards.push_back(capture_board_inputs(p->name, p->board, t_us));
    }
  }
  if (!clock_.step(t_us / h.step_us(), boards)) {
    fail("no answer from every node");
  }
  take_outputs();
  if (!clock_.wait([this] { return caught_up(); }, "line messages from the nodes missing")) {
    fail("line messages from the nodes missing");
  }
  flush_bus();  // the lines' messages wait for pump_lines()
}

void LockstepSimMaster::pump_lines(int64_t t_us) {
  // SilHarness::pump_lines() over every line in the order of the in-process senders.
  SilHarness& h = sim_.harness();
  const int64_t now_ns = t_us * 1000;
  for (const UartConnection& c : h.connections()) {
    if (c.from.empty()) {
      continue;  // a device's direction: the device publishes its own
    }
    if (LcmUartSender* s = h.sender(c.channel)) {
      s->pump(now_ns, now_ns + h.step_us() * 1000);
      continue;
    }
    for (auto& in : bridge_->in) {
      if (in->channel == c.channel) {
        in->flush();
      }
    }
  }
}
void LockstepSimMaster::exchange_servo_bus(int64_t t_us) {
  ServoBusEndpoint& servos = *sim_.servo_bus();
  SimProcessor& master = *sim_.servo_bus_master();
  lcm::LCM& memq = sim_.lcm();
  const int64_t step_us = sim_.harness().step_us();
  const int64_t end_us = t_us + step_us;
  if (!master.poll) {
    servos.pump(t_us * 1000, end_us * 1000);  // as in process: once per tick
    return;
  }
  // The loop of exchange_servo_bus_substeps(), with the master's part on its node.
  for (int64_t s = t_us; s < end_us; s += kServoBusSubstep_us) {
    const int64_t e = s + kServoBusSubstep_us < end_us ? s + kServoBusSubstep_us : end_us;
    handle_all(memq);
    servos.pump(s * 1000, e * 1000);
    handle_all(memq);
    bridge_->gated->gate(e * 1000);
    if (e >= end_us || master.board.safe_state.active()) {
      continue;
    }
    if (!clock_.substep(t_us / step_us, e, bus_node_)) {
      fail("no answer from " + bus_node_ + " in a servo-bus sub-step");
    }
    take_outputs();
    if (!clock_.wait([this] { return caught_up(); }, "servo-bus bytes from the node missing")) {
      fail("servo-bus bytes from the node missing");
    }
    flush_bus();
    flush_lines();
  }
}

int64_t LockstepSimMaster::rx_overruns(const std::string& channel) {
  if (LcmUartReceiver* r = sim_.harness().receiver(channel)) {
    return static_cast<int64_t>(r->uart().rx_overruns());
  }
  auto it = clock_.rx_overruns().find(channel);
  return it != clock_.rx_overruns().end() ? it->second : 0;
}

void LockstepSimMaster::publish_link_stats(int64_t t_us) {
  // SilHarness::publish_link_stats() for every sender in the order the in-process harness made
  // them (its connections' order), with the counts of the process that holds each end.
  SilHarness& h = sim_.harness();
  const Table2Link& bus = table2_link(hal::UartId::kServoBus);
  for (const UartConnection& c : h.connections()) {
    if (c.from.empty()) {
      continue;  // a device's direction: the device publishes its own
    }
    bluefoot::lcmt_link_stats msg;
    if (LcmUartSender* s = h.sender(c.channel)) {
      msg = s->stats(t_us, rx_overruns(c.channel));
    } else {
      auto it = clock_.link_stats().find(c.channel);
      if (it == clock_.link_stats().end()) {
        continue;
      }
      msg = it->second;
      msg.rx_overruns = receiving_processor(h, c.channel).empty() ? 0 : rx_overruns(c.channel);
      if (c.channel == bus.a_to_b && sim_.servo_bus() != nullptr) {
        // The direction pin's losses are counted by the wire, which is here.
        const HalfDuplexCounters& hd = sim_.servo_bus()->wire().to_devices();
        msg.bytes_blocked = hd.blocked;
        msg.bytes_truncated = hd.truncated;
        msg.collisions = hd.collisions;
      }
    }
    sim_.lcm().publish("LINK_STATS", &msg);
  }
}

void LockstepSimMaster::stop_nodes() {
  if (!stopped_) {
    stopped_ = true;
    clock_.stop(sim_.harness().now_us() / sim_.harness().step_us());
  }
}

std::map<std::string, NodeReport> LockstepSimMaster::finish() {
  clock_.set_abort(nullptr);  // a node that has reported may be gone already
  stop_nodes();
  const auto& r = bridge_->reports.reports;
  clock_.wait(
      [&r] {
        for (const auto& kv : r) {
          if (!kv.second.received) {
            return false;
          }
        }
        return true;
      },
      "not every node sent its report");
  return r;
}

// --- node ---

bool run_lockstep_sim_node(Simulation& sim, const std::string& name,
                           const std::function<bool()>& stop, const NodeSideChannels& side) {
  SilHarness& h = sim.harness();
  const Table2Link& bus = table2_link(hal::UartId::kServoBus);
  const auto outputs = [&h](int64_t utime) {
    std::vector<bluefoot::lcmt_board_io> out;
    for (const auto& p : h.processors()) {
      if (p->local) {
        out.push_back(capture_processor_outputs(*p, utime));
      }
    }
    return out;
  };
  // What the node's applications publish on its own (world) bus goes to the master.
  struct BusForward {
    lcm::LCM* net;
    std::string channel;
    const SilHarness* h;
    int64_t published = 0;
    void on(const lcm::ReceiveBuffer* rb, const std::string& ch) {
      bluefoot::lcmt_bus_message m;
      m.utime = h->now_us();
      m.channel = ch;
      const auto* d = static_cast<const uint8_t*>(rb->data);
      m.data.assign(d, d + rb->data_size);
      m.num_bytes = static_cast<int32_t>(m.data.size());
      net->publish(channel, &m);
      ++published;
    }
  };
  BusForward fwd{&h.lcm(), bus_channel(name), &h, 0};
  lcm::Subscription* fwd_sub = sim.lcm().subscribe(".*", &BusForward::on, &fwd);
  LockstepNodeHooks hooks;
  hooks.more_published = [&fwd, &side] {
    std::vector<std::pair<std::string, int64_t>> p{{fwd.channel, fwd.published}};
    if (side.published) {
      for (auto& kv : side.published()) {
        p.push_back(std::move(kv));
      }
    }
    return p;
  };
  hooks.more_received = side.received;
  hooks.with_line_stats = [](const bluefoot::lcmt_sim_clock& c) {
    return (c.utime + c.step_us) % Simulation::kRunMetricsPeriod_us == 0;
  };
  // The phases 2 to 5 of Simulation::tick() for the processors here (the world's hooks stay with
  // the world).
  hooks.step = [&](const bluefoot::lcmt_sim_clock& c) {
    h.deliver_bytes();
    for (const bluefoot::lcmt_board_io& io : c.boards) {
      SimProcessor* p = h.processor(io.processor);
      if (p != nullptr && p->local) {
        apply_board_inputs(io, p->board);
      }
    }
    h.step_processors();
    handle_all(sim.lcm());  // (forwarded now: published while the processors stepped)
    h.pump_lines();
    return outputs(c.utime);
  };
  // The bus master's part of one servo-bus sub-step (exchange_servo_bus_substeps()).
  hooks.substep = [&](const bluefoot::lcmt_sim_clock& c) {
    SimProcessor* master = sim.servo_bus_master();
    LcmUartReceiver* from_servos = h.receiver(bus.b_to_a);
    LcmUartSender* to_servos = h.sender(bus.a_to_b);
    const int64_t e = c.sub_us;
    const int64_t end_us = c.utime + c.step_us;
    if (master != nullptr && master->local && master->poll && !master->board.safe_state.active() &&
        from_servos != nullptr && to_servos != nullptr) {
      from_servos->deliver(e * 1000);
      master->board.clock.set_now_us(static_cast<uint64_t>(e));
      master->poll();
      handle_all(sim.lcm());
      to_servos->pump(e * 1000, end_us * 1000);
    }
    return outputs(e);
  };
  const bool ok = run_lockstep_node(h, name, hooks, stop);
  sim.lcm().unsubscribe(fwd_sub);
  return ok;
}

void publish_node_report(lcm::LCM& net, const std::string& name, bool ok, int64_t utime,
                         const std::string& baseline_json, const std::string& final_json) {
  bluefoot::lcmt_node_report m;
  m.utime = utime;
  m.node = name;
  m.ok = ok;
  m.baseline_json = baseline_json;
  m.final_json = final_json;
  net.publish(kReportChannel, &m);
}

}  // namespace bluefoot::sim
