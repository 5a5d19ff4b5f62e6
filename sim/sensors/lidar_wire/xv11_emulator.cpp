#include "lidar_wire/xv11_emulator.h"

#include <algorithm>
#include <cmath>

namespace bluefoot::lidar_wire {

uint16_t xv11_checksum(const uint8_t* b) {
  uint32_t chk32 = 0;
  for (int i = 0; i < 10; ++i) {
    const uint32_t word = static_cast<uint32_t>(b[2 * i]) | static_cast<uint32_t>(b[2 * i + 1])
                                                                << 8;
    chk32 = (chk32 << 1) + word;
  }
  return static_cast<uint16_t>(((chk32 & 0x7FFFu) + (chk32 >> 15)) & 0x7FFFu);
}

std::array<uint8_t, kXv11PacketBytes> xv11_packet(uint8_t index, double rpm,
                                                  const Xv11Reading readings[4]) {
  std::array<uint8_t, kXv11PacketBytes> p{};
  p[0] = 0xFA;
  p[1] = index;
  const long speed = std::clamp(std::lround(rpm * 64.0), 0L, 65535L);
  p[2] = static_cast<uint8_t>(speed & 0xFF);
  p[3] = static_cast<uint8_t>(speed >> 8);
  for (int k = 0; k < 4; ++k) {
    const Xv11Reading& r = readings[k];
    uint8_t* q = &p[static_cast<size_t>(4 + 4 * k)];
    if (r.invalid) {
      q[0] = r.error_code;
      q[1] = 0x80;
    } else {
      q[0] = static_cast<uint8_t>(r.distance_mm & 0xFF);
      q[1] = static_cast<uint8_t>((r.distance_mm >> 8) & 0x3F);
    }
    if (r.weak) {
      q[1] = static_cast<uint8_t>(q[1] | 0x40);
    }
    q[2] = static_cast<uint8_t>(r.strength & 0xFF);
    q[3] = static_cast<uint8_t>(r.strength >> 8);
  }
  const uint16_t c = xv11_checksum(p.data());
  p[20] = static_cast<uint8_t>(c & 0xFF);
  p[21] = static_cast<uint8_t>(c >> 8);
  return p;
}

void xv11_readings_from_ranges(const float* ranges_m, size_t n, const Xv11Config& config,
                               Xv11Reading out[kXv11ReadingsPerTurn]) {
  for (size_t i = 0; i < static_cast<size_t>(kXv11ReadingsPerTurn); ++i) {
    Xv11Reading r;
    const double d = i < n ? static_cast<double>(ranges_m[i]) : 0.0;
    if (!(d >= config.range_min_m && d <= config.range_max_m)) {
      r.invalid = true;
      r.error_code = 0x02;
    } else {
      r.distance_mm = static_cast<uint16_t>(std::lround(d * 1000.0));
      // Returned power falls with the square of range (a diffuse target); 1 m gives ~2000.
      r.strength = static_cast<uint16_t>(std::min(65535.0, 2000.0 / std::max(d * d, 1e-2)));
      r.weak = d > config.weak_beyond_m;
    }
    out[i] = r;
  }
}

void xv11_turn(const Xv11Reading readings[kXv11ReadingsPerTurn], double rpm,
               uint8_t out[kXv11PacketsPerTurn * kXv11PacketBytes]) {
  for (int k = 0; k < kXv11PacketsPerTurn; ++k) {
    const auto p = xv11_packet(static_cast<uint8_t>(0xA0 + k), rpm, &readings[4 * k]);
    std::copy(p.begin(), p.end(), out + static_cast<size_t>(k) * kXv11PacketBytes);
  }
}

}  // namespace bluefoot::lidar_wire
