// In-process fuzzing of the two LIDAR parsers (the harness calls them directly). An input is one
// valid frame (a SCIP MD/GD reply of random extent, or an XV-11 packet) damaged by random
// mutations (bit flips, inserted, deleted or replaced bytes, truncation, random junk), fed to one
// long-lived parser, then followed by two intact frames X and Y. It checks that nothing crashes
// (ASan in the host-asan preset), that everything delivered is well formed, and counts how often
// X (the first intact frame after the damage) and Y were delivered: "resync within one frame"
// means Y always is.
#pragma once

#include <cstdint>

namespace bluefoot::upper {

struct FuzzReport {
  uint64_t inputs = 0;
  uint64_t bytes = 0;
  uint64_t x_delivered = 0;    ///< first intact frame after the damaged one
  uint64_t y_delivered = 0;    ///< second intact frame
  uint64_t malformed = 0;      ///< deliveries that broke an invariant (must stay 0)
  uint64_t parser_errors = 0;  ///< rejections the parser (and driver) counted
  uint64_t scans = 0;          ///< scans the driver delivered (driver path only)
};

FuzzReport fuzz_scip(uint64_t seed, uint64_t inputs);
FuzzReport fuzz_xv11(uint64_t seed, uint64_t inputs);
/// The XV-11 driver path: the same damaged packets through Xv11Driver over an in-memory port in
/// virtual time (reads of 1..64 bytes, late reads, now and then a hang-up or a 0.7 s silence);
/// every delivered scan is checked (speed in range, finite times, ranges only where flagged).
FuzzReport fuzz_xv11_driver(uint64_t seed, uint64_t inputs);

}  // namespace bluefoot::upper
