#include "bluefoot/ax12/bus_scheduler.h"

#include <cmath>

#include "bluefoot/ax12/parser.h"
#include "bluefoot/ax12/protocol.h"
#include "bluefoot/robot_model/servo_units.h"

namespace bluefoot::ax12 {

namespace {
// Outcomes passed to miss().
enum MissKind : int { kNoReply, kShortReply, kBadChecksum, kWrongId, kWrongLength };
// The slow-rotation read: Present Position .. Present Temperature (36..43).
constexpr uint8_t kFullReadBytes = 8;

uint16_t u16(const uint8_t* p) {
  return static_cast<uint16_t>(p[0] | (p[1] << 8));
}
}  // namespace

BusScheduler::BusScheduler(const BusModel& model, const ServoModel& servo)
    : model_(model), servo_model_(servo) {
  if (model_.servo_count > kMaxServos) {
    model_.servo_count = kMaxServos;
  }
  if (model_.lost_after_misses == 0) {
    model_.lost_after_misses = 1;
  }
  if (model_.lost_poll_every == 0) {
    model_.lost_poll_every = 1;
  }
  if (model_.torque_refresh_every == 0) {
    model_.torque_refresh_every = 1;
  }
  if (model_.baud_bps == 0) {
    model_.baud_bps = 1000000U;  // wire_time_us divides by it
  }
  // A timeout shorter than the delay it configures would miss every reply: at least the delay,
  // the longest reply (14 B) and 100 us.
  const uint32_t least = 2U * model_.return_delay_units + wire_time_us(14, model_.baud_bps) + 100U;
  if (model_.reply_timeout_us < least) {
    model_.reply_timeout_us = least;
  }
  if (model_.first_reply_timeout_us < model_.reply_timeout_us) {
    model_.first_reply_timeout_us = model_.reply_timeout_us;
  }
  for (int k = 0; k < kMaxServos; ++k) {
    goal_[k] = static_cast<uint16_t>(servo_model_.center_step);
    servos_[k].position = static_cast<uint16_t>(servo_model_.center_step);
    servos_[k].stale = true;
  }
}

void BusScheduler::set_goal_rad(int k, float q_rad) {
  if (k < 0 || k >= model_.servo_count || std::isnan(q_rad)) {
    return;
  }
  goal_[k] = servo_position_from_rad(servo_model_, q_rad);
  goal_set_ = true;
}

uint16_t BusScheduler::lost_mask() const {
  uint16_t m = 0;
  for (int k = 0; k < model_.servo_count; ++k) {
    m = static_cast<uint16_t>(m | (servos_[k].lost ? (1u << k) : 0u));
  }
  return m;
}

uint16_t BusScheduler::stale_mask() const {
  uint16_t m = 0;
  for (int k = 0; k < model_.servo_count; ++k) {
    m = static_cast<uint16_t>(m | (servos_[k].stale ? (1u << k) : 0u));
  }
  return m;
}

size_t BusScheduler::expected_params() const {
  switch (request_) {
    case Request::kPosition:
      return 2;
    case Request::kFull:
      return kFullReadBytes;
    case Request::kConfigure:
      return 0;
  }
  return 0;
}

void BusScheduler::accept(uint64_t now_us, const uint8_t* params) {
  ServoState& s = servos_[current_];
  if (request_ == Request::kConfigure) {
    s.configured = true;
  } else {
    s.position = u16(params);
    s.position_rad = servo_rad_from_position(servo_model_, s.position);
    s.updated_us = now_us;
    if (request_ == Request::kFull) {
      s.speed_raw = u16(params + 2);
      s.load_raw = u16(params + 4);
      s.voltage_dV = params[6];
      s.temperature_C = params[7];
    }
    // A servo heard for the first time, or again after it was lost (it may have lost power and
    // come back with the 500 us default delay), is configured on its next turn.
    if (!s.seen || s.lost) {
      s.configured = false;
    }
    s.stale = false;
  }
  s.seen = true;
  s.lost = false;
  s.misses_in_row = 0;
  ++s.counters.ok;
}

void BusScheduler::miss(int kind) {
  ServoState& s = servos_[current_];
  switch (kind) {
    case kNoReply:
      ++s.counters.no_reply;
      break;
    case kShortReply:
      ++s.counters.short_reply;
      break;
    case kBadChecksum:
      ++s.counters.bad_checksum;
      break;
    case kWrongId:
      ++s.counters.wrong_id;
      break;
    default:
      ++s.counters.wrong_length;
      break;
  }
  s.stale = true;
  if (s.misses_in_row < 255) {
    ++s.misses_in_row;
  }
  if (s.misses_in_row >= model_.lost_after_misses) {
    s.lost = true;
  }
}

bool BusScheduler::next_servo() {
  const bool poll_lost = cycle_index_ % model_.lost_poll_every == 0;
  for (int k = current_ + 1; k < model_.servo_count; ++k) {
    if (!servos_[k].lost || poll_lost) {
      current_ = k;
      return true;
    }
  }
  current_ = model_.servo_count;
  return false;
}

size_t BusScheduler::begin_cycle(uint64_t now_us, uint8_t* tx, size_t cap) {
  size_t n = 0;
  in_cycle_ = true;
  current_ = -1;
  cycle_start_us_ = now_us;
  const uint8_t on = 1;
  const uint8_t off = 0;
  if (torque_on_ && goal_set_) {
    // Goals first, then Torque Enable: a servo that powers up holds the goal it was just given.
    uint8_t ids[kMaxServos];
    uint8_t data[2 * kMaxServos];
    for (int k = 0; k < model_.servo_count; ++k) {
      ids[k] = static_cast<uint8_t>(model_.first_id + k);
      data[2 * k] = static_cast<uint8_t>(goal_[k] & 0xFFu);
      data[2 * k + 1] = static_cast<uint8_t>(goal_[k] >> 8);
    }
    const size_t w =
        encode_sync_write(kGoalPosition, 2, ids, data, model_.servo_count, tx + n, cap - n);
    counters_.tx_refused += w == 0 ? 1U : 0U;
    counters_.sync_writes += w != 0 ? 1U : 0U;
    n += w;
    if (!torque_sent_on_ || cycle_index_ % model_.torque_refresh_every == 0) {
      const size_t t = encode_write(kBroadcastId, kTorqueEnable, &on, 1, tx + n, cap - n);
      counters_.torque_writes += t != 0 ? 1U : 0U;
      torque_sent_on_ = t != 0;
      n += t;
    }
  } else {
    // Torque off is repeated every cycle: a servo that was not listening hears the next one.
    const size_t t = encode_write(kBroadcastId, kTorqueEnable, &off, 1, tx + n, cap - n);
    counters_.torque_writes += t != 0 ? 1U : 0U;
    counters_.tx_refused += t == 0 ? 1U : 0U;
    torque_sent_on_ = false;
    n += t;
  }
  return n;
}

size_t BusScheduler::start_transaction(uint8_t* tx, size_t cap) {
  ServoState& s = servos_[current_];
  const uint8_t id = static_cast<uint8_t>(model_.first_id + current_);
  size_t n = 0;
  if (s.seen && !s.configured) {
    request_ = Request::kConfigure;
    n = encode_write(id, kReturnDelayTime, &model_.return_delay_units, 1, tx, cap);
    counters_.config_writes += n != 0 ? 1U : 0U;
  } else {
    request_ = static_cast<uint32_t>(current_) == cycle_index_ % model_.servo_count
                   ? Request::kFull
                   : Request::kPosition;
    n = encode_read(id, kPresentPosition, static_cast<uint8_t>(expected_params()), tx, cap);
  }
  if (n == 0) {
    ++counters_.tx_refused;
    return 0;
  }
  waiting_ = true;
  reply_len_ = 0;
  return n;
}

size_t BusScheduler::step(uint64_t now_us, const uint8_t* rx, size_t rx_len, uint8_t* tx,
                          size_t cap) {
  // 1. The reply to the transaction in progress (bytes at other times are stray).
  if (waiting_) {
    for (size_t i = 0; i < rx_len; ++i) {
      if (reply_len_ < sizeof reply_) {
        reply_[reply_len_++] = rx[i];
      } else {
        ++counters_.stray_bytes;
      }
    }
    const uint8_t id = static_cast<uint8_t>(model_.first_id + current_);
    const Reply r = check_reply(reply_, reply_len_, id, expected_params());
    bool done = true;
    switch (r.status) {
      case ReplyStatus::kOk:
        servos_[current_].last_error = r.error;
        servos_[current_].counters.error_bits += r.error != 0 ? 1U : 0U;
        accept(now_us, r.params);
        break;
      case ReplyStatus::kBadChecksum:
        miss(kBadChecksum);
        break;
      case ReplyStatus::kWrongId:
        miss(kWrongId);
        break;
      case ReplyStatus::kWrongLength:
        miss(kWrongLength);
        break;
      case ReplyStatus::kPending:
        if (now_us < deadline_us_) {
          done = false;
        } else {
          miss(reply_len_ > r.noise ? kShortReply : kNoReply);
        }
        break;
    }
    if (!done) {
      return 0;
    }
    counters_.stray_bytes += static_cast<uint32_t>(r.noise);
    waiting_ = false;
  } else {
    counters_.stray_bytes += static_cast<uint32_t>(rx_len);
  }

  // 2. The next transaction, closing and opening cycles on the way.
  size_t n = 0;
  if (in_cycle_ && !torque_on_ && torque_sent_on_) {
    // Torque off does not wait for the cycle to end: it goes out before the next request.
    const uint8_t off = 0;
    n = encode_write(kBroadcastId, kTorqueEnable, &off, 1, tx, cap);
    counters_.torque_writes += n != 0 ? 1U : 0U;
    torque_sent_on_ = n == 0;
  }
  if (!in_cycle_) {
    if (model_.min_cycle_us != 0U && counters_.full_cycles + cycle_index_ != 0U &&
        now_us < cycle_start_us_ + model_.min_cycle_us) {
      return n;
    }
    n += begin_cycle(now_us, tx + n, cap - n);
  }
  if (!next_servo()) {
    ++counters_.full_cycles;
    counters_.last_cycle_us = static_cast<uint32_t>(now_us - cycle_start_us_);
    ++cycle_index_;
    in_cycle_ = false;
    if (model_.min_cycle_us == 0U) {
      n += begin_cycle(now_us, tx + n, cap - n);
      if (!next_servo()) {
        return n;  // no servo to ask: the cycle is the writes alone
      }
    } else {
      return n;
    }
  }
  // A servo not configured yet, or lost (it may be back with the 500 us default delay), gets
  // the longer timeout.
  const bool first = !servos_[current_].configured || servos_[current_].lost;
  const size_t t = start_transaction(tx + n, cap - n);
  if (t == 0) {
    return n;
  }
  n += t;
  const uint32_t wait = first ? model_.first_reply_timeout_us : model_.reply_timeout_us;
  deadline_us_ = now_us + wire_time_us(static_cast<uint32_t>(n), model_.baud_bps) + wait;
  return n;
}

}  // namespace bluefoot::ax12
