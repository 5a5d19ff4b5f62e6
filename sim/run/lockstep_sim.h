// The robot world in several processes (docs/simulator.md, "Multi-process"): the simulator
// process (world, sensors, the emulated servos, the simulated ground station, metrics, log) is
// the clock master; each lockstep node runs one processor's application. Every process builds the
// same Simulation and controller set-up from the same scenario (so every line has the same
// configuration, seed and faults), with only its own processors local (RunOptions::
// processor_is_local): the master keeps proxy boards for the others, a node's world never steps.
//
// The master (LockstepSimMaster, a Simulation's RemoteProcessors) keeps its own memq:// bus and
// bridges the lines that cross to the udpm:// network: bytes its senders publish go out, bytes
// the nodes publish come in (also those between two nodes, for the log). The servos' replies
// cross through the half-duplex gate (ServoBusEndpoint::reaches_master) at each point where the
// in-process receiver would apply it, so only what the bus master's RX would take crosses. Board
// signals cross as lcmt_board_io (harness/board_io.h), the servo bus's sub-steps as addressed
// sub-step clocks (harness/lockstep.h).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>
#include <nlohmann/json.hpp>

#include "harness/lockstep.h"
#include "run/simulation.h"

namespace bluefoot::sim {

/// What a node sent after the stop (lcmt_node_report).
struct NodeReport {
  bool received = false;
  bool ok = false;
  std::string baseline_json, final_json;
};

class LockstepSimMaster final : public RemoteProcessors {
 public:
  /// `sim` was built with the processors named in `nodes` not local (one node per processor,
  /// named as it). Installs itself with sim.set_remote().
  LockstepSimMaster(Simulation& sim, lcm::LCM& net, std::vector<std::string> nodes);
  ~LockstepSimMaster() override;
  /// Polled in every wait: true gives up (a node's process exited).
  void set_abort(std::function<bool()> abort) { clock_.set_abort(std::move(abort)); }
  /// Waits for every node's hello. False (message on stderr) after the timeout.
  bool connect();
  void step(int64_t t_us) override;
  void pump_lines(int64_t t_us) override;
  void exchange_servo_bus(int64_t t_us) override;
  void publish_link_stats(int64_t t_us) override;
  int64_t rx_overruns(const std::string& channel) override;
  /// Side channels (messages on `net` that are not the harness's UART lines, e.g. the ODROID's
  /// URG line and camera in upper_brain/sil): this process published `count` on `channel` so
  /// far. The next clock carries it; a node that listens waits for them before its step.
  void note_published(const std::string& channel, int64_t count) {
    clock_.note_published(channel, count);
  }
  /// A side channel a node publishes on `net` for this process: every step and sub-step waits
  /// until `received()` is as many as the node said it had published.
  void expect(const std::string& channel, std::function<int64_t()> received);
  /// Publishes the stop clock and waits for the nodes' reports (at most the protocol timeout).
  std::map<std::string, NodeReport> finish();
  /// Publishes the stop clock only (the run failed: no report is waited for).
  void stop_nodes();

 private:
  struct Bridge;
  void fail(const std::string& what);
  void take_outputs();
  bool caught_up();
  void flush_lines();
  void flush_bus();

  Simulation& sim_;
  lcm::LCM& net_;
  std::vector<std::string> nodes_;
  LockstepClock clock_;
  std::unique_ptr<Bridge> bridge_;
  std::vector<std::pair<std::string, std::function<int64_t()>>> expected_;  ///< expect()
  std::string bus_node_;  ///< the node of the servo bus master ("" if it is local)
  bool stopped_ = false;
};

/// A node's side channels (LockstepSimMaster::expect(), note_published()): what it publishes
/// and what it listens to on `net` besides its lines, with the message counts so far.
struct NodeSideChannels {
  std::function<std::vector<std::pair<std::string, int64_t>>()> published, received;
};

/// Runs processor `name` of `sim` (built with only it local and RunOptions::node_lcm set) as a
/// lockstep node until the master's stop. `stop` (polled while waiting) ends it early (false).
bool run_lockstep_sim_node(Simulation& sim, const std::string& name,
                           const std::function<bool()>& stop, const NodeSideChannels& side = {});
/// A node's report after the stop.
void publish_node_report(lcm::LCM& net, const std::string& name, bool ok, int64_t utime,
                         const std::string& baseline_json, const std::string& final_json);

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
