#include "drivers/xv11_driver.h"

namespace bluefoot::upper {

namespace {
constexpr int kPackets = 90;
constexpr int kReadingsPerPacket = 4;
constexpr double kMinTimingRpm = 10.0;  // below, the head has stalled: no time axis
}  // namespace

const char* to_string(Xv11Driver::State s) {
  return s == Xv11Driver::State::kStreaming ? "streaming" : "closed";
}

Xv11Driver::Xv11Driver(SerialPort& port, const Clock& clock, const Xv11DriverConfig& config)
    : port_(port),
      clock_(clock),
      config_(config),
      parser_([&] {
        Xv11Config c;
        c.min_rpm = config.min_rpm;
        c.max_rpm = config.max_rpm;
        return c;
      }()),
      sync_([&] {
        TimeSyncConfig c;
        c.min_latency_s = 22.0 * 10.0 / config.baud;
        c.max_samples = 300;  // a minute of turns at 5 Hz
        return c;
      }()),
      buf_(1024) {}

double Xv11Driver::packet_latency_s() const {
  return 22.0 * 10.0 / config_.baud;
}

void Xv11Driver::lost(double now, bool timeout) {
  ++(timeout ? counters_.data_timeouts : counters_.port_lost);
  port_.close();
  state_ = State::kClosed;
  next_open_s_ = now;  // try at once; the next try waits reopen_period_s
}

void Xv11Driver::stop() {
  port_.close();
  state_ = State::kClosed;
}

void Xv11Driver::on_packet(double received_s) {
  const int k = parser_.last_index();
  const double rpm = parser_.last_rpm();
  const bool gap = axis_ && received_s - last_packet_s_ > config_.max_gap_s;
  last_packet_s_ = received_s;
  if (!(rpm >= kMinTimingRpm) || gap) {
    // A stalled head or a long silence: the turned angle since the last packet is unknown.
    if (axis_) {
      ++counters_.time_restarts;
    }
    axis_ = false;
    sync_.reset();
    current_ = TurnTiming{};
    if (!(rpm >= kMinTimingRpm)) {
      return;
    }
  }
  if (!axis_) {
    axis_ = true;
    axis_sensor_s_ = 0.0;
  } else {
    // The head turned from the last packet's fourth reading to this one's: index difference x 4
    // readings (a whole turn when the index repeats), at the mean of the two reported speeds.
    int packets = (k - axis_index_ + kPackets) % kPackets;
    if (packets == 0) {
      packets = kPackets;
    }
    axis_sensor_s_ += packets * kReadingsPerPacket * 60.0 / (360.0 * 0.5 * (rpm + axis_rpm_));
  }
  axis_index_ = k;
  axis_rpm_ = rpm;
  const double delay = received_s - axis_sensor_s_;
  if (!current_.started) {
    current_.started = true;
    current_.start_sensor_s =
        axis_sensor_s_ - (kReadingsPerPacket * k + kReadingsPerPacket - 1) * 60.0 / (360.0 * rpm);
  }
  if (delay < current_.best_delay_s) {
    current_.best_sensor_s = axis_sensor_s_;
    current_.best_received_s = received_s;
    current_.best_delay_s = delay;
  }
}

bool Xv11Driver::finish_turn(double now, Xv11Scan* out) {
  const Xv11Turn& t = parser_.turn();
  if (closed_.started) {
    sync_.add(closed_.best_sensor_s, closed_.best_received_s);
  }
  if (t.packets < config_.min_packets) {
    ++counters_.incomplete_refused;
    return false;
  }
  if (!(t.rpm >= config_.min_rpm && t.rpm <= config_.max_rpm)) {
    ++counters_.speed_refused;
    return false;
  }
  if (!closed_.started || sync_.samples() == 0) {
    return false;  // its packets came before the time axis (re)started: no time for it
  }
  out->t_first_beam_s = sync_.to_robot(closed_.start_sensor_s);
  out->time_increment_s = 60.0 / (360.0 * t.rpm) * (1.0 + sync_.skew());
  out->t_received_s = now;
  out->rpm = t.rpm;
  out->packets = t.packets;
  for (size_t i = 0; i < out->ranges_m.size(); ++i) {
    const bool valid = t.flag[i] == Xv11Flag::kValid;
    out->ranges_m[i] = valid ? static_cast<float>(t.distance_mm[i]) * 1e-3f : 0.0f;
  }
  out->distance_mm = t.distance_mm;
  out->flag = t.flag;
  out->strength = t.strength;
  ++counters_.scans;
  return true;
}

bool Xv11Driver::poll(Xv11Scan* out) {
  double now = clock_.now_s();
  if (state_ == State::kClosed) {
    if (!try_reopen(port_, now, config_.reopen_period_s, &next_open_s_, &counters_.open_failures)) {
      return false;
    }
    ++counters_.opens;
    parser_.reset();
    sync_.reset();
    axis_ = false;
    current_ = closed_ = TurnTiming{};
    buf_at_ = buf_len_ = 0;
    port_.flush_input();
    state_ = State::kStreaming;
    last_packet_s_ = now;
  }
  if (now - last_packet_s_ > config_.data_timeout_s) {
    lost(now, true);
    return false;
  }
  if (buf_at_ == buf_len_) {
    const long n = port_.read(buf_.data(), buf_.size(), config_.read_timeout_ms);
    now = clock_.now_s();
    if (n < 0) {
      lost(now, false);
      return false;
    }
    buf_at_ = 0;
    buf_len_ = static_cast<size_t>(n);
    read_at_s_ = now;
  }
  // The last byte of a read arrived by read_at_s_, each one before it at least a byte time
  // earlier (the line rate).
  const double byte_s = 10.0 / config_.baud;
  while (buf_at_ < buf_len_) {
    const size_t j = buf_at_++;
    const uint64_t before = parser_.counters().packets;
    const bool turn = parser_.push(buf_[j]);
    if (parser_.counters().packets == before) {
      continue;
    }
    if (turn) {
      closed_ = current_;
      current_ = TurnTiming{};
    }
    on_packet(read_at_s_ - static_cast<double>(buf_len_ - 1 - j) * byte_s);
    if (turn && finish_turn(read_at_s_, out)) {
      return true;
    }
  }
  return false;
}

}  // namespace bluefoot::upper
