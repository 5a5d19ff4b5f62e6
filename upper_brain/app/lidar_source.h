// The program's LIDAR, whichever is mounted (`bluefoot_upper --lidar urg|xv11`): the Hokuyo
// URG-04LX (monocular head) or the Piccolo / XV-11 (stereo head), thesis 2.2.1. One bounded poll
// that gives a ScanView for the terrain (beam angles and times as the sensor swept them), the
// sensor's mount for the projection, and the counters the summary prints. Only the composition:
// the drivers are drivers/urg_driver.h and drivers/xv11_driver.h.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "drivers/serial_port.h"
#include "drivers/urg_driver.h"
#include "drivers/xv11_driver.h"
#include "terrain/scan_projection.h"

namespace bluefoot::upper {

enum class LidarKind { kUrg, kXv11 };

/// "urg" or "xv11"; false for anything else.
bool parse_lidar_kind(const std::string& s, LidarKind* out);
const char* to_string(LidarKind k);
/// The line rate the sensor's port is opened at (the URG's USB CDC ignores it; the PLDS's FTDI
/// runs at 115 200 baud).
int lidar_baud(LidarKind k);

/// How the XV-11 sits on the stereo head (docs/upper_brain.md, "XV-11 in the program").
struct Xv11Mount {
  /// The laser head over the trunk centre (thesis 2.2.1), 14 cm up (the simulator's PLDS mount).
  Eigen::Vector3d p_BS_m{0.0, 0.0, 0.14};
  /// Tilted nose down like the URG so the front half of the turn meets the ground ~0.4 m ahead
  /// (our choice: level, a 360 deg line at 26 cm sees neither the ground nor 20 cm boxes).
  double pitch_rad = 0.6;
  /// The head turns clockwise seen from above, reading 0 at the index mark straight ahead [U:
  /// the PLDS documents do not say; community drivers read it so]; -1 deg per reading in the
  /// trunk's counter-clockwise angles.
  double reading0_rad = 0.0;
  double direction = -1.0;            ///< +1: counter-clockwise
  double range_sigma_floor_m = 0.02;  ///< [U: no datasheet; hobby measurements ~1-2 %]
  double range_sigma_fraction = 0.02;
  double min_range_m = 0.06;  ///< the PLDS's minimum (hardware docs)
};

/// `base` (the URG's model) with the XV-11's mount and noise.
ProjectionModel xv11_projection(const ProjectionModel& base, const Xv11Mount& mount = {});

class LidarSource {
 public:
  LidarSource(LidarKind kind, SerialPort& port, const Clock& clock, int read_timeout_ms,
              const Xv11Mount& mount = {});
  /// One bounded driver step; true when `out` views a new scan (valid until the next poll).
  bool poll(ScanView* out);
  void stop();
  LidarKind kind() const { return kind_; }
  uint64_t opens() const;
  uint64_t parser_errors() const;

 private:
  LidarKind kind_;
  Xv11Mount mount_;
  std::unique_ptr<UrgDriver> urg_;
  std::unique_ptr<Xv11Driver> xv11_;
  UrgScan urg_scan_;
  Xv11Scan xv11_scan_;
};

}  // namespace bluefoot::upper
