#include "app/lidar_source.h"

namespace bluefoot::upper {

bool parse_lidar_kind(const std::string& s, LidarKind* out) {
  if (s == "urg" || s == "xv11") {
    *out = s == "urg" ? LidarKind::kUrg : LidarKind::kXv11;
    return true;
  }
  return false;
}

const char* to_string(LidarKind k) {
  return k == LidarKind::kUrg ? "urg" : "xv11";
}

int lidar_baud(LidarKind k) {
  return k == LidarKind::kUrg ? 115200 : Xv11DriverConfig{}.baud;
}

ProjectionModel xv11_projection(const ProjectionModel& base, const Xv11Mount& mount) {
  ProjectionModel m = base;
  m.p_BS_m = mount.p_BS_m;
  m.mount_pitch_rad = mount.pitch_rad;
  m.mount_yaw_rad = 0.0;  // reading0_rad turns the beams instead
  m.range_sigma_floor_m = mount.range_sigma_floor_m;
  m.range_sigma_fraction = mount.range_sigma_fraction;
  m.min_range_m = mount.min_range_m;
  return m;
}

LidarSource::LidarSource(LidarKind kind, SerialPort& port, const Clock& clock, int read_timeout_ms,
                         const Xv11Mount& mount)
    : kind_(kind), mount_(mount) {
  if (kind == LidarKind::kUrg) {
    UrgDriverConfig c;
    c.read_timeout_ms = read_timeout_ms;
    urg_ = std::make_unique<UrgDriver>(port, clock, c);
  } else {
    Xv11DriverConfig c;
    c.read_timeout_ms = read_timeout_ms;
    xv11_ = std::make_unique<Xv11Driver>(port, clock, c);
  }
}

bool LidarSource::poll(ScanView* out) {
  if (urg_) {
    if (!urg_->poll(&urg_scan_))
      return false;
    *out = ScanView{urg_scan_.ranges_m.data(), urg_scan_.ranges_m.size(),
                    urg_scan_.angle_min_rad,   urg_scan_.angle_increment_rad,
                    urg_scan_.t_first_beam_s,  urg_scan_.time_increment_s};
    return true;
  }
  if (!xv11_->poll(&xv11_scan_))
    return false;
  // Reading i, i degrees along the head's turn from the index mark, measured at t_first + i dt:
  // in the sensor frame's counter-clockwise angles, reading0 + direction x i degrees.
  *out = ScanView{xv11_scan_.ranges_m.data(), xv11_scan_.ranges_m.size(),
                  mount_.reading0_rad,        mount_.direction * xv11_scan_.angle_increment_rad,
                  xv11_scan_.t_first_beam_s,  xv11_scan_.time_increment_s};
  return true;
}

void LidarSource::stop() {
  if (urg_)
    urg_->stop();
  else
    xv11_->stop();
}

uint64_t LidarSource::opens() const {
  return urg_ ? urg_->counters().opens : xv11_->counters().opens;
}

uint64_t LidarSource::parser_errors() const {
  if (urg_)
    return urg_->parser_counters().errors();
  const Xv11Counters& c = xv11_->parser_counters();
  return c.bad_checksum + c.bad_index;
}

}  // namespace bluefoot::upper
