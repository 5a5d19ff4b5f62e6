// bluefoot_sim --multiprocess: the clock master starts its lockstep nodes (this program again,
// one per remote processor) and merges their summaries into its own (sim/run/lockstep_sim.h).
#pragma once

#include <sys/types.h>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace bluefoot::sim {

/// The processors that run as nodes in a multi-process run: the lower brain and the motion
/// brain (the ground station stays with the world, as a simulated device would).
inline const std::vector<std::string>& multiprocess_nodes() {
  static const std::vector<std::string> nodes{"tm4c", "rm48"};
  return nodes;
}

/// Starts `exe` with `args` plus `--lockstep-node NAME` for each node; their stdout goes to
/// /dev/null (the summary is the master's), their stderr is ours. Returns the pids (empty and a
/// message on stderr if one cannot be started; the ones started are then killed).
std::vector<pid_t> spawn_nodes(const std::string& exe, const std::vector<std::string>& args,
                               const std::vector<std::string>& nodes);
/// True once one of `pids` has exited (it is reaped; its status goes to stderr).
bool a_node_exited(std::vector<pid_t>& pids);
/// Waits up to `timeout_ms` for the nodes to exit, then kills what is left.
void reap_nodes(std::vector<pid_t>& pids, int timeout_ms);

/// The master's summary with every field a node's processors computed: a field is the node's
/// where the node's summary changed it from before its first step (only its processors ran
/// there: the world, the servos and the ground station never step on a node). A field changed on
/// both sides cannot be one process's: its JSON pointer goes to `conflicts`.
nlohmann::ordered_json merge_node_summary(const nlohmann::ordered_json& master_final,
                                          const nlohmann::ordered_json& master_baseline,
                                          const nlohmann::ordered_json& node_baseline,
                                          const nlohmann::ordered_json& node_final,
                                          std::vector<std::string>& conflicts);

}  // namespace bluefoot::sim
