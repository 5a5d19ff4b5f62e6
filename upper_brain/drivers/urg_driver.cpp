#include "drivers/urg_driver.h"

#include <cmath>
#include <cstdio>

namespace bluefoot::upper {

namespace {
constexpr int kMaxRetries = 3;  // resends of a command before the port is re-opened
}

const char* to_string(UrgDriver::State s) {
  switch (s) {
    case UrgDriver::State::kClosed:
      return "closed";
    case UrgDriver::State::kSwitching:
      return "switching to SCIP 2.0";
    case UrgDriver::State::kStarting:
      return "starting MD";
    case UrgDriver::State::kStreaming:
      return "streaming";
  }
  return "?";
}

UrgDriver::UrgDriver(SerialPort& port, const Clock& clock, const UrgDriverConfig& config)
    : port_(port),
      clock_(clock),
      config_(config),
      sync_([&] {
        // The stamp marks the first step of the sweep; the reply cannot leave before the mirror
        // has passed the last one (682 of 1024 steps of a 100 ms turn later).
        TimeSyncConfig c;
        c.min_latency_s = config.min_latency_s + config.scan_period_s *
                                                     (config.last_step - config.first_step + 1) /
                                                     config.steps_per_turn;
        return c;
      }()),
      buf_(4096) {}

std::string UrgDriver::md_command() const {
  char b[32];
  std::snprintf(b, sizeof b, "MD%04d%04d%02d000", config_.first_step, config_.last_step,
                config_.cluster);
  return b;
}

bool UrgDriver::send(const std::string& s, double now) {
  if (!port_.write(reinterpret_cast<const uint8_t*>(s.data()), s.size(), config_.read_timeout_ms)) {
    lost(now);
    return false;
  }
  return true;
}

void UrgDriver::lost(double now) {
  ++counters_.port_lost;
  port_.close();
  state_ = State::kClosed;
  next_open_s_ = now;  // try at once; the next try waits reopen_period_s
}

void UrgDriver::stop() {
  if (port_.is_open()) {
    const std::string qt = "QT\n";
    port_.write(reinterpret_cast<const uint8_t*>(qt.data()), qt.size(), config_.read_timeout_ms);
  }
  port_.close();
  state_ = State::kClosed;
}

bool UrgDriver::handle_reply(const ScipReply& r, double now) {
  if (state_ == State::kSwitching && r.echo == "SCIP2.0") {
    // "0" from SCIP 1.1 (switched now), "0E" from SCIP 2.0 (was already).
    if (r.status == "0" || r.status == "0E") {
      state_ = State::kStarting;
      retries_ = 0;
      deadline_s_ = now + config_.reply_timeout_s;
      return send(md_command() + "\n", now);
    }
    ++counters_.bad_status;
  } else if (state_ == State::kStarting && r.echo == md_command()) {
    if (r.status == "00") {
      state_ = State::kStreaming;
      last_scan_s_ = now;
      return true;
    }
    ++counters_.bad_status;
  }
  return true;
}

bool UrgDriver::make_scan(const ScipScan& s, double now, UrgScan* out) {
  if (s.start_step != config_.first_step || s.end_step != config_.last_step ||
      s.cluster != config_.cluster) {
    ++counters_.ignored_scans;
    return false;  // not the scan this driver asked for (a stale stream)
  }
  const double sensor_s = static_cast<double>(unwrap_.unwrap(s.timestamp_ms)) * 1e-3;
  sync_.add(sensor_s, now);
  const double step_rad = 2.0 * M_PI / config_.steps_per_turn;
  out->sensor_ms = s.timestamp_ms;
  out->t_received_s = now;
  out->t_first_beam_s = sync_.to_robot(sensor_s);
  out->time_increment_s = config_.scan_period_s * s.cluster / config_.steps_per_turn;
  out->angle_min_rad = (s.start_step - config_.front_step) * step_rad;
  out->angle_increment_rad = s.cluster * step_rad;
  out->ranges_m.resize(s.values.size());
  out->error_code.resize(s.values.size());
  for (size_t i = 0; i < s.values.size(); ++i) {
    const uint32_t v = s.values[i];
    const bool ok = v >= config_.range_min_mm;
    out->ranges_m[i] = ok ? static_cast<float>(v) * 1e-3f : 0.0f;
    out->error_code[i] = ok ? 0 : static_cast<uint8_t>(v);
  }
  ++counters_.scans;
  last_scan_s_ = now;
  return true;
}

bool UrgDriver::poll(UrgScan* out) {
  double now = clock_.now_s();
  if (state_ == State::kClosed) {
    if (!try_reopen(port_, now, config_.reopen_period_s, &next_open_s_, &counters_.open_failures)) {
      return false;
    }
    ++counters_.opens;
    parser_.reset();
    unwrap_.reset();
    sync_.reset();
    buf_at_ = buf_len_ = 0;
    port_.flush_input();
    state_ = State::kSwitching;
    retries_ = 0;
    deadline_s_ = now + config_.reply_timeout_s;
    if (!send("SCIP2.0\n", now)) {
      return false;
    }
  }
  // Timeouts: resend a handshake command, or give the sensor up and re-open.
  if (state_ == State::kStreaming && now - last_scan_s_ > config_.scan_timeout_s) {
    ++counters_.scan_timeouts;
    port_.close();
    state_ = State::kClosed;
    next_open_s_ = now;
    return false;
  }
  if ((state_ == State::kSwitching || state_ == State::kStarting) && now > deadline_s_) {
    ++counters_.reply_timeouts;
    if (++retries_ > kMaxRetries) {
      port_.close();
      state_ = State::kClosed;
      next_open_s_ = now + config_.reopen_period_s;
      return false;
    }
    deadline_s_ = now + config_.reply_timeout_s;
    if (!send(state_ == State::kSwitching ? "SCIP2.0\n" : md_command() + "\n", now)) {
      return false;
    }
  }
  if (buf_at_ == buf_len_) {
    const long n = port_.read(buf_.data(), buf_.size(), config_.read_timeout_ms);
    now = clock_.now_s();
    if (n < 0) {
      lost(now);
      return false;
    }
    buf_at_ = 0;
    buf_len_ = static_cast<size_t>(n);
  }
  // Parse until the buffer is used up or a scan is complete (the rest waits for the next call).
  while (buf_at_ < buf_len_) {
    const ScipParser::Event e = parser_.push(buf_[buf_at_++]);
    if (e == ScipParser::Event::kReply) {
      if (!handle_reply(parser_.reply(), now)) {
        return false;
      }
    } else if (e == ScipParser::Event::kScan) {
      if (state_ != State::kStreaming) {
        ++counters_.ignored_scans;  // a stream left running, before our MD was acknowledged
      } else if (make_scan(parser_.scan(), now, out)) {
        return true;
      }
    }
  }
  return false;
}

}  // namespace bluefoot::upper
