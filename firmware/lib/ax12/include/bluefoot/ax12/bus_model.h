// Constants of the AX-12A bus master (docs/lower_brain.md "Bus timing budget"): ids, the Return
// Delay Time written at start-up, reply timeouts, when a servo counts as lost, the slow rotation.
// Plain data, built once from the parameter table; the scheduler never changes it.
#pragma once

#include <cstdint>

#include "bluefoot/params/ax12_params.h"

namespace bluefoot::ax12 {

inline constexpr int kMaxServos = 16;

struct BusModel {
  uint8_t first_id;                 ///< joint k is servo id first_id + k (sim and robot: 1)
  uint8_t servo_count;              ///< servos on the bus, <= kMaxServos
  uint32_t baud_bps;                ///< 1 000 000 (Table 2); 10 bits per byte (8N1)
  uint8_t return_delay_units;       ///< Return Delay Time written to each servo, 2 us per unit
  uint32_t reply_timeout_us;        ///< configured servo: request's last byte -> reply complete
  uint32_t first_reply_timeout_us;  ///< a servo not configured yet (RDT may be the 500 us default)
  uint8_t lost_after_misses;        ///< N: this many failed replies in a row and the servo is lost
  uint8_t lost_poll_every;          ///< a lost servo is asked once every this many cycles
  uint8_t torque_refresh_every;     ///< Torque Enable re-sent every this many cycles while on
  uint32_t min_cycle_us;            ///< 0: cycles back to back; else at most one per this period
};

/// The model of parameter group `ax12` (firmware/lib/params/schema/ax12.toml: value, unit and
/// source of each).
BusModel ax12_bus_model_from(const params::Ax12Params& p);
/// ax12_bus_model_from(params::kAx12Defaults).
BusModel ax12_default_bus_model();

/// Wire time of `bytes` bytes at `baud_bps` (10 bits each), microseconds, rounded up.
constexpr uint32_t wire_time_us(uint32_t bytes, uint32_t baud_bps) {
  return static_cast<uint32_t>((10ULL * bytes * 1000000ULL + baud_bps - 1U) / baud_bps);
}

}  // namespace bluefoot::ax12
