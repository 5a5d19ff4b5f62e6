#include "run/lower_brain_sil.h"

#include <cmath>

#include "link/table2_links.h"
#include "run/line_faults.h"
#include "support/rng.h"

namespace bluefoot::sim {

namespace {
constexpr int64_t kTm4cPeriod_us = 1000;  // the application's tick
}  // namespace

LineConfig LowerBrainSil::line(const char* channel, uint32_t baud, int64_t latency_ns,
                               const char* fault_name) const {
  LineConfig c;
  c.baud_bps = baud;
  c.latency_ns = latency_ns;
  c.seed = derive_seed(sim_.scenario().seed, channel);
  apply_link_faults(sim_.scenario().faults, fault_name, c);
  return c;
}

void LowerBrainSil::connect(const char* channel, const char* from, hal::UartId from_uart,
                            const char* to, hal::UartId to_uart, const Table2Link& link,
                            const char* fault_name) {
  sim_.harness().connect(channel, from, from_uart, to, to_uart,
                         line(channel, link.baud_bps, link.latency_ns, fault_name));
}

int64_t LowerBrainSil::line_bytes(const char* channel) const {
  // The motion brain does not count its received bytes: the line's count of what it carried
  // (not dropped, not cut) is the same but for the bytes still in flight.
  for (const auto& s : sim_.harness().senders()) {
    if (s->channel() == channel) {
      const LineStats& st = s->line().stats();
      return st.bytes_sent - st.bytes_dropped - st.bytes_cut;
    }
  }
  return 0;
}

LowerBrainSil::LowerBrainSil(Simulation& sim, SimProcessor& rm48)
    : sim_(sim), fault_rng_(derive_seed(sim.scenario().seed, "servo_faults")) {
  const RobotModel& model = bluefoot_default_model();
  SilHarness& h = sim.harness();
  SimProcessor& gs = h.add_processor("ground_station", GroundStation::kPeriod_us);
  SimProcessor& tm4c = h.add_processor("tm4c", kTm4cPeriod_us);
  tm4c_ = &tm4c;
  // Table 2 (rates from hal::kUartRates): the XBee pair, the TM4C-RM48 pair.
  const Table2Link& xbee = table2_link(hal::UartId::kGroundStation);
  const Table2Link& rl = table2_link(hal::UartId::kMotionBrain);
  connect(xbee.b_to_a, "ground_station", hal::UartId::kGroundStation, "tm4c",
          hal::UartId::kGroundStation, xbee, "gs_tm4c");
  connect(xbee.a_to_b, "tm4c", hal::UartId::kGroundStation, "ground_station",
          hal::UartId::kGroundStation, xbee, "tm4c_gs");
  connect(rl.a_to_b, "tm4c", hal::UartId::kMotionBrain, rm48.name.c_str(), hal::UartId::kLowerBrain,
          rl, "tm4c_rm48");
  connect(rl.b_to_a, rm48.name.c_str(), hal::UartId::kLowerBrain, "tm4c", hal::UartId::kMotionBrain,
          rl, "rm48_tm4c");
  sim.wire_lower_brain(tm4c);
  // The servo bus, turned around by the UART at the last stop bit as the chip's driver does.
  const Table2Link& bus = table2_link(hal::UartId::kServoBus);
  servo_bus_ = &sim.wire_servo_bus(tm4c, line(bus.a_to_b, bus.baud_bps, 0, "servo_bus"),
                                   ServoBusTurnaround::kUartDriver);
  if (!sim.scenario().faults.servos.empty()) {
    servo_bus_->set_reply_filter([this](uint8_t id, std::vector<uint8_t>& bytes, int64_t t_ns) {
      const ServoFaults* f = sim_.scenario().faults.servo(id);
      if (f == nullptr) {
        return true;
      }
      if (in_window(f->silent_s, static_cast<double>(t_ns) * 1e-9)) {
        ++silenced_;
        return false;
      }
      if (f->corrupt_rate > 0.0 && fault_rng_.uniform() < f->corrupt_rate) {
        // One bit of one byte after the header: the checksum (or the id) no longer fits.
        const size_t at =
            2 + static_cast<size_t>(fault_rng_.uniform() * static_cast<double>(bytes.size() - 2));
        bytes[at < bytes.size() ? at : bytes.size() - 1] ^= 0x10;
        ++corrupted_;
      }
      return true;
    });
  }
  monitor_ = std::make_unique<ServoWireMonitor>(sim.lcm(), bus.a_to_b);
  app_ = std::make_unique<apps::LowerBrainApp>(tm4c.board.hal(), apps::lower_brain_default_model(),
                                               model);
  tm4c.step = [this] { app_->step(); };
  tm4c.poll = [this] { app_->poll_bus(); };
  gs_ = std::make_unique<GroundStation>(gs.board.hal(), sim.scenario().commands, kEnableAt_s);
  gs.step = [this] { gs_->step(); };
}

std::vector<LinkReport> LowerBrainSil::links() const {
  std::vector<LinkReport> out;
  const auto exi_link = [&out](const char* name, int64_t bytes, const exi::DecoderCounters& d,
                               int64_t sent) {
    LinkReport r;
    r.name = name;
    r.bytes = bytes;
    r.packets = d.delivered;
    r.crc_errors = static_cast<int64_t>(d.bad_crc) + d.bad_header_crc;
    r.drops = d.seq_gaps;
    r.sent = sent;
    out.push_back(r);
  };
  const apps::LowerBrainCounters& c = app_->counters();
  const Table2Link& rl = table2_link(hal::UartId::kMotionBrain);
  exi_link("gs_tm4c", c.gs.bytes, app_->gs_decoder(), gs_->sent());
  exi_link("tm4c_gs", gs_->rx().bytes, gs_->decoder(), c.feedback_gs);
  const exi::DecoderCounters none{};
  exi_link("tm4c_rm48", line_bytes(rl.a_to_b),
           rm48_app_ != nullptr ? rm48_app_->tm4c_decoder() : none,
           static_cast<int64_t>(c.feedback_rm48) + c.scripts_routed);
  // The motion brain sends one Rm48ToTm4c in every step (MotionBrainApp::send).
  exi_link("rm48_tm4c", c.rm48.bytes, app_->rm48_decoder(),
           rm48_app_ != nullptr ? rm48_app_->counters().steps : 0);
  // The servo bus as its two receivers counted: the bus master (status replies) and the servos
  // (instruction packets).
  LinkReport bus;
  bus.name = "servo_bus";
  for (int k = 0; k < kJointCount; ++k) {
    const ax12::ServoCounters& sc = app_->bus().servo(k).counters;
    bus.packets += sc.ok;
    bus.crc_errors += static_cast<int64_t>(sc.bad_checksum) + sc.wrong_id + sc.wrong_length;
    bus.drops += static_cast<int64_t>(sc.no_reply) + sc.short_reply;
  }
  bus.bytes = servo_bus_->line().stats().bytes_sent;
  const Ax12Counters& servos = servo_bus_->bus().counters();
  bus.device_packets = servos.packets;
  bus.device_crc_errors = servos.bad_checksum;
  bus.sent = monitor_->packets() + monitor_->bad_packets();
  out.push_back(bus);
  return out;
}

nlohmann::ordered_json LowerBrainSil::empty_report() {
  nlohmann::ordered_json j;
  j["servo_cycle_hz"] = nullptr;
  j["safety_events"] = nlohmann::ordered_json::array();
  j["links"] = nlohmann::ordered_json::object();
  return j;
}

nlohmann::ordered_json LowerBrainSil::report() const {
  nlohmann::ordered_json j;
  j["servo_cycle_hz"] = servo_cycle_hz();
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  const apps::Safety& s = app_->safety();
  for (int i = 0; i < s.event_count(); ++i) {
    const apps::SafetyEvent& e = s.event(i);
    nlohmann::ordered_json ev;
    ev["time_s"] = static_cast<double>(e.time_us) * 1e-6;
    ev["cause"] =
        e.action == apps::SafetyAction::kEnable ? "command" : apps::safety_cause_name(e.cause);
    ev["action"] = apps::safety_action_name(e.action);
    events.push_back(ev);
  }
  j["safety_events"] = events;
  if (s.events_total() > static_cast<uint32_t>(s.event_count())) {
    j["safety_events_dropped"] = s.events_total() - static_cast<uint32_t>(s.event_count());
  }
  nlohmann::ordered_json links = nlohmann::ordered_json::object();
  for (const LinkReport& r : this->links()) {
    nlohmann::ordered_json l;
    l["bytes"] = r.bytes;
    l["packets"] = r.packets;
    l["crc_errors"] = r.crc_errors;
    l["drops"] = r.drops;
    l["sent"] = r.sent;
    if (r.name == "servo_bus") {
      l["servo_packets"] = r.device_packets;
      l["servo_crc_errors"] = r.device_crc_errors;
    }
    links[r.name] = l;
  }
  j["links"] = links;
  return j;
}

}  // namespace bluefoot::sim
