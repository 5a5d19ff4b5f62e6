// The Neato XV-11 / Piccolo PLDS serial stream (docs/upper_brain.md, "XV-11"): 90 packets of 22
// bytes per turn, `0xFA, index 0xA0..0xF9, speed (rpm x 64, LE), 4 x [d0, d1, s0, s1], checksum
// (LE)`. Distance d = d0 | (d1 & 0x3F) << 8 in mm; d1 bit 7 = invalid (d0 then holds an error
// code), bit 6 = strength warning. Written apart from the driver's parser on purpose.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace bluefoot::lidar_wire {

constexpr size_t kXv11PacketBytes = 22;
constexpr int kXv11PacketsPerTurn = 90;
constexpr int kXv11ReadingsPerTurn = 360;

/// One reading as the sensor reports it.
struct Xv11Reading {
  uint16_t distance_mm = 0;  ///< 0..16383
  uint16_t strength = 0;
  bool invalid = false;  ///< d0 then carries `error_code`
  bool weak = false;     ///< strength warning
  uint8_t error_code = 0;
};

/// The checksum over the first 20 bytes (10 little-endian words).
uint16_t xv11_checksum(const uint8_t* first20);
/// One packet: readings 4 (index - 0xA0) .. +3 at `rpm`.
std::array<uint8_t, kXv11PacketBytes> xv11_packet(uint8_t index, double rpm,
                                                  const Xv11Reading readings[4]);

/// A turn's readings from ranges (m, 0 = no return), as the PLDS reports them: no return or a
/// range outside 0.06..`range_max_m` is invalid (error code 0x02 "no echo"); returns past 3.5 m
/// come with the strength warning and a low strength.
struct Xv11Config {
  double range_min_m = 0.06;
  double range_max_m = 4.0;
  double weak_beyond_m = 3.5;
};
void xv11_readings_from_ranges(const float* ranges_m, size_t n, const Xv11Config& config,
                               Xv11Reading out[kXv11ReadingsPerTurn]);
/// A whole turn (1980 bytes) into `out`.
void xv11_turn(const Xv11Reading readings[kXv11ReadingsPerTurn], double rpm,
               uint8_t out[kXv11PacketsPerTurn * kXv11PacketBytes]);

}  // namespace bluefoot::lidar_wire
