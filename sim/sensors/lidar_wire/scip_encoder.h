// SCIP 2.0 encoding as the Hokuyo URG-04LX writes it (docs/upper_brain.md, "SCIP 2.0"): 6 bits per
// character (value + 0x30), 3 characters per range for MD/GD, 4 for the time stamp, and a checksum
// character after every line: (sum of the line's bytes & 0x3F) + 0x30.
//
// Written independently of the upper brain's decoder (upper_brain/drivers/scip_parser.*) on
// purpose: the driver tests run one against the other, so a shared mistake cannot hide.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace bluefoot::lidar_wire {

/// The checksum character of `line` (without its line feed).
char scip_checksum(const std::string& line);
/// `value` in `chars` SCIP characters, most significant first (value < 64^chars).
std::string scip_encode(uint32_t value, int chars);
/// `line` + checksum character + '\n'.
std::string scip_line_with_sum(const std::string& line);
/// The data block of a scan: `values` 3-character encoded, cut into lines of at most 64
/// characters, each followed by its checksum and '\n'.
std::string scip_data_block(const uint32_t* values, size_t n);

}  // namespace bluefoot::lidar_wire
