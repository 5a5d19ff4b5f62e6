#include "sil/xv11_sil_device.h"

#include <cmath>

#include "lidar_wire/xv11_emulator.h"

namespace bluefoot::upper {

namespace lw = bluefoot::lidar_wire;

Xv11SilDevice::Xv11SilDevice(SilWorld& world, const Xv11SilConfig& config)
    : world_(world), config_(config) {}

void Xv11SilDevice::step(double t, std::vector<uint8_t>* out) {
  const double dt = 60.0 / (config_.rpm * lw::kXv11ReadingsPerTurn);  // one reading (1 deg)
  constexpr double kDeg = M_PI / 180.0;
  // Packet k holds readings 4 (k mod 90) .. +3 of turn k / 90; it leaves after its fourth.
  // Bounded: at most one turn's packets per call (a stalled caller does not make a burst).
  for (int sent = 0; sent < lw::kXv11PacketsPerTurn; ++sent) {
    const uint64_t k = next_packet_;
    const uint64_t first = 4 * k;  // reading number since the start
    if (static_cast<double>(first + 4) * dt > t)
      return;
    const int in_turn = static_cast<int>(first % lw::kXv11ReadingsPerTurn);
    float ranges[4];
    world_.cast_planar(static_cast<double>(first) * dt, dt,
                       config_.reading0_rad + config_.direction * in_turn * kDeg,
                       config_.direction * kDeg, 4, ranges);
    lw::Xv11Reading readings[lw::kXv11ReadingsPerTurn];
    lw::xv11_readings_from_ranges(ranges, 4, lw::Xv11Config{}, readings);
    const auto packet =
        lw::xv11_packet(static_cast<uint8_t>(0xA0 + in_turn / 4), config_.rpm, readings);
    out->insert(out->end(), packet.begin(), packet.end());
    ++next_packet_;
  }
}

}  // namespace bluefoot::upper
