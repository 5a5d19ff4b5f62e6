// The Piccolo / XV-11 of `bluefoot_upper --sil --lidar xv11`: the head turning at a steady rate
// over the SIL world, each packet's four readings cast at their instants (SilWorld::cast_planar)
// and encoded byte for byte by the simulator's packet encoder (lidar_wire/xv11_emulator.h), sent
// once its fourth reading is taken. The bytes go to a PtyDevice; the program reads them with the
// real Xv11Driver over TermiosPort.
#pragma once

#include <cstdint>
#include <vector>

#include "sil/sil_world.h"

namespace bluefoot::upper {

struct Xv11SilConfig {
  double rpm = 300.0;         ///< 5 turns a second (thesis 2.3.1: 5 Hz frames)
  double reading0_rad = 0.0;  ///< reading 0's angle in the sensor frame
  double direction = -1.0;    ///< -1: the head turns clockwise seen from above
};

class Xv11SilDevice {
 public:
  Xv11SilDevice(SilWorld& world, const Xv11SilConfig& config = {});
  /// Appends the packets the sensor has finished by time t_s (s since the device started).
  void step(double t_s, std::vector<uint8_t>* out);
  uint64_t packets() const { return next_packet_; }

 private:
  SilWorld& world_;
  Xv11SilConfig config_;
  uint64_t next_packet_ = 0;
};

}  // namespace bluefoot::upper
