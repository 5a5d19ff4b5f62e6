#include "run/ground_station.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace bluefoot::sim {

namespace {
constexpr uint8_t kStandby = 1, kOnline = 2;
constexpr uint16_t kSenderGs = 1;  // network_info sender: ground station
constexpr size_t kChunk = 64;
constexpr int kMaxReads = 64;

/// How many of the sorted times are <= t, and the last of them (-1: none).
size_t due(const std::vector<int64_t>& times, int64_t t, int64_t* last) {
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  const auto n = static_cast<size_t>(it - times.begin());
  *last = n > 0 ? times[n - 1] : -1;
  return n;
}

void insert_sorted(std::vector<int64_t>& times, double at_s) {
  const auto t = static_cast<int64_t>(std::llround(at_s * 1e6));
  times.insert(std::upper_bound(times.begin(), times.end(), t), t);
}
}  // namespace

std::string command_script(const CommandSegment& seg) {
  if (!seg.script.empty()) {
    return seg.script;
  }
  if (seg.speed_mps == 0.0 && seg.turn_radps == 0.0 && seg.lateral_mps == 0.0) {
    return "stand";
  }
  char buf[128];
  std::snprintf(buf, sizeof(buf), "walk vx=%.4f vy=%.4f wz=%.4f gait=%s", seg.speed_mps,
                seg.lateral_mps, seg.turn_radps, seg.gait.c_str());
  return buf;
}

GroundStation::GroundStation(const hal::Hal& hal, std::vector<CommandSegment> commands,
                             double enable_at_s)
    : hal_(hal), commands_(std::move(commands)), decoder_(&GroundStation::on_frame, this) {
  schedule_enable(enable_at_s);
}

void GroundStation::schedule_enable(double at_s) {
  insert_sorted(enable_us_, at_s);
}

void GroundStation::schedule_standby(double at_s) {
  insert_sorted(standby_us_, at_s);
}

void GroundStation::on_frame(void* ctx, const exi::Frame& f) {
  auto* self = static_cast<GroundStation*>(ctx);
  if (exi::decode(f, &self->rx_.last)) {
    ++self->rx_.packets;
    const bool powered = (self->rx_.last.status.power_toggles & 0x0F) != 0;
    self->powered_seen_ = self->powered_seen_ || powered;
    if (!powered) {
      self->unpowered_report_us_ = static_cast<int64_t>(self->hal_.clock->now_us());
    }
  } else {
    ++self->rx_.wrong_type;
  }
}

uint8_t GroundStation::next_master_state(int64_t t_us) {
  int64_t last_enable = -1, last_standby = -1;
  const size_t enables = due(enable_us_, t_us, &last_enable);
  due(standby_us_, t_us, &last_standby);
  const bool want_online = enables > 0 && last_enable >= last_standby;
  // The lower brain arms only on a transition to online: an enable while the last packet already
  // said online first sends one standby packet (the operator toggles standby, then online).
  // The start-up enable is tried again only on evidence that it did not take: a Tm4cToGs that
  // left well after it (its period, 0.1 s, plus the line) still reports the legs unpowered.
  const bool retry_start = !powered_seen_ && sent_online_ &&
                           t_us - online_since_us_ >= kStartRetry_us &&
                           unpowered_report_us_ > online_since_us_ + kReportDelay_us;
  if (want_online && sent_online_ && (enables > enables_done_ || retry_start)) {
    sent_online_ = false;
    return kStandby;
  }
  if (want_online) {
    enables_done_ = enables;
    if (!sent_online_) {
      online_since_us_ = t_us;
    }
  }
  sent_online_ = want_online;
  return want_online ? kOnline : kStandby;
}

void GroundStation::step() {
  hal::Uart* uart = hal_.uart_for(hal::UartId::kGroundStation);
  if (uart == nullptr || hal_.clock == nullptr) {
    return;
  }
  uint8_t chunk[kChunk];
  for (int i = 0; i < kMaxReads; ++i) {
    const size_t n = uart->read(chunk, sizeof chunk);
    if (n == 0) {
      break;
    }
    rx_.bytes += static_cast<uint32_t>(n);
    decoder_.push(chunk, n);
  }
  const auto t_us = static_cast<int64_t>(hal_.clock->now_us());
  const auto begins_us = [this](size_t i) {
    return static_cast<int64_t>(std::llround(commands_[i].time_s * 1e6));
  };
  exi::GsToTm4c p{};
  p.status.master_toggles = next_master_state(t_us);
  // The legs' switches are requested from the first enable on (also in the standby packet of a
  // later enable's toggle, so that a toggle while armed changes nothing).
  p.status.power_toggles =
      enables_done_ > 0 || p.status.master_toggles == kOnline ? kLegPowerToggles : 0;
  p.status.network_info = kSenderGs;
  // The command segment in force: its first kScriptBurst packets, then once a second.
  while (segment_ + 1 < commands_.size() && t_us >= begins_us(segment_ + 1)) {
    ++segment_;
    segment_packets_ = 0;
  }
  if (!commands_.empty() && t_us >= begins_us(segment_) &&
      (segment_packets_ < kScriptBurst || t_us - last_script_us_ >= kScriptRepeat_us)) {
    ++segment_packets_;
    last_script_us_ = t_us;
    const std::string s = command_script(commands_[segment_]);
    p.script_len = static_cast<uint8_t>(std::min(s.size(), sizeof p.script));
    std::memcpy(p.script, s.data(), p.script_len);
    ++scripts_;
  }
  uint8_t buf[exi::kMaxFrame];
  const size_t n = exi::encode(p, seq_++, buf, sizeof buf);
  if (n > 0 && uart->write(buf, n) == n) {
    ++sent_;
  }
}

}  // namespace bluefoot::sim
