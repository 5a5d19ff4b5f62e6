// The servo-bus phase at the bus master's own pace. On the chip the lower brain answers a servo's
// reply within microseconds (its scheduler runs on every UART interrupt), not at its next 1 ms
// tick; a bus exchanged once per tick would cap the cycle at one transaction per tick or two.
// When the bus master has a `poll` (SimProcessor::poll), this phase splits the tick into
// sub-steps: in each, the servos take the master's bytes and answer, the replies that have
// arrived reach the master's UART, the master polls (its clock at the sub-step time) and its new
// bytes go on the line. Deterministic, in process; the multi-process lockstep keeps the per-tick
// exchange.
#pragma once

#include <cstdint>

#include <lcm/lcm-cpp.hpp>

#include "harness/sil_harness.h"
#include "link/lcm_uart.h"
#include "run/servo_bus_endpoint.h"

namespace bluefoot::sim {

/// Sub-step of the servo-bus phase, microseconds (the lower brain's bus cycle in SIL: 3.9 ms).
inline constexpr int64_t kServoBusSubstep_us = 100;

/// Runs the bus over [t_us, t_us + step_us) in sub-steps of `sub_us`, after the master stepped at
/// t_us and the lines were pumped for the tick.
void exchange_servo_bus_substeps(lcm::LCM& lcm, ServoBusEndpoint& servos, LcmUartSender& to_servos,
                                 LcmUartReceiver& from_servos, SimProcessor& master, int64_t t_us,
                                 int64_t step_us, int64_t sub_us = kServoBusSubstep_us);

}  // namespace bluefoot::sim
