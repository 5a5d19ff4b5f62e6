// The scenario's `faults: links:` entry for one line, applied to its LineConfig. Every place that
// makes a Table 2 line calls this with the line's fault name, so no name the scenario accepts
// (scenario/faults.h kLinkNames) is read and then ignored.
#pragma once

#include "link/uart_line.h"
#include "scenario/faults.h"

namespace bluefoot::sim {

/// Copies the bit error rate, drop rate and cut windows of the entry named `fault_name` (if the
/// scenario has one) into `config.faults`; leaves `config` as it is otherwise.
void apply_link_faults(const FaultsConfig& faults, const char* fault_name, LineConfig& config);

}  // namespace bluefoot::sim
