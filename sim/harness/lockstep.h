// Multi-process SIL: the simulator (clock master) and each processor node run as separate
// processes over LCM UDP multicast (ttl=0) and stay in lockstep. Each step the master publishes
// lcmt_sim_clock (SIM_CLOCK) with, per UART channel, how many messages its sender had published
// by the end of the previous step; a node waits until it has received that many on each channel
// it listens to, runs the same tick as SilHarness::step() for its local processors, publishes
// its line traffic and answers lcmt_sim_ack (SIM_ACK). So a node sees exactly the bytes an
// in-process run would, and the runs agree bit for bit.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "harness/sil_harness.h"

namespace bluefoot::sim {

inline constexpr const char* kClockChannel = "SIM_CLOCK";
inline constexpr const char* kAckChannel = "SIM_ACK";

/// True if `url` is safe for a test: memq://, or udpm:// with ttl=0 (the default TTL of LCM is 0,
/// but it must be stated).
bool lcm_url_is_local(const std::string& url);

/// Runs the clock for `ticks` steps of `step_us` with the nodes named in `nodes`. Returns false
/// (with a message on stderr) if a node does not answer within `timeout_ms`.
bool run_clock_master(lcm::LCM& lcm, const std::vector<std::string>& nodes, int64_t ticks,
                      int64_t step_us, int timeout_ms = 10000);

/// Runs `harness` (its local processors) as node `name` until the master says stop. Returns false
/// on a timeout or a protocol error.
bool run_lockstep_node(SilHarness& harness, const std::string& name, int timeout_ms = 10000);

}  // namespace bluefoot::sim
