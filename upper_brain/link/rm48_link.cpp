#include "link/rm48_link.h"

#include <algorithm>
#include <cmath>

#include "bluefoot/exi/packets.h"
#include "bluefoot/exi/stream_decoder.h"

namespace bluefoot::upper {

namespace {
constexpr uint16_t kSenderOdroid = 4;  // network_info.sender (docs/protocol.md)
}

struct Rm48Link::Impl {
  exi::StreamDecoder decoder{&Impl::on_frame, this};
  std::vector<StateSample>* out = nullptr;
  LinkCounters* counters = nullptr;
  double t_s = 0.0;
  uint8_t seq = 0;

  static void on_frame(void* ctx, const exi::Frame& f) {
    Impl* self = static_cast<Impl*>(ctx);
    exi::Rm48ToOdroid p;
    if (!exi::decode(f, &p)) {
      ++self->counters->other_types;
      return;
    }
    StateSample s;
    s.t_s = self->t_s;
    for (int k = 0; k < 3; ++k) {
      s.orientation_rad[static_cast<size_t>(k)] = p.orientation_rad[k];
      s.angular_rate_radps[static_cast<size_t>(k)] = p.angular_rate_radps[k];
      s.trunk_position_m[static_cast<size_t>(k)] = p.trunk_position_m[k];
    }
    for (int k = 0; k < 12; ++k)
      s.foot_position_m[static_cast<size_t>(k)] = p.foot_position_m[k];
    s.foot_contacts = static_cast<uint8_t>(p.status.feedback_toggles & 0x0F);
    ++self->counters->states;
    self->out->push_back(s);
  }
};

Rm48Link::Rm48Link() : impl_(std::make_unique<Impl>()) {
  impl_->counters = &counters_;
}

Rm48Link::~Rm48Link() = default;

void Rm48Link::receive(const uint8_t* data, size_t n, double t_s, std::vector<StateSample>* out,
                       double state_period_s) {
  impl_->out = out;
  impl_->t_s = t_s;
  const size_t before = out->size();
  impl_->decoder.push(data, n);
  // Several states in one read were queued: they left the RM48 one period apart, the last one
  // just now. Stamp them so, never before the previous state (a pose history needs order).
  const size_t k = out->size() - before;
  for (size_t i = 0; i < k; ++i) {
    double t = t_s - static_cast<double>(k - 1 - i) * state_period_s;
    t = std::max(t, last_t_ + 1e-6);
    (*out)[before + i].t_s = t;
    last_t_ = t;
  }
  const exi::DecoderCounters& c = impl_->decoder.counters();
  counters_.rejected_frames = c.bad_header_crc + c.version_mismatch + c.oversize + c.unknown_type +
                              c.schema_mismatch + c.bad_length + c.bad_crc + c.bad_value;
}

bool Rm48Link::encode(const UpperCommand& cmd, std::vector<uint8_t>* out) {
  out->clear();
  exi::OdroidToRm48 p{};
  p.status.network_info = kSenderOdroid;
  p.forward_velocity_mps = cmd.forward_velocity_mps;
  p.turning_rate_radps = cmd.turning_rate_radps;
  bool finite = std::isfinite(p.forward_velocity_mps) && std::isfinite(p.turning_rate_radps);
  for (int k = 0; k < 3; ++k) {
    p.trunk_pose_rad[k] = cmd.trunk_pose_rad[static_cast<size_t>(k)];
    p.trunk_position_m[k] = cmd.trunk_position_m[static_cast<size_t>(k)];
    finite = finite && std::isfinite(p.trunk_pose_rad[k]) && std::isfinite(p.trunk_position_m[k]);
  }
  for (int k = 0; k < 12; ++k) {
    p.foothold_m[k] = cmd.foothold_m[static_cast<size_t>(k)];
    finite = finite && std::isfinite(p.foothold_m[k]);
  }
  if (!finite) {
    ++counters_.commands_refused;  // never a NaN to the robot
    return false;
  }
  out->resize(exi::kMaxFrame);
  const size_t n = exi::encode(p, impl_->seq++, out->data(), out->size());
  out->resize(n);
  ++counters_.commands_sent;
  return n > 0;
}

struct Rm48Peer::Impl {
  exi::StreamDecoder decoder{&Impl::on_frame, this};
  std::vector<UpperCommand>* out = nullptr;
  static void on_frame(void* ctx, const exi::Frame& f) {
    Impl* self = static_cast<Impl*>(ctx);
    exi::OdroidToRm48 p;
    if (!exi::decode(f, &p)) {
      return;
    }
    UpperCommand c;
    c.forward_velocity_mps = p.forward_velocity_mps;
    c.turning_rate_radps = p.turning_rate_radps;
    for (int k = 0; k < 3; ++k) {
      c.trunk_pose_rad[static_cast<size_t>(k)] = p.trunk_pose_rad[k];
      c.trunk_position_m[static_cast<size_t>(k)] = p.trunk_position_m[k];
    }
    for (int k = 0; k < 12; ++k)
      c.foothold_m[static_cast<size_t>(k)] = p.foothold_m[k];
    self->out->push_back(c);
  }
};

Rm48Peer::Rm48Peer() : impl_(std::make_unique<Impl>()) {}
Rm48Peer::~Rm48Peer() = default;

void Rm48Peer::receive(const uint8_t* data, size_t n, std::vector<UpperCommand>* out) {
  impl_->out = out;
  impl_->decoder.push(data, n);
}

uint64_t Rm48Peer::rejected() const {
  const exi::DecoderCounters& c = impl_->decoder.counters();
  return c.bad_header_crc + c.bad_crc + c.bad_length + c.bad_value + c.unknown_type +
         c.schema_mismatch + c.version_mismatch + c.oversize;
}

size_t Rm48Link::encode_state(const StateSample& s, uint8_t seq, uint8_t* out, size_t cap) {
  exi::Rm48ToOdroid p{};
  p.status.network_info = 3;  // sender RM48
  p.status.feedback_toggles = s.foot_contacts;
  for (int k = 0; k < 3; ++k) {
    p.orientation_rad[k] = s.orientation_rad[static_cast<size_t>(k)];
    p.angular_rate_radps[k] = s.angular_rate_radps[static_cast<size_t>(k)];
    p.trunk_position_m[k] = s.trunk_position_m[static_cast<size_t>(k)];
  }
  for (int k = 0; k < 12; ++k)
    p.foot_position_m[k] = s.foot_position_m[static_cast<size_t>(k)];
  return exi::encode(p, seq, out, cap);
}

}  // namespace bluefoot::upper
