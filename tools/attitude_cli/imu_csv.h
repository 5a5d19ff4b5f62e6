// Reading an IMU recording for `tools/bluefoot ekf`: a CSV with a header row naming the columns
// (any order, extra columns ignored): t [s], gx gy gz [rad/s], ax ay az [m/s^2], optionally
// a2x a2y a2z [m/s^2] and mx my mz (any unit). Every error names the line and the column.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace bluefoot::tools {

struct ImuRow {
  double t_s = 0.0;
  std::array<double, 3> gyro{};
  std::array<double, 3> accel{};
  std::array<double, 3> accel2{};
  std::array<double, 3> mag{};
};

struct ImuRecording {
  bool has_t = false;
  bool has_accel2 = false;
  bool has_mag = false;
  std::vector<ImuRow> rows;
};

/// Parses `text` (the file's contents; `name` for messages). `need_t`: the t column is required
/// (without --rate). On error returns false with "NAME:LINE:COLUMN: what" in *error (COLUMN is
/// the 1-based field number and the column's name).
bool parse_imu_csv(const std::string& text, const std::string& name, bool need_t, ImuRecording* out,
                   std::string* error);

}  // namespace bluefoot::tools
