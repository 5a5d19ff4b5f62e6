#include "bluefoot/apps/lower_brain/lower_brain_model.h"

namespace bluefoot::apps {

LowerBrainModel lower_brain_model_from(const params::LowerBrainParams& p,
                                       const params::Ax12Params& bus) {
  LowerBrainModel m{};
  m.tick_us = p.tick_us;
  m.rm48_feedback_us = p.rm48_feedback_us;
  m.gs_feedback_us = p.gs_feedback_us;
  m.gs_link_timeout_us = p.gs_link_timeout_us;
  m.rm48_link_timeout_us = p.rm48_link_timeout_us;
  m.power_off_delay_us = p.power_off_delay_us;
  m.adc_divider = p.adc_divider;
  m.battery_filter_tau_s = p.battery_filter_tau_s;
  m.battery_low_V = p.battery_low_v;
  m.battery_recover_V = p.battery_recover_v;
  m.battery_trip_us = p.battery_trip_us;
  m.foot_debounce_us = p.foot_debounce_us;
  m.power_fault_debounce_us = p.power_fault_debounce_us;
  m.bus = ax12::ax12_bus_model_from(bus);
  return m;
}

LowerBrainModel lower_brain_default_model() {
  return lower_brain_model_from(params::kLowerBrainDefaults, params::kAx12Defaults);
}

}  // namespace bluefoot::apps
