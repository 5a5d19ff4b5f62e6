// Every constant of the lower brain application (docs/lower_brain.md "Safety limits" and "Link
// timeouts"): rates, link timeouts, 3S battery thresholds,
// debounce times. Plain data, built once from the parameter table (schema/lower_brain.toml holds
// value, unit and source of each); tests build other values without touching the defaults.
#pragma once

#include <cstdint>

#include "bluefoot/ax12/bus_model.h"
#include "bluefoot/params/lower_brain_params.h"

namespace bluefoot::apps {

struct LowerBrainModel {
  uint32_t tick_us;               ///< period of step() (the port's tick), 1000
  uint32_t rm48_feedback_us;      ///< Tm4cToRm48 period, 10 000 (100 Hz, Table 5 rates)
  uint32_t gs_feedback_us;        ///< Tm4cToGs period, 100 000 (10 Hz)
  uint32_t gs_link_timeout_us;    ///< no valid GsToTm4c for this long: gs_link_lost
  uint32_t rm48_link_timeout_us;  ///< no valid Rm48ToTm4c for this long: rm48_link_lost
  uint32_t power_off_delay_us;  ///< torque off -> leg power off (the torque-off must reach the bus)
  float adc_divider;            ///< pin volts per battery volt (board divider)
  float battery_filter_tau_s;   ///< first-order low-pass of both nets
  float battery_low_V;          ///< 3S pack: below this (filtered) for battery_trip_us: low
  float battery_recover_V;      ///< ... and it counts as recovered only above this (hysteresis)
  uint32_t battery_trip_us;     ///< a dip must last this long (servo current spikes do not trip)
  uint32_t foot_debounce_us;    ///< a foot switch must hold a new level this long
  uint32_t power_fault_debounce_us;  ///< the fault flag must hold this long
  ax12::BusModel bus;
};

/// The model of parameter groups `lower_brain` and `ax12` (firmware/lib/params/schema).
LowerBrainModel lower_brain_model_from(const params::LowerBrainParams& p,
                                       const params::Ax12Params& bus);
/// lower_brain_model_from() of the defaults.
LowerBrainModel lower_brain_default_model();

}  // namespace bluefoot::apps
