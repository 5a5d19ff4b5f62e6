#include "drivers/lidar_fuzz.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "drivers/scip_parser.h"
#include "drivers/testing/virtual_port.h"
#include "drivers/xv11_driver.h"
#include "drivers/xv11_parser.h"
#include "lidar_wire/scip_encoder.h"
#include "lidar_wire/xv11_emulator.h"

namespace bluefoot::upper {

namespace {

using Bytes = std::vector<uint8_t>;

void mutate(Bytes* b, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> kind(0, 6);
  const int rounds = 1 + static_cast<int>(rng() % 4);
  for (int r = 0; r < rounds; ++r) {
    const size_t n = b->size();
    const size_t at = n ? rng() % n : 0;
    switch (kind(rng)) {
      case 0:
        if (n)
          (*b)[at] ^= static_cast<uint8_t>(1u << (rng() % 8));
        break;
      case 1:
        b->insert(b->begin() + static_cast<long>(at), static_cast<uint8_t>(rng()));
        break;
      case 2:
        if (n)
          b->erase(b->begin() + static_cast<long>(at));
        break;
      case 3:
        if (n)
          (*b)[at] = static_cast<uint8_t>(rng());
        break;
      case 4:
        b->resize(at);  // truncated: the next frame follows at once
        break;
      case 5:
        for (int k = static_cast<int>(rng() % 40); k > 0; --k) {
          b->push_back(static_cast<uint8_t>(rng()));
        }
        break;
      default: {
        // Junk made of the protocol's own alphabet and line feeds (hardest for a line parser).
        const char* alpha = "0123456789MDGS\n\n\nPb;:";
        for (int k = static_cast<int>(rng() % 30); k > 0; --k) {
          b->insert(b->begin() + static_cast<long>(rng() % (b->size() + 1)),
                    static_cast<uint8_t>(alpha[rng() % 21]));
        }
      }
    }
  }
}

// A valid SCIP range reply of a random extent and random ranges.
Bytes scip_frame(std::mt19937_64& rng, uint32_t* first_value, int* steps) {
  const int start = 44 + static_cast<int>(rng() % 600);
  const int end = start + static_cast<int>(rng() % 40);
  const bool md = rng() & 1;
  char echo[24];
  if (md) {
    std::snprintf(echo, sizeof echo, "MD%04d%04d01000", start, end);
  } else {
    std::snprintf(echo, sizeof echo, "GD%04d%04d01", start, end);
  }
  std::vector<uint32_t> v(static_cast<size_t>(end - start + 1));
  for (uint32_t& x : v) {
    x = static_cast<uint32_t>(rng() % 5600);
  }
  *first_value = v[0];
  *steps = static_cast<int>(v.size());
  std::string s = std::string(echo) + "\n";
  s += lidar_wire::scip_line_with_sum(md ? "99" : "00");
  s += lidar_wire::scip_line_with_sum(lidar_wire::scip_encode(rng() & 0xFFFFFF, 4));
  s += lidar_wire::scip_data_block(v.data(), v.size());
  s += "\n";
  return Bytes(s.begin(), s.end());
}

// A valid XV-11 packet of random readings and a random speed (150..399 rpm: a quarter outside the
// valid range).
Bytes xv11_frame(std::mt19937_64& rng, uint8_t index) {
  lidar_wire::Xv11Reading r[4];
  for (auto& x : r) {
    x.distance_mm = static_cast<uint16_t>(rng() % 16384);
    x.strength = static_cast<uint16_t>(rng());
    x.invalid = (rng() % 8) == 0;
    x.weak = (rng() % 8) == 0;
    x.error_code = static_cast<uint8_t>(rng());
  }
  const auto a = lidar_wire::xv11_packet(index, 150.0 + static_cast<double>(rng() % 250), r);
  return Bytes(a.begin(), a.end());
}

}  // namespace

FuzzReport fuzz_scip(uint64_t seed, uint64_t inputs) {
  std::mt19937_64 rng(seed);
  ScipParser p;
  FuzzReport rep;
  uint64_t scans_seen = 0;
  for (uint64_t i = 0; i < inputs; ++i) {
    uint32_t v0;
    int n;
    Bytes bad = scip_frame(rng, &v0, &n);
    mutate(&bad, rng);
    uint32_t x0, y0;
    int xn, yn;
    const Bytes x = scip_frame(rng, &x0, &xn);
    const Bytes y = scip_frame(rng, &y0, &yn);
    const auto feed = [&](const Bytes& b, uint32_t want0, int want_n) {
      bool got = false;
      for (uint8_t c : b) {
        ++rep.bytes;
        if (p.push(c) == ScipParser::Event::kScan) {
          ++scans_seen;
          const ScipScan& s = p.scan();
          const int steps = (s.end_step - s.start_step) / s.cluster + 1;
          if (static_cast<int>(s.values.size()) != steps || s.end_step >= kScipMaxSteps) {
            ++rep.malformed;
          }
          for (uint32_t v : s.values) {
            if (v >= (1u << 18))
              ++rep.malformed;
          }
          got = got || (want_n == steps && s.values[0] == want0);
        }
      }
      return got;
    };
    feed(bad, 0, -1);
    rep.x_delivered += feed(x, x0, xn);
    rep.y_delivered += feed(y, y0, yn);
    ++rep.inputs;
  }
  rep.parser_errors = p.counters().errors();
  return rep;
}

FuzzReport fuzz_xv11(uint64_t seed, uint64_t inputs) {
  std::mt19937_64 rng(seed);
  Xv11Parser p;
  FuzzReport rep;
  uint64_t packets = 0;
  const auto packet = [&](uint8_t index) { return xv11_frame(rng, index); };
  uint8_t index = 0xA0;
  const auto next = [&] {
    index = index == 0xF9 ? 0xA0 : static_cast<uint8_t>(index + 1);
    return index;
  };
  for (uint64_t i = 0; i < inputs; ++i) {
    Bytes bad = packet(next());
    mutate(&bad, rng);
    const auto feed = [&](const Bytes& b) {
      const uint64_t before = p.counters().packets;
      for (uint8_t c : b) {
        ++rep.bytes;
        if (p.push(c)) {
          const Xv11Turn& t = p.turn();
          if (t.packets < 0 || t.packets > 90)
            ++rep.malformed;
          for (size_t k = 0; k < 360; ++k) {
            if (t.distance_mm[k] > 16383)
              ++rep.malformed;
          }
        }
      }
      packets = p.counters().packets;
      return packets > before;
    };
    feed(bad);
    rep.x_delivered += feed(packet(next()));
    rep.y_delivered += feed(packet(next()));
    ++rep.inputs;
  }
  rep.parser_errors = p.counters().bad_checksum + p.counters().bad_index;
  return rep;
}

FuzzReport fuzz_xv11_driver(uint64_t seed, uint64_t inputs) {
  std::mt19937_64 rng(seed);
  testing::ManualClock clock;
  testing::ChunkPort port(clock);
  Xv11DriverConfig config;
  config.read_timeout_ms = 1;  // the harness polls until its bytes are used up
  Xv11Driver driver(port, clock, config);
  FuzzReport rep;
  const double byte_s = 10.0 / config.baud;
  const auto well_formed = [&](const Xv11Scan& s) {
    bool ok = s.packets >= config.min_packets && s.packets <= 90 && s.rpm >= config.min_rpm &&
              s.rpm <= config.max_rpm && std::isfinite(s.t_first_beam_s) &&
              std::isfinite(s.time_increment_s) && s.time_increment_s > 0.0;
    for (size_t i = 0; i < 360; ++i) {
      const float r = s.ranges_m[i];
      const bool ranged = s.flag[i] == Xv11Flag::kValid;
      const bool distance = ranged || s.flag[i] == Xv11Flag::kWeak;
      ok = ok && (distance || s.distance_mm[i] == 0) && s.distance_mm[i] <= 16383;
      ok = ok && std::isfinite(r) && r >= 0.0f && r <= 16.384f && (ranged || r == 0.0f) &&
           static_cast<int>(s.flag[i]) <= static_cast<int>(Xv11Flag::kSpeedRange);
    }
    return ok;
  };
  // Feeds `b` in reads of 1..64 bytes at the line rate (sometimes late), polls until it is used.
  const auto feed = [&](const Bytes& b) {
    const uint64_t before = driver.parser_counters().packets;
    for (size_t at = 0; at < b.size();) {
      const size_t n = std::min(b.size() - at, size_t{1} + rng() % 64);
      const double late = (rng() % 16) == 0 ? 1e-3 * static_cast<double>(rng() % 30) : 0.0;
      port.push_chunk(b.data() + at, n, static_cast<double>(n) * byte_s + late);
      at += n;
    }
    Xv11Scan s;
    for (int k = 0; k < 10000 && !port.empty(); ++k) {
      if (driver.poll(&s) && !well_formed(s)) {
        ++rep.malformed;
      }
    }
    if (driver.poll(&s) && !well_formed(s)) {  // the rest of the driver's buffer
      ++rep.malformed;
    }
    rep.bytes += b.size();
    return driver.parser_counters().packets > before;
  };
  uint8_t index = 0xA0;
  const auto next = [&] {
    index = index == 0xF9 ? 0xA0 : static_cast<uint8_t>(index + 1);
    return index;
  };
  for (uint64_t i = 0; i < inputs; ++i) {
    // Now and then the device goes away or falls silent (the driver re-opens, restarts time).
    const uint64_t event = rng() % 4096;
    if (event == 0) {
      port.push_hangup();
    } else if (event == 1) {
      const uint8_t none = 0;
      port.push_chunk(&none, 0, 0.7);
    }
    Bytes bad = xv11_frame(rng, next());
    mutate(&bad, rng);
    feed(bad);
    rep.x_delivered += feed(xv11_frame(rng, next()));
    rep.y_delivered += feed(xv11_frame(rng, next()));
    ++rep.inputs;
  }
  rep.parser_errors = driver.parser_counters().bad_checksum + driver.parser_counters().bad_index +
                      driver.counters().speed_refused + driver.counters().incomplete_refused;
  rep.scans = driver.counters().scans;
  return rep;
}

}  // namespace bluefoot::upper
