#include "run/sil_peers.h"

#include <cmath>
#include <cstdio>

namespace bluefoot::sim {

namespace {
constexpr size_t kChunk = 64;

void read_into(hal::Uart* uart, exi::StreamDecoder& dec, PeerRx& rx) {
  if (uart == nullptr) {
    return;
  }
  uint8_t buf[kChunk];
  for (int i = 0; i < 64; ++i) {
    const size_t n = uart->read(buf, sizeof buf);
    if (n == 0) {
      break;
    }
    rx.bytes += static_cast<uint32_t>(n);
    dec.push(buf, n);
  }
}

double seconds(const hal::Hal& hal) {
  return static_cast<double>(hal.clock->now_us()) * 1e-6;
}
}  // namespace

GroundStationPeer::GroundStationPeer(const hal::Hal& hal,
                                     const std::vector<CommandSegment>& commands,
                                     double enable_at_s)
    : hal_(hal),
      commands_(commands),
      enable_at_s_(enable_at_s),
      decoder_(&GroundStationPeer::on_frame, this) {}

void GroundStationPeer::on_frame(void* ctx, const exi::Frame& f) {
  auto* self = static_cast<GroundStationPeer*>(ctx);
  if (exi::decode(f, &self->rx_.last_gs)) {
    ++self->rx_.packets;
  } else {
    ++self->rx_.wrong_type;
  }
}

void GroundStationPeer::step() {
  hal::Uart* uart = hal_.uart_for(hal::UartId::kGroundStation);
  read_into(uart, decoder_, rx_);
  const double t = seconds(hal_);
  exi::GsToTm4c p{};
  const bool online = t >= enable_at_s_;
  p.status.master_toggles = online ? 2 : 1;
  p.status.power_toggles = online ? 0x0F : 0x00;
  p.status.network_info = 1;  // sender: ground station
  // A command segment that has begun goes out once as a script (the RM48's interpreter's job).
  if (next_command_ < commands_.size() && t >= commands_[next_command_].time_s) {
    const CommandSegment& c = commands_[next_command_++];
    const int n = std::snprintf(p.script, sizeof p.script, "%s %.3f %.3f", c.gait.c_str(),
                                c.speed_mps, c.turn_radps);
    p.script_len = static_cast<uint8_t>(n > 0 ? (n < 200 ? n : 200) : 0);
  }
  uint8_t buf[exi::kMaxFrame];
  const size_t n = exi::encode(p, seq_++, buf, sizeof buf);
  if (uart != nullptr && n > 0) {
    uart->write(buf, n);
    ++sent_;
  }
}

Rm48StandIn::Rm48StandIn(const hal::Hal& hal, const RobotModel& model,
                         const StandControllerConfig& config)
    : hal_(hal), pose_(model, config), decoder_(&Rm48StandIn::on_frame, this) {}

void Rm48StandIn::on_frame(void* ctx, const exi::Frame& f) {
  auto* self = static_cast<Rm48StandIn*>(ctx);
  if (f.type_id == static_cast<uint8_t>(exi::PacketType::kTm4cToRm48) &&
      exi::decode(f, &self->rx_.last_rm48)) {
    ++self->rx_.packets;
    return;
  }
  exi::Tm4cToRm48Script s{};
  if (exi::decode(f, &s)) {
    ++self->rx_.packets;
    ++self->rx_.scripts;
    return;
  }
  ++self->rx_.wrong_type;
}

void Rm48StandIn::step() {
  hal::Uart* uart = hal_.uart_for(hal::UartId::kLowerBrain);
  read_into(uart, decoder_, rx_);
  const std::array<double, kJointCount> q = pose_.goals(seconds(hal_));
  exi::Rm48ToTm4c p{};
  p.status.network_info = 3;  // sender: RM48
  for (int k = 0; k < kJointCount; ++k) {
    p.joint_command_100urad[k] = static_cast<int16_t>(std::lround(q[static_cast<size_t>(k)] * 1e4));
  }
  uint8_t buf[exi::kMaxFrame];
  const size_t n = exi::encode(p, seq_++, buf, sizeof buf);
  if (uart != nullptr && n > 0) {
    uart->write(buf, n);
    ++sent_;
  }
}

}  // namespace bluefoot::sim
