// bluefoot_attitude_tool: the firmware's attitude EKF (float32, firmware/lib/attitude) on a
// recorded IMU CSV, behind `tools/bluefoot ekf` (tools/bluefoot_cli/commands/ekf.py).
//
//   bluefoot_attitude_tool --csv IN --out OUT [--rate HZ] [--no-mag] [--no-mag-cal]
//
// OUT: header t,roll,pitch,yaw (rad; ZYX Euler angles of the sensor frame in an earth frame with
// z up and x towards magnetic north, or the start heading without a magnetometer), one row per
// input row. Offline, the tool may look at the whole file first: it fits the magnetometer's
// hard/soft iron (mag_calibration.h) and learns the gyro bias in a first pass over the first
// 30 s, then runs the filter from the start with that bias as its prior. A summary (counters,
// calibration) goes to stderr as one JSON line. Errors name the line and column; OUT is written
// only when the whole run succeeded.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bluefoot/attitude/attitude_filter.h"
#include "bluefoot/attitude/attitude_model.h"
#include "bluefoot/attitude/mag_calibration.h"
#include "imu_csv.h"

namespace {

namespace att = bluefoot::attitude;
using bluefoot::tools::ImuRecording;

struct Options {
  std::string csv, out;
  double rate_hz = 0.0;
  bool no_mag = false;
  bool no_mag_cal = false;
  std::string debug_out;  ///< per-row filter diagnostics (development aid)
};

int usage(const char* msg) {
  std::fprintf(stderr,
               "bluefoot_attitude_tool: %s\nusage: bluefoot_attitude_tool --csv IN --out OUT "
               "[--rate HZ] [--no-mag] [--no-mag-cal]\n",
               msg);
  return 2;
}

/// Fit (ellipsoid or sphere), a refit without the readings off the first fit by > 15 % (local
/// disturbances), and the spread/coverage of the readings under the result.
bool fit_twice(const ImuRecording& rec, bool sphere, att::MagCalibrationT<double>* cal) {
  auto solve = [sphere](const att::MagFitT<double>& f, att::MagCalibrationT<double>* c) {
    return sphere ? att::mag_fit_solve_sphere(f, c) : att::mag_fit_solve(f, c);
  };
  att::Vec3T<double> mean = att::Vec3T<double>::Zero();
  double count = 0.0;
  for (const auto& r : rec.rows) {
    const att::Vec3T<double> m(r.mag[0], r.mag[1], r.mag[2]);
    if (att::all_finite(m)) {
      mean += m;
      count += 1.0;
    }
  }
  att::MagFitT<double> fit;
  att::mag_fit_set_origin(fit, att::Vec3T<double>(mean / (count > 0.0 ? count : 1.0)));
  for (const auto& r : rec.rows) {
    att::mag_fit_add(fit, att::Vec3T<double>(r.mag[0], r.mag[1], r.mag[2]));
  }
  if (!solve(fit, cal)) {
    return false;
  }
  att::MagFitT<double> fit2;
  att::mag_fit_set_origin(fit2, fit.origin);
  for (const auto& r : rec.rows) {
    const att::Vec3T<double> m(r.mag[0], r.mag[1], r.mag[2]);
    if (std::fabs(cal->gain.cwiseProduct(m - cal->offset).norm() - 1.0) < 0.15) {
      att::mag_fit_add(fit2, m);
    }
  }
  if (!solve(fit2, cal)) {
    return false;
  }
  att::MagSpreadT<double> s;
  for (const auto& r : rec.rows) {
    att::mag_spread_add(s, *cal, att::Vec3T<double>(r.mag[0], r.mag[1], r.mag[2]));
  }
  att::mag_spread_finish(s, cal);
  return true;
}

/// Calibration of the magnetometer from the whole recording, if it helps; else identity. The
/// ellipsoid needs readings in many directions (coverage >= 0.1); with fewer, the sphere (hard
/// iron only, coverage >= 0.02); applied only when the norm's spread drops by 30 %.
att::MagCalibrationT<double> calibrate(const ImuRecording& rec, std::string* note) {
  const att::MagCalibrationT<double> none;
  att::MagCalibrationT<double> cal;
  const char* kind = "ellipsoid";
  bool ok = fit_twice(rec, false, &cal) && cal.coverage >= 0.1;
  if (!ok) {
    kind = "sphere";
    ok = fit_twice(rec, true, &cal) && cal.coverage >= 0.02;
  }
  if (!ok) {
    *note = "fit refused (too few directions)";
    return none;
  }
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s, coverage %.3f, norm spread %.4f -> %.4f", kind, cal.coverage,
                cal.norm_spread_before, cal.norm_spread_after);
  *note = buf;
  if (!(cal.norm_spread_after < 0.7 * cal.norm_spread_before)) {
    *note += " (not applied: no gain)";
    return none;
  }
  *note += " (applied)";
  return cal;
}

att::AttitudeInput make_input(const ImuRecording& rec, size_t i, uint64_t stamp_us, bool use_mag,
                              const att::MagCalibrationT<double>& cal) {
  const auto& r = rec.rows[i];
  att::AttitudeInput in;
  in.stamp_us = stamp_us;
  for (int k = 0; k < 3; ++k) {
    const auto j = static_cast<size_t>(k);
    in.gyro_radps[k] = static_cast<float>(r.gyro[j]);
    in.accel1_mps2[k] = static_cast<float>(r.accel[j]);
    in.accel2_mps2[k] = static_cast<float>(r.accel2[j]);
    in.mag[k] = static_cast<float>(cal.gain[k] * (r.mag[j] - cal.offset[k]));
  }
  in.has_accel2 = rec.has_accel2;
  in.has_mag = rec.has_mag && use_mag;
  return in;
}

bool read_file(const std::string& path, std::string* text) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    return false;
  }
  std::ostringstream ss;
  ss << f.rdbuf();
  *text = ss.str();
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* what) -> const char* {
      if (i + 1 >= argc) {
        std::exit(usage((std::string(what) + " needs a value").c_str()));
      }
      return argv[++i];
    };
    if (a == "--csv") {
      o.csv = value("--csv");
    } else if (a == "--out") {
      o.out = value("--out");
    } else if (a == "--rate") {
      char* end = nullptr;
      const char* v = value("--rate");
      o.rate_hz = std::strtod(v, &end);
      if (*end != '\0' || !std::isfinite(o.rate_hz) || o.rate_hz <= 0.0 || o.rate_hz > 1e5) {
        return usage("--rate needs a positive rate in Hz");
      }
    } else if (a == "--no-mag") {
      o.no_mag = true;
    } else if (a == "--debug-out") {
      o.debug_out = value("--debug-out");
    } else if (a == "--no-mag-cal") {
      o.no_mag_cal = true;
    } else {
      return usage(("unknown argument " + a).c_str());
    }
  }
  if (o.csv.empty() || o.out.empty()) {
    return usage("--csv and --out are required");
  }
  std::string text;
  if (!read_file(o.csv, &text)) {
    std::fprintf(stderr, "bluefoot_attitude_tool: cannot read %s\n", o.csv.c_str());
    return 1;
  }
  ImuRecording rec;
  std::string error;
  if (!bluefoot::tools::parse_imu_csv(text, o.csv, o.rate_hz <= 0.0, &rec, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  const size_t n = rec.rows.size();
  // Time stamps: from t (relative to the first row), or the row index at --rate.
  std::vector<uint64_t> stamp(n);
  std::vector<double> t_out(n);
  for (size_t i = 0; i < n; ++i) {
    const double t =
        o.rate_hz > 0.0 ? static_cast<double>(i) / o.rate_hz : rec.rows[i].t_s - rec.rows[0].t_s;
    stamp[i] = static_cast<uint64_t>(std::llround(t * 1e6));
    t_out[i] = rec.has_t ? rec.rows[i].t_s : t;
  }
  // The model: the parameter table's defaults. Without a second accelerometer the recording's
  // sensor frame is the IMU itself (no lever arm); with one, the robot's mounting points.
  att::AttitudeModel model = att::attitude_default_model(bluefoot::bluefoot_default_model());
  if (!rec.has_accel2) {
    model.accel1_B_m.setZero();
  }
  const bool use_mag = rec.has_mag && !o.no_mag;
  std::string cal_note = "none";
  att::MagCalibrationT<double> cal;
  if (use_mag && !o.no_mag_cal) {
    cal = calibrate(rec, &cal_note);
  }
  // Pass 1: the gyro bias over the first 30 s.
  att::AttitudeState warm;
  for (size_t i = 0; i < n && stamp[i] <= 30000000U; ++i) {
    att::attitude_update(model, warm, make_input(rec, i, stamp[i], use_mag, cal));
  }
  // Pass 2: from the start with that bias.
  att::AttitudeState s;
  if (warm.initialized) {
    s.gyro_bias = warm.gyro_bias;
    const float var = warm.P.block<3, 3>(3, 3).trace() / 3.0F;
    s.bias_prior_std = std::sqrt(var > 0.0F ? var : 0.0F) + 0.002F;
  }
  std::vector<att::Vec3T<float>> rpy(n);
  size_t first = n;
  std::FILE* dbg = o.debug_out.empty() ? nullptr : std::fopen(o.debug_out.c_str(), "w");
  for (size_t i = 0; i < n; ++i) {
    att::attitude_update(model, s, make_input(rec, i, stamp[i], use_mag, cal));
    if (dbg != nullptr) {
      std::fprintf(dbg, "%zu,%d,%d,%d,%g,%g,%g,%g,%g\n", i, s.last.accel_used, s.last.mag_used,
                   s.last.at_rest, static_cast<double>(s.last.accel_nis),
                   static_cast<double>(s.last.mag_nis), std::sqrt(static_cast<double>(s.P(0, 0))),
                   static_cast<double>(s.gyro_bias.norm()),
                   static_cast<double>(s.counters.accel_recoveries));
    }
    if (s.initialized && first == n) {
      first = i;
    }
    rpy[i] = s.initialized ? att::attitude_rpy(s) : att::Vec3T<float>::Zero();
  }
  if (dbg != nullptr) {
    std::fclose(dbg);
  }
  if (first == n) {
    std::fprintf(stderr, "%s: no row with a finite accelerometer reading: nothing to estimate\n",
                 o.csv.c_str());
    return 1;
  }
  for (size_t i = 0; i < first; ++i) {
    rpy[i] = rpy[first];  // rows before the start: the first estimate
  }
  const std::string tmp = o.out + ".partial";
  {
    std::FILE* f = std::fopen(tmp.c_str(), "w");
    if (f == nullptr) {
      std::fprintf(stderr, "bluefoot_attitude_tool: cannot write %s\n", o.out.c_str());
      return 1;
    }
    std::fprintf(f, "t,roll,pitch,yaw\n");
    for (size_t i = 0; i < n; ++i) {
      std::fprintf(f, "%.9g,%.7g,%.7g,%.7g\n", t_out[i], static_cast<double>(rpy[i][0]),
                   static_cast<double>(rpy[i][1]), static_cast<double>(rpy[i][2]));
    }
    const bool ok = std::fflush(f) == 0 && std::ferror(f) == 0;
    std::fclose(f);
    if (!ok || std::rename(tmp.c_str(), o.out.c_str()) != 0) {
      std::remove(tmp.c_str());
      std::fprintf(stderr, "bluefoot_attitude_tool: cannot write %s\n", o.out.c_str());
      return 1;
    }
  }
  const att::AttitudeCounters& c = s.counters;
  std::fprintf(stderr,
               "{\"rows\": %zu, \"mag\": %s, \"mag_calibration\": \"%s\", \"gyro_bias_radps\": "
               "[%.6f, %.6f, %.6f], \"rejected_nonfinite\": %u, \"repeated_time\": %u, "
               "\"gaps\": %u, \"reinits\": %u, \"accel_used\": %u, \"accel_rejected_norm\": %u, "
               "\"accel_rejected_nis\": %u, \"accel_nonfinite\": %u, \"mag_used\": %u, "
               "\"mag_rejected_norm\": %u, \"mag_rejected_dip\": %u, \"mag_rejected_nis\": %u, "
               "\"mag_nonfinite\": %u, \"mag_relearned\": %u, \"rest_updates\": %u}\n",
               n, use_mag ? "true" : "false", cal_note.c_str(), static_cast<double>(s.gyro_bias[0]),
               static_cast<double>(s.gyro_bias[1]), static_cast<double>(s.gyro_bias[2]),
               c.rejected_nonfinite, c.repeated_time, c.gaps, c.reinits, c.accel_used,
               c.accel_rejected_norm, c.accel_rejected_nis, c.accel_nonfinite, c.mag_used,
               c.mag_rejected_norm, c.mag_rejected_dip, c.mag_rejected_nis, c.mag_nonfinite,
               c.mag_relearned, c.rest_updates);
  return 0;
}
