// The harness proof of issue 4: the HAL demo application on two simulated processors (TM4C and
// RM48 sides) joined by the Table 2 UART pair (223.4 kbaud each way) with fault injection, the
// simulator driving the TM4C board's ADC (servo-net battery) and foot-contact inputs. Used
// in-process (tests, default) and split across processes (lockstep.h).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "bluefoot/apps/hal_demo/hal_demo_app.h"
#include "harness/sil_harness.h"
#include "link/table2_links.h"

namespace bluefoot::sim {

struct HalDemoOptions {
  uint64_t seed = 1;
  int64_t period_us = 10000;  ///< both applications step at 100 Hz (the RM48 loop rate)
  LineConfig tm4c_to_rm48;    ///< baud, latency, faults (seed is derived from `seed`)
  LineConfig rm48_to_tm4c;
  float divider = 0.25f;  ///< battery divider of the board (pin volts per battery volt)
};

// The TM4C <-> RM48 pair of thesis Table 2.
inline constexpr const char* kDemoChannelTm4cToRm48 = table2_link(hal::UartId::kMotionBrain).a_to_b;
inline constexpr const char* kDemoChannelRm48ToTm4c = table2_link(hal::UartId::kMotionBrain).b_to_a;

/// The processors and applications of the demo inside one harness. A processor that is not
/// local here (multi-process) has no application in this process.
class HalDemo {
 public:
  HalDemo(SilHarness& harness, const HalDemoOptions& options, bool tm4c_local, bool rm48_local);
  /// Battery voltage the simulator puts on the TM4C's ADC at time t (sags in steps), V.
  static double battery_volts(int64_t t_us);
  /// Foot contact bits the simulator sets at time t.
  static uint8_t contact_bits(int64_t t_us);
  /// Counters of the local applications and lines, as one JSON object.
  nlohmann::json metrics() const;

 private:
  SilHarness& harness_;
  HalDemoOptions options_;
  SimProcessor* tm4c_ = nullptr;
  SimProcessor* rm48_ = nullptr;
  std::unique_ptr<apps::HalDemoApp> tm4c_app_, rm48_app_;
};

}  // namespace bluefoot::sim
