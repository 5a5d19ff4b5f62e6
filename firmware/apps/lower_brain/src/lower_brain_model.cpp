#include "bluefoot/apps/lower_brain/lower_brain_model.h"

namespace bluefoot::apps {

LowerBrainModel lower_brain_default_model() {
  LowerBrainModel m{};
  m.tick_us = 1000U;
  m.rm48_feedback_us = 10000U;  // 100 Hz, the RM48's loop (Tm4cToRm48 rate in the schema)
  m.gs_feedback_us = 100000U;   // 10 Hz (Tm4cToGs rate)
  // The ground station sends at 10 Hz over an XBee link that loses packets: 5 in a row (0.5 s).
  m.gs_link_timeout_us = 500000U;
  // The RM48 sends at 100 Hz: 5 missed packets (50 ms) is a stopped motion brain, not noise.
  m.rm48_link_timeout_us = 50000U;
  // Torque off must reach the servos before their power goes: two worst-case bus cycles.
  m.power_off_delay_us = 20000U;
  m.adc_divider = 0.25f;  // board divider [U]: the simulator's, until the board file defines it
  m.battery_filter_tau_s = 0.5f;
  m.battery_low_V = 10.5f;      // 3.5 V per cell under load
  m.battery_recover_V = 11.1f;  // 3.7 V per cell
  m.battery_trip_us = 1000000U;
  m.foot_debounce_us = 5000U;
  m.power_fault_debounce_us = 2000U;
  m.bus = ax12::ax12_default_bus_model();
  return m;
}

}  // namespace bluefoot::apps
