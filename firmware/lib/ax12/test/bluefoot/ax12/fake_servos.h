// Test double of the servos' side of the AX-12A bus (host tests only): 16 fake servos with a
// control table, the wire timing of the real bus (10 us per byte at 1 Mbps, each servo's own
// Return Delay Time) and per-servo faults. Not the simulator's Ax12Bus: a second, independent
// model, so the bus master is checked against something it does not share code with.
#pragma once

#include <deque>

#include "bluefoot/ax12/parser.h"
#include "bluefoot/ax12/protocol.h"

namespace bluefoot::ax12::testing {

enum class Fault { kNone, kSilent, kBadChecksum, kWrongId, kShort, kErrorBits };

struct FakeServo {
  uint8_t table[50] = {};
  Fault fault = Fault::kNone;
};

// The servos' side: parses what the master sends (whole packets, as the scheduler writes them),
// answers with the timing of the real bus, and keeps the bytes that reach the master.
class FakeBus {
 public:
  FakeBus() {
    for (int k = 0; k < 16; ++k) {
      FakeServo& s = servo[k];
      s.table[kId] = static_cast<uint8_t>(k + 1);
      s.table[kReturnDelayTime] = 250;  // 500 us, the factory default
      s.table[kStatusReturnLevel] = 2;
      set_position(k, static_cast<uint16_t>(100 + 37 * k));
      s.table[kPresentVoltage] = 118;
      s.table[kPresentTemperature] = 35;
    }
  }
  void set_position(int k, uint16_t p) {
    servo[k].table[kPresentPosition] = static_cast<uint8_t>(p & 0xFF);
    servo[k].table[kPresentPosition + 1] = static_cast<uint8_t>(p >> 8);
  }
  uint16_t goal(int k) const {
    return static_cast<uint16_t>(servo[k].table[kGoalPosition] |
                                 (servo[k].table[kGoalPosition + 1] << 8));
  }

  // Master bytes written at `now`: on the wire from max(now, line free).
  void transmit(uint64_t now_us, const uint8_t* b, size_t n) {
    uint64_t t = now_us > line_free_us_ ? now_us : line_free_us_;
    size_t at = 0;
    while (at + 4 <= n) {
      const size_t size = b[at + 3] + 4u;
      t += 10 * size;
      execute(b + at, size, t);
      at += size;
    }
    line_free_us_ = t;
    tx_bytes += n;
  }
  // Reply bytes that have arrived by `now`.
  size_t receive(uint64_t now_us, uint8_t* out, size_t cap) {
    size_t n = 0;
    while (!pending_.empty() && pending_.front().at_us <= now_us && n < cap) {
      out[n++] = pending_.front().b;
      pending_.pop_front();
    }
    return n;
  }

  FakeServo servo[16];
  size_t tx_bytes = 0;
  int sync_writes = 0;
  int bad_packets = 0;  ///< master packets that did not parse

 private:
  struct Timed {
    uint64_t at_us;
    uint8_t b;
  };
  void reply(int k, const uint8_t* params, size_t n, uint64_t end_us) {
    FakeServo& s = servo[k];
    if (s.fault == Fault::kSilent) {
      return;
    }
    uint8_t out[64];
    const uint8_t id = s.fault == Fault::kWrongId ? static_cast<uint8_t>(k + 2) : s.table[kId];
    const uint8_t err = s.fault == Fault::kErrorBits ? kErrOverload : 0;
    size_t len = encode_status(id, err, params, n, out, sizeof out);
    if (s.fault == Fault::kBadChecksum) {
      out[len - 1] ^= 0x5A;
    }
    if (s.fault == Fault::kShort) {
      len -= 2;
    }
    uint64_t t = end_us + 2u * s.table[kReturnDelayTime];
    for (size_t i = 0; i < len; ++i) {
      t += 10;
      pending_.push_back({t, out[i]});
    }
  }
  void execute(const uint8_t* b, size_t size, uint64_t end_us) {
    Packet p{};
    if (parse_packet(b, size, &p) != ParseError::kOk) {
      ++bad_packets;
      return;
    }
    if (p.code == static_cast<uint8_t>(Instruction::kSyncWrite)) {
      ++sync_writes;
      const int l = p.params[1];
      for (size_t off = 2; off + 1 + l <= p.n_params; off += 1u + l) {
        const int k = p.params[off] - 1;
        for (int i = 0; i < l; ++i) {
          servo[k].table[p.params[0] + i] = p.params[off + 1 + i];
        }
      }
      return;
    }
    for (int k = 0; k < 16; ++k) {
      if (p.id != kBroadcastId && p.id != servo[k].table[kId]) {
        continue;
      }
      if (p.code == static_cast<uint8_t>(Instruction::kWrite)) {
        for (size_t i = 1; i < p.n_params; ++i) {
          servo[k].table[p.params[0] + i - 1] = p.params[i];
        }
        if (p.id != kBroadcastId) {
          reply(k, nullptr, 0, end_us);
        }
      } else if (p.code == static_cast<uint8_t>(Instruction::kRead)) {
        reply(k, servo[k].table + p.params[0], p.params[1], end_us);
      }
    }
  }
  std::deque<Timed> pending_;
  uint64_t line_free_us_ = 0;
};

}  // namespace bluefoot::ax12::testing
