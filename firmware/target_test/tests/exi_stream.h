// A deterministic EXI byte stream for the on-target tests and the cost bench: every golden frame
// (exi_protocol/golden/vectors.json, bluefoot_exi_golden), `rounds` times, with pseudo-random
// garbage between frames and one frame damaged per round.
#pragma once

#include <cstddef>
#include <cstdint>

namespace bluefoot::target_test {

/// Builds the stream into out[0..cap); returns its length. `frames` gets the number of intact
/// frames written, `damaged` the number of damaged ones.
size_t build_exi_stream(int rounds, uint8_t* out, size_t cap, int* frames, int* damaged);

}  // namespace bluefoot::target_test
