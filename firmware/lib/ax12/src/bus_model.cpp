#include "bluefoot/ax12/bus_model.h"

namespace bluefoot::ax12 {

BusModel ax12_default_bus_model() {
  BusModel m{};
  m.first_id = 1;
  m.servo_count = kMaxServos;
  m.baud_bps = 1000000U;
  // 10 units = 20 us: over the TM4C's turn-around (EOT interrupt, a few us at 80 MHz) with margin;
  // the 500 us default would cap the cycle at 90 Hz (docs/lower_brain.md).
  m.return_delay_units = 10;
  // 20 us delay + the longest reply (14 B = 140 us) + 140 us margin for the servo's own latency.
  m.reply_timeout_us = 300;
  // An unconfigured servo may still wait the 500 us default before its reply.
  m.first_reply_timeout_us = 800;
  m.lost_after_misses = 5;
  m.lost_poll_every = 10;
  m.torque_refresh_every = 20;
  m.min_cycle_us = 0;
  return m;
}

}  // namespace bluefoot::ax12
