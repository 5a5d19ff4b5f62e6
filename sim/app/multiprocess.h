// bluefoot_sim --multiprocess: the clock master starts its lockstep nodes (this program again,
// one per remote processor) and merges their summaries into its own (sim/run/lockstep_sim.h).
#pragma once

#include <sys/types.h>
#include <functional>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>
#include <nlohmann/json.hpp>

#include "run/lockstep_sim.h"
#include "run/simulation.h"

namespace bluefoot::sim {

/// The processors that run as nodes in a multi-process run: the lower brain and the motion
/// brain (the ground station stays with the world, as a simulated device would).
inline const std::vector<std::string>& multiprocess_nodes() {
  static const std::vector<std::string> nodes{"tm4c", "rm48"};
  return nodes;
}

/// Exit status of a run that lost its lockstep (a node did not answer, ended or disagreed).
inline constexpr int kExitLockstep = 6;

/// The summary of a run (`sim --json`) as the program prints it.
using Summarize = std::function<nlohmann::ordered_json(const RunSummary&)>;

/// Which processors this process runs: only `node_name` on a node (stepped over `node_lcm`, no log
/// or progress of its own); on a master every processor not in `nodes`; in one process, all.
void assign_lockstep_role(RunOptions& opt, const std::string& node_name, bool multiprocess,
                          const std::vector<std::string>& nodes, lcm::LCM* node_lcm);

/// The clock master's run of `sim` (built with the nodes' processors not local): starts the nodes
/// with `node_args`, runs, stops them and merges their summaries into `j`. Returns 0 or
/// kExitLockstep (a message on stderr); throws what Simulation::run() throws (the nodes are
/// stopped first). `setup` (if given) sees the master before the nodes start (its side
/// channels: LockstepSimMaster::expect()).
int run_multiprocess_master(Simulation& sim, lcm::LCM& net, const std::vector<std::string>& nodes,
                            const std::vector<std::string>& node_args, const Summarize& summarize,
                            RunSummary& r, nlohmann::ordered_json& j,
                            const std::function<void(LockstepSimMaster&)>& setup = nullptr);
/// A node: steps processor `name` of `sim` to the master's clock, then reports its summary before
/// and after (nothing on stdout: the summary is the master's). Returns 0 or kExitLockstep.
int run_multiprocess_node(Simulation& sim, lcm::LCM& net, const std::string& name,
                          const Summarize& summarize, const NodeSideChannels& side = {});

/// Starts `exe` with `args` plus `--lockstep-node NAME` for each node; their stdout goes to
/// /dev/null (the summary is the master's), their stderr is ours. Returns the pids (empty and a
/// message on stderr if one cannot be started; the ones started are then killed).
std::vector<pid_t> spawn_nodes(const std::string& exe, const std::vector<std::string>& args,
                               const std::vector<std::string>& nodes);
/// True once one of `pids` has exited (it is reaped; its status goes to stderr).
bool a_node_exited(std::vector<pid_t>& pids);
/// Waits up to `timeout_ms` for the nodes to exit, then kills what is left.
void reap_nodes(std::vector<pid_t>& pids, int timeout_ms);

}  // namespace bluefoot::sim
