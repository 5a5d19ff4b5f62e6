// Deterministic in-process mutation fuzz of the AX-12 status path (run under ASan + UBSan):
// `ax12_status_fuzz [inputs] [seed]`. Each input is one to three status packets (random ids,
// error bytes and parameter counts) mutated 1-4 times (bit flips, overwrites, insertions,
// deletions, truncation, a repaired checksum), then given to parse_packet(), check_reply() and,
// in random chunks, to a BusScheduler. Invariants: verdicts stay inside the input, kOk means a
// right checksum from the right id, and no servo value is ever NaN or out of range.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "bluefoot/ax12/bus_scheduler.h"
#include "bluefoot/ax12/parser.h"
#include "bluefoot/ax12/protocol.h"

namespace {

using Bytes = std::vector<uint8_t>;
using namespace bluefoot::ax12;  // NOLINT: test program

int g_failures = 0;
void fail(const char* what, uint64_t input) {
  if (g_failures++ < 10) {
    std::fprintf(stderr, "input %llu: %s\n", static_cast<unsigned long long>(input), what);
  }
}

void add_status(Bytes* b, std::mt19937_64& rng) {
  uint8_t params[16];
  const size_t n = rng() % 9;
  for (size_t i = 0; i < n; ++i) {
    params[i] = static_cast<uint8_t>(rng());
  }
  uint8_t out[32];
  const auto id = static_cast<uint8_t>(rng() % 4 == 0 ? rng() % 256 : 1 + rng() % 16);
  const size_t len = encode_status(id, static_cast<uint8_t>(rng() % 3 == 0 ? rng() : 0), params, n,
                                   out, sizeof out);
  b->insert(b->end(), out, out + len);
}

void mutate(Bytes* b, std::mt19937_64& rng) {
  auto pos = [&](size_t n) { return n == 0 ? size_t{0} : static_cast<size_t>(rng() % n); };
  switch (rng() % 7) {
    case 0:
      if (!b->empty()) {
        (*b)[pos(b->size())] ^= static_cast<uint8_t>(1u << (rng() % 8));
      }
      break;
    case 1:
      if (!b->empty()) {
        (*b)[pos(b->size())] = static_cast<uint8_t>(rng());
      }
      break;
    case 2:
      b->insert(b->begin() + static_cast<long>(pos(b->size() + 1)), 1 + rng() % 4,
                static_cast<uint8_t>(rng() % 2 ? 0xFF : rng()));
      break;
    case 3:
      if (!b->empty()) {
        const size_t at = pos(b->size());
        const size_t len = std::min(b->size() - at, size_t{1} + rng() % 6);
        b->erase(b->begin() + static_cast<long>(at), b->begin() + static_cast<long>(at + len));
      }
      break;
    case 4:
      b->resize(pos(b->size() + 1));
      break;
    case 5:  // repair the checksum of a packet at the start, so deeper checks are reached
      if (b->size() >= 6 && (*b)[3] >= 2 && (*b)[3] + 4u <= b->size()) {
        (*b)[(*b)[3] + 3u] = checksum(b->data() + 2, (*b)[3] + 1u);
      }
      break;
    default:  // LEN byte changed
      if (b->size() > 3) {
        (*b)[3] = static_cast<uint8_t>(rng() % 12);
      }
      break;
  }
}

void check_one(const Bytes& b, uint64_t input, std::mt19937_64& rng, BusScheduler& bus,
               uint64_t* now_us) {
  Packet p{};
  const ParseError e = parse_packet(b.data(), b.size(), &p);
  if (e == ParseError::kOk || e == ParseError::kBadChecksum) {
    if (p.n_params + kOverhead != b.size() || p.params + p.n_params > b.data() + b.size()) {
      fail("parse_packet: parameters outside the input", input);
    }
    if ((e == ParseError::kOk) != (checksum(b.data() + 2, b.size() - 3) == b.back())) {
      fail("parse_packet: checksum verdict wrong", input);
    }
  }
  const auto id = static_cast<uint8_t>(1 + rng() % 16);
  const size_t want = rng() % 2 ? 2 : 8;
  const Reply r = check_reply(b.data(), b.size(), id, want);
  if (r.consumed > b.size() || r.noise > b.size()) {
    fail("check_reply: consumed/noise beyond the input", input);
  }
  if (r.status == ReplyStatus::kOk) {
    const uint8_t* start = r.params - 5;
    if (start < b.data() || r.params + want + 1 > b.data() + b.size() || start[2] != id ||
        start[3] != want + 2 || checksum(start + 2, want + 3) != r.params[want]) {
      fail("check_reply: kOk for a packet that is not right", input);
    }
  }
  // The whole path: the scheduler gets the bytes in random chunks at random times.
  uint8_t tx[BusScheduler::kMaxTxBytes];
  size_t at = 0;
  while (at < b.size()) {
    const size_t chunk = std::min(b.size() - at, size_t{1} + rng() % 8);
    *now_us += rng() % 400;
    bus.step(*now_us, b.data() + at, chunk, tx, sizeof tx);
    at += chunk;
  }
  for (int k = 0; k < kMaxServos; ++k) {
    const ServoState& s = bus.servo(k);
    if (!std::isfinite(s.position_rad) || std::fabs(s.position_rad) > 2.7f) {
      fail("scheduler: servo angle not finite or outside the 300 deg range", input);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const uint64_t inputs = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1000000ULL;
  const uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1ULL;
  std::mt19937_64 rng(seed);
  BusScheduler bus(ax12_default_bus_model(), bluefoot::bluefoot_default_model().servo);
  bus.set_torque(true);
  bus.set_goal_rad(0, 0.0f);
  uint64_t now_us = 0;
  uint64_t ok = 0;
  for (uint64_t i = 0; i < inputs; ++i) {
    Bytes b;
    const int packets = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < packets; ++k) {
      add_status(&b, rng);
    }
    const int mutations = static_cast<int>(rng() % 5);  // 0: a valid input now and then
    for (int m = 0; m < mutations; ++m) {
      mutate(&b, rng);
    }
    Packet p{};
    ok += parse_packet(b.data(), b.size(), &p) == ParseError::kOk ? 1U : 0U;
    check_one(b, i, rng, bus, &now_us);
  }
  uint32_t accepted = 0;
  for (int k = 0; k < kMaxServos; ++k) {
    accepted += bus.servo(k).counters.ok;
  }
  std::printf(
      "ax12_status_fuzz: %llu inputs, seed %llu, %llu parse ok, %u replies accepted by "
      "the scheduler, %u cycles, %d failures\n",
      static_cast<unsigned long long>(inputs), static_cast<unsigned long long>(seed),
      static_cast<unsigned long long>(ok), accepted, bus.counters().full_cycles, g_failures);
  return g_failures == 0 ? 0 : 1;
}
