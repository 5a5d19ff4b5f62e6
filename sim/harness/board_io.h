// The board signals of a processor that runs in another process (multi-process SIL, lockstep.h).
// In process the simulator writes a HostBoard's inputs (foot switches, ADC pins, the IMU sample)
// and reads its outputs (power switches, the servo-bus direction pin with its time-stamped
// changes) directly. Across processes the simulator keeps a proxy board for each remote processor
// and does the same to it; these functions carry the difference as lcmt_board_io: the clock
// master captures the proxy's inputs, the node applies them to the real board before the step,
// captures the real board's outputs after it, and the master applies those to the proxy.
#pragma once

#include <string>

#include <bluefoot/lcmt_board_io.hpp>

#include "bluefoot/ports/host/host_board.h"
#include "harness/sil_harness.h"

namespace bluefoot::sim {

/// Master: the inputs the simulator wrote into `proxy` (its IMU sample is taken, as the
/// application would take it).
bluefoot::lcmt_board_io capture_board_inputs(const std::string& processor,
                                             ports::host::HostBoard& proxy, int64_t utime);
/// Node: writes `io`'s inputs into the processor's real board.
void apply_board_inputs(const bluefoot::lcmt_board_io& io, ports::host::HostBoard& board);
/// Node: the outputs after the step, taking the watched output's logged changes.
bluefoot::lcmt_board_io capture_board_outputs(const std::string& processor,
                                              ports::host::HostBoard& board, int64_t utime);
/// Master: replays `io`'s outputs on the proxy (the watched pin's changes at their times, then
/// every output's level; the safe state).
void apply_board_outputs(const bluefoot::lcmt_board_io& io, ports::host::HostBoard& proxy);
/// The same for a processor: its board's outputs and its application's status.
bluefoot::lcmt_board_io capture_processor_outputs(SimProcessor& p, int64_t utime);
void apply_processor_outputs(const bluefoot::lcmt_board_io& io, SimProcessor& proxy);

}  // namespace bluefoot::sim
