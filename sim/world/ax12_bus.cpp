#include "world/ax12_bus.h"

#include <algorithm>
#include <cmath>

#include "world/servo_model.h"

namespace bluefoot::sim {

namespace {
// Control table addresses (docs/hardware_facts.md 1).
constexpr int kId = 3, kReturnDelay = 5, kStatusReturnLevel = 16, kTorqueEnable = 24;
constexpr int kGoalPosition = 30, kTorqueLimit = 34, kPresentPosition = 36, kPresentSpeed = 38;
constexpr int kPresentLoad = 40, kPresentVoltage = 42, kPresentTemperature = 43;
constexpr int kRegistered = 44, kMoving = 46;
constexpr uint8_t kPing = 0x01, kRead = 0x02, kWrite = 0x03, kRegWrite = 0x04, kAction = 0x05;
constexpr uint8_t kReset = 0x06, kSyncWrite = 0x83;
constexpr uint8_t kInstructionError = 1u << 6;
constexpr int64_t kResyncGap_ns = 100000000;  // > 100 ms between bytes: start over
constexpr double kRpmPerUnit = 0.111;

void put16(std::array<uint8_t, Ax12Bus::kTableSize>& t, int addr, int v) {
  t[static_cast<size_t>(addr)] = static_cast<uint8_t>(v & 0xFF);
  t[static_cast<size_t>(addr + 1)] = static_cast<uint8_t>((v >> 8) & 0xFF);
}
int get16(const std::array<uint8_t, Ax12Bus::kTableSize>& t, int addr) {
  return t[static_cast<size_t>(addr)] | (t[static_cast<size_t>(addr + 1)] << 8);
}
}  // namespace

Ax12Bus::Ax12Bus(const ServoModel& servo, int count, uint8_t first_id)
    : servo_(servo),
      count_(count),
      first_id_(first_id),
      table_(static_cast<size_t>(count)),
      goal_dirty_(static_cast<size_t>(count), false),
      registered_(static_cast<size_t>(count)) {
  for (int k = 0; k < count_; ++k) {
    auto& t = table_[static_cast<size_t>(k)];
    t.fill(0);
    put16(t, 0, 12);  // model number
    t[2] = 24;        // firmware version
    t[kId] = static_cast<uint8_t>(first_id_ + k);
    t[4] = 1;               // 1 Mbps
    t[kReturnDelay] = 250;  // 500 us
    put16(t, 6, 0);         // CW angle limit
    put16(t, 8, 1023);      // CCW angle limit
    t[11] = 70;             // temperature limit
    t[12] = 60;             // 6.0 V
    t[13] = 140;            // 14.0 V
    put16(t, 14, 1023);     // max torque
    t[kStatusReturnLevel] = 2;
    t[17] = 36;
    t[18] = 36;
    t[26] = t[27] = 1;   // compliance margins
    t[28] = t[29] = 32;  // compliance slopes
    put16(t, kGoalPosition, servo_.center_step);
    put16(t, kTorqueLimit, 1023);
    put16(t, kPresentPosition, servo_.center_step);
    t[kPresentVoltage] = 120;
    t[kPresentTemperature] = 32;  // room temperature
    put16(t, 48, 32);             // punch
  }
}

uint8_t Ax12Bus::checksum(const uint8_t* from_id, size_t n) {
  unsigned sum = 0;
  for (size_t i = 0; i < n; ++i) {
    sum += from_id[i];
  }
  return static_cast<uint8_t>(~sum & 0xFF);
}

int Ax12Bus::servo_of(uint8_t id) const {
  for (int k = 0; k < count_; ++k) {
    if (table_[static_cast<size_t>(k)][kId] == id) {
      return k;
    }
  }
  return -1;
}

void Ax12Bus::receive(uint8_t b, int64_t arrival_ns) {
  if (arrival_ns - last_byte_ns_ > kResyncGap_ns && (ff_seen_ > 0 || !pkt_.empty())) {
    counters_.discarded_bytes += ff_seen_ + static_cast<int64_t>(pkt_.size());
    ff_seen_ = 0;
    pkt_.clear();
  }
  last_byte_ns_ = arrival_ns;
  if (pkt_.empty()) {
    // Hunting for 0xFF 0xFF, then an ID that is not 0xFF.
    if (b == 0xFF) {
      if (ff_seen_ == 2) {
        ++counters_.discarded_bytes;  // a third 0xFF: the first one was not a header
      } else {
        ++ff_seen_;
      }
      return;
    }
    if (ff_seen_ < 2) {
      counters_.discarded_bytes += ff_seen_ + 1;
      ff_seen_ = 0;
      return;
    }
    pkt_.push_back(b);  // ID
    return;
  }
  pkt_.push_back(b);
  if (pkt_.size() < 2) {
    return;
  }
  const size_t len = pkt_[1];
  if (len < 2) {
    counters_.discarded_bytes += 2 + static_cast<int64_t>(pkt_.size());
    pkt_.clear();
    ff_seen_ = 0;
    return;
  }
  if (pkt_.size() < 2 + len) {
    return;
  }
  // ID, LEN, INSTR, params..., CHK
  if (checksum(pkt_.data(), pkt_.size() - 1) != pkt_.back()) {
    ++counters_.bad_checksum;
  } else {
    ++counters_.packets;
    execute(arrival_ns);
  }
  pkt_.clear();
  ff_seen_ = 0;
}

void Ax12Bus::write(int k, int addr, const uint8_t* data, int n) {
  auto& t = table_[static_cast<size_t>(k)];
  for (int i = 0; i < n; ++i) {
    const int a = addr + i;
    // Read-only: model, firmware, present values; the rest of the table is writable.
    if (a < 3 || (a >= kPresentPosition && a <= kPresentTemperature) || a == kMoving ||
        a >= kTableSize) {
      continue;
    }
    t[static_cast<size_t>(a)] = data[i];
  }
  if (addr <= kGoalPosition + 1 && addr + n > kGoalPosition) {
    goal_dirty_[static_cast<size_t>(k)] = true;
    ++counters_.goals;
  }
}

void Ax12Bus::respond(int k, uint8_t error, const uint8_t* params, int n, int64_t end_ns) {
  const auto& t = table_[static_cast<size_t>(k)];
  Response r;
  r.release_ns = end_ns + 2000 * static_cast<int64_t>(t[kReturnDelay]);
  r.bytes = {0xFF, 0xFF, t[kId], static_cast<uint8_t>(n + 2), error};
  r.bytes.insert(r.bytes.end(), params, params + n);
  r.bytes.push_back(checksum(r.bytes.data() + 2, r.bytes.size() - 2));
  responses_.push_back(std::move(r));
  ++counters_.responses;
}

void Ax12Bus::execute(int64_t end_ns) {
  const uint8_t id = pkt_[0];
  const uint8_t instr = pkt_[2];
  const uint8_t* p = pkt_.data() + 3;
  const int np = static_cast<int>(pkt_[1]) - 2;
  if (instr == kSyncWrite) {
    if (id != kBroadcastId || np < 2) {
      return;
    }
    const int addr = p[0];
    const int l = p[1];
    for (int off = 2; l > 0 && off + 1 + l <= np; off += 1 + l) {
      const int k = servo_of(p[off]);
      if (k >= 0) {
        write(k, addr, p + off + 1, l);
      }
    }
    return;
  }
  if (instr == kAction) {
    for (int k = 0; k < count_; ++k) {
      auto& reg = registered_[static_cast<size_t>(k)];
      if ((id == kBroadcastId || servo_of(id) == k) && !reg.empty()) {
        write(k, reg[0], reg.data() + 1, static_cast<int>(reg.size()) - 1);
        reg.clear();
        table_[static_cast<size_t>(k)][kRegistered] = 0;
      }
    }
    return;
  }
  const bool broadcast = id == kBroadcastId;
  for (int k = 0; k < count_; ++k) {
    if (!broadcast && servo_of(id) != k) {
      continue;
    }
    const uint8_t level = table_[static_cast<size_t>(k)][kStatusReturnLevel];
    uint8_t out[kTableSize] = {};
    int nout = 0;
    uint8_t err = 0;
    bool answer = false;
    switch (instr) {
      case kPing:
        answer = true;  // answered at every status return level
        break;
      case kRead: {
        answer = level >= 1;
        if (np != 2 || p[0] + p[1] > kTableSize) {
          err = kInstructionError;
          break;
        }
        nout = p[1];
        std::copy_n(table_[static_cast<size_t>(k)].data() + p[0], nout, out);
        break;
      }
      case kWrite:
        answer = level >= 2;
        if (np < 2) {
          err = kInstructionError;
          break;
        }
        write(k, p[0], p + 1, np - 1);
        break;
      case kRegWrite:
        answer = level >= 2;
        if (np < 2) {
          err = kInstructionError;
          break;
        }
        registered_[static_cast<size_t>(k)].assign(p, p + np);
        table_[static_cast<size_t>(k)][kRegistered] = 1;
        break;
      case kReset:
        answer = level >= 2;
        break;
      default:
        answer = level >= 2;
        err = kInstructionError;
        break;
    }
    if (err != 0) {
      ++counters_.instruction_errors;
    }
    if (answer && !broadcast) {
      respond(k, err, out, err != 0 ? 0 : nout, end_ns);
    }
  }
}

void Ax12Bus::set_present(int k, double q_rad, double qd_radps, double tau_Nm,
                          double supply_volts) {
  auto& t = table_[static_cast<size_t>(k)];
  put16(t, kPresentPosition, servo_steps_from_rad(servo_, q_rad));
  const double rpm = std::fabs(qd_radps) * 60.0 / (2.0 * M_PI);
  const int speed = std::min(1023, static_cast<int>(std::lround(rpm / kRpmPerUnit)));
  // Bit 10 set for clockwise (negative) motion, as the load register.
  put16(t, kPresentSpeed, speed | (qd_radps < 0.0 ? 1024 : 0));
  put16(t, kPresentLoad, servo_load_raw(servo_, tau_Nm));
  t[kPresentVoltage] = static_cast<uint8_t>(std::clamp(std::lround(supply_volts * 10.0), 0L, 255L));
  t[kMoving] = std::abs(get16(t, kGoalPosition) - get16(t, kPresentPosition)) > 1 ? 1 : 0;
}

bool Ax12Bus::take_goal(int k, double& q_rad) {
  if (!goal_dirty_[static_cast<size_t>(k)]) {
    return false;
  }
  goal_dirty_[static_cast<size_t>(k)] = false;
  const int steps = std::clamp(get16(table_[static_cast<size_t>(k)], kGoalPosition), 0,
                               servo_.position_steps - 1);
  q_rad = servo_rad_from_steps(servo_, steps);
  return true;
}

bool Ax12Bus::torque_enabled(int k) const {
  return table_[static_cast<size_t>(k)][kTorqueEnable] != 0;
}

}  // namespace bluefoot::sim
