#include "lidar_wire/urg_emulator.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "lidar_wire/scip_encoder.h"

namespace bluefoot::lidar_wire {

namespace {

constexpr size_t kMaxCommand = 64;  // longer host lines are dropped, as the sensor does

bool digits(const std::string& s, size_t at, size_t n, int* value) {
  if (at + n > s.size()) {
    return false;
  }
  int v = 0;
  for (size_t i = at; i < at + n; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) {
      return false;
    }
    v = v * 10 + (s[i] - '0');
  }
  *value = v;
  return true;
}

std::string two_digits(int v) {
  char b[4];
  std::snprintf(b, sizeof b, "%02d", v % 100);
  return b;
}

}  // namespace

UrgEmulator::UrgEmulator(const UrgGeometry& geometry, bool start_in_scip11)
    : geometry_(geometry), scip2_(!start_in_scip11) {}

uint32_t UrgEmulator::wire_value(float range_m, const UrgGeometry& g) {
  if (!(range_m > 0.0f)) {
    return 1;  // URG error code: no echo (every code < DMIN means "no valid range")
  }
  const long mm = std::lround(static_cast<double>(range_m) * 1000.0);
  if (mm < static_cast<long>(g.range_min_mm) || mm > static_cast<long>(g.range_max_mm)) {
    return 1;
  }
  return static_cast<uint32_t>(mm);
}

void UrgEmulator::receive(const uint8_t* data, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\n' || c == '\r') {
      if (!line_overflow_ && !line_.empty()) {
        command(line_);
      }
      line_.clear();
      line_overflow_ = false;
    } else if (line_.size() < kMaxCommand) {
      line_ += c;
    } else {
      line_overflow_ = true;
    }
  }
}

void UrgEmulator::put(const std::string& s) {
  out_.insert(out_.end(), s.begin(), s.end());
}

void UrgEmulator::reply(const std::string& echo, const std::string& status,
                        const std::string& body) {
  put(echo + "\n");
  put(scip_line_with_sum(status));
  put(body);
  put("\n");
}

bool UrgEmulator::parse_range_command(const std::string& line, bool md, RangeRequest* r,
                                      std::string* status) {
  const size_t len = md ? 15 : 12;
  if (line.size() != len || !digits(line, 2, 4, &r->start) || !digits(line, 6, 4, &r->end) ||
      !digits(line, 10, 2, &r->cluster)) {
    *status = "0C";  // insufficient or malformed parameters
    return false;
  }
  if (md) {
    int count = 0;
    if (!digits(line, 12, 1, &r->interval) || !digits(line, 13, 2, &count)) {
      *status = "0C";
      return false;
    }
    r->remaining = count;
    r->unlimited = count == 0;
  }
  if (r->start < geometry_.first_step || r->start > geometry_.last_step) {
    *status = "01";  // starting step out of range
    return false;
  }
  if (r->end < r->start || r->end > geometry_.last_step) {
    *status = "02";  // end step out of range
    return false;
  }
  if (r->cluster == 0) {
    r->cluster = 1;
  }
  r->continuous = md;
  r->echo_head = line.substr(0, md ? 13 : 12);
  return true;
}

void UrgEmulator::command(const std::string& line) {
  if (!scip2_) {
    // SCIP 1.1: the only command this emulator honours is the switch; status without checksum.
    if (line == "SCIP2.0") {
      scip2_ = true;
      put("SCIP2.0\n0\n\n");
    } else {
      put(line + "\nE\n\n");
    }
    return;
  }
  const std::string cmd = line.substr(0, std::min<size_t>(2, line.size()));
  if (line == "SCIP2.0") {
    reply(line, "0E");  // already in SCIP 2.0
  } else if (line == "BM") {
    reply(line, laser_on_ ? "02" : "00");
    laser_on_ = true;
  } else if (line == "QT") {
    laser_on_ = false;
    md_active_ = false;
    gd_waiting_.clear();
    reply(line, "00");
  } else if (line == "RS") {
    laser_on_ = false;
    md_active_ = false;
    gd_waiting_.clear();
    reply(line, "00");
  } else if (cmd == "MD" || cmd == "GD") {
    RangeRequest r;
    std::string status;
    if (!parse_range_command(line, cmd == "MD", &r, &status)) {
      reply(line, status);
      return;
    }
    if (cmd == "MD") {
      laser_on_ = true;  // MD switches the laser on by itself
      md_ = r;
      md_active_ = true;
      reply(line, "00");
    } else if (!laser_on_) {
      reply(line, "10");  // GD needs BM first
    } else {
      gd_waiting_.push_back(r);
    }
  } else {
    reply(line, "0E");  // undefined command
  }
}

void UrgEmulator::send_scan(const RangeRequest& r, const std::string& echo,
                            const std::string& status, const float* ranges_m, size_t n,
                            uint32_t sensor_time_ms) {
  std::vector<uint32_t> values;
  for (int s = r.start; s <= r.end; s += r.cluster) {
    // A cluster reports the nearest valid range of its steps (error code if none is valid).
    uint32_t best = 0;
    uint32_t error_code = 1;
    for (int k = s; k < std::min(s + r.cluster, r.end + 1); ++k) {
      const size_t i = static_cast<size_t>(k - geometry_.first_step);
      const uint32_t v = i < n ? wire_value(ranges_m[i], geometry_) : 1u;
      if (v < geometry_.range_min_mm) {
        error_code = v;
      } else if (best == 0 || v < best) {
        best = v;
      }
    }
    if (best == 0) {
      best = error_code;
    }
    values.push_back(best);
  }
  put(echo + "\n");
  put(scip_line_with_sum(status));
  put(scip_line_with_sum(scip_encode(sensor_time_ms & 0xFFFFFFu, 4)));
  put(scip_data_block(values.data(), values.size()));
  put("\n");
}

void UrgEmulator::sweep(const float* ranges_m, size_t n, uint32_t sensor_time_ms) {
  for (const RangeRequest& r : gd_waiting_) {
    send_scan(r, r.echo_head, "00", ranges_m, n, sensor_time_ms);
  }
  gd_waiting_.clear();
  if (!md_active_) {
    return;
  }
  if (md_.skip > 0) {
    --md_.skip;
    return;
  }
  md_.skip = md_.interval;
  int left = 0;
  if (!md_.unlimited) {
    left = --md_.remaining;
  }
  send_scan(md_, md_.echo_head + two_digits(left), "99", ranges_m, n, sensor_time_ms);
  if (!md_.unlimited && left <= 0) {
    md_active_ = false;
  }
}

size_t UrgEmulator::transmit(uint8_t* out, size_t cap) {
  const size_t k = std::min(cap, out_.size());
  for (size_t i = 0; i < k; ++i) {
    out[i] = out_.front();
    out_.pop_front();
  }
  return k;
}

}  // namespace bluefoot::lidar_wire
