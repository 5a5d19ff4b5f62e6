#include "bluefoot/ax12/bus_model.h"

namespace bluefoot::ax12 {

namespace {
uint8_t u8(uint32_t v) {
  return static_cast<uint8_t>(v > 255U ? 255U : v);
}
}  // namespace

BusModel ax12_bus_model_from(const params::Ax12Params& p) {
  BusModel m{};
  m.first_id = u8(p.first_id);
  m.servo_count = u8(p.servo_count > kMaxServos ? kMaxServos : p.servo_count);
  m.baud_bps = p.baud_bps;
  m.return_delay_units = u8(p.return_delay_units);
  m.reply_timeout_us = p.reply_timeout_us;
  m.first_reply_timeout_us = p.first_reply_timeout_us;
  m.lost_after_misses = u8(p.lost_after_misses);
  m.lost_poll_every = u8(p.lost_poll_every);
  m.torque_refresh_every = u8(p.torque_refresh_every);
  m.min_cycle_us = p.min_cycle_us;
  return m;
}

BusModel ax12_default_bus_model() {
  return ax12_bus_model_from(params::kAx12Defaults);
}

}  // namespace bluefoot::ax12
