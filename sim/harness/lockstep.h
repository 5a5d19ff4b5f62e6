// Multi-process SIL: the simulator (clock master) and each processor node run as separate
// processes over LCM UDP multicast (ttl=0) and stay in lockstep. Each step the master publishes
// lcmt_sim_clock (SIM_CLOCK) with, per UART channel, how many messages its sender had published
// so far, and the board inputs of the processors the nodes step (lcmt_board_io, board_io.h); a
// node waits until it has received that many on each channel it listens to, runs the same tick
// as in process for its local processors, publishes its line traffic and answers lcmt_sim_ack
// (SIM_ACK) with its boards' outputs. Inside a step the master may run sub-steps (the servo bus,
// sim/run/servo_bus_substeps.h): a clock with the same tick, `sub_us` set and one target node,
// which answers in the same way. So a node sees exactly the bytes and signals an in-process run
// would, at the same simulated times, and the runs agree bit for bit.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <bluefoot/lcmt_board_io.hpp>
#include <bluefoot/lcmt_sim_ack.hpp>
#include <bluefoot/lcmt_sim_clock.hpp>
#include <lcm/lcm-cpp.hpp>

#include "harness/sil_harness.h"

namespace bluefoot::sim {

inline constexpr const char* kClockChannel = "SIM_CLOCK";
inline constexpr const char* kAckChannel = "SIM_ACK";
/// Timeout of every wait of the protocol (a node or the master that does not answer), ms.
inline constexpr int kLockstepTimeout_ms = 10000;

/// True if `url` is safe for a test: memq://, or udpm:// with ttl=0 (the default TTL of LCM is 0,
/// but it must be stated).
bool lcm_url_is_local(const std::string& url);

/// The clock master's side. One object per run; the nodes are named at construction.
class LockstepClock {
 public:
  LockstepClock(lcm::LCM& net, std::vector<std::string> nodes, int64_t step_us,
                int timeout_ms = kLockstepTimeout_ms);
  ~LockstepClock();
  LockstepClock(const LockstepClock&) = delete;
  LockstepClock& operator=(const LockstepClock&) = delete;

  /// Polled in every wait: true gives up at once (a node's process has exited).
  void set_abort(std::function<bool()> abort) { abort_ = std::move(abort); }
  /// Waits for every node's hello. False (message on stderr) after the timeout.
  bool connect();
  /// Step `tick`: the clock with the counts and `boards`, then every node's answer.
  bool step(int64_t tick, const std::vector<bluefoot::lcmt_board_io>& boards);
  /// Sub-step at `sub_us` inside step `tick`, answered by `node` alone.
  bool substep(int64_t tick, int64_t sub_us, const std::string& node);
  /// The stop clock (nodes end their loop).
  void stop(int64_t tick);
  /// Handles `net` until `done()` (or the timeout, or the abort): false then.
  bool wait(const std::function<bool()>& done, const char* what);

  /// The board outputs of the last step or sub-step's answers.
  const std::vector<bluefoot::lcmt_board_io>& outputs() const { return outputs_; }
  /// Messages published so far per channel, by the nodes (from their answers) and by this
  /// process (note_published()).
  const std::map<std::string, int64_t>& published() const { return published_; }
  /// The newest line statistics the nodes sent (lcmt_sim_ack at run-status times), per channel.
  const std::map<std::string, bluefoot::lcmt_link_stats>& link_stats() const { return link_stats_; }
  /// The newest receive overruns the nodes sent, per channel.
  const std::map<std::string, int64_t>& rx_overruns() const { return rx_overruns_; }
  /// This process published `count` messages on `channel` of `net` so far.
  void note_published(const std::string& channel, int64_t count);
  lcm::LCM& net() { return net_; }

 private:
  void on_ack(const lcm::ReceiveBuffer*, const std::string&, const bluefoot::lcmt_sim_ack* a);
  void publish_clock(int64_t tick, int64_t sub_us, const std::string& target, bool stop,
                     const std::vector<bluefoot::lcmt_board_io>& boards);
  bool answered(const std::string& node, int64_t tick, int64_t sub_us) const;

  lcm::LCM& net_;
  int64_t step_us_;
  int timeout_ms_;
  std::function<bool()> abort_;
  lcm::Subscription* sub_ = nullptr;
  std::map<std::string, std::pair<int64_t, int64_t>> acked_;  ///< node -> (tick, sub_us)
  std::map<std::string, int64_t> published_;
  std::vector<bluefoot::lcmt_board_io> outputs_;
  std::map<std::string, bluefoot::lcmt_link_stats> link_stats_;
  std::map<std::string, int64_t> rx_overruns_;
};

/// A node's side: what it does for each step and sub-step of the clock.
struct LockstepNodeHooks {
  /// The step of `clock` (the bytes it listens to have arrived); returns its boards' outputs.
  std::function<std::vector<bluefoot::lcmt_board_io>(const bluefoot::lcmt_sim_clock&)> step;
  /// A sub-step addressed to this node.
  std::function<std::vector<bluefoot::lcmt_board_io>(const bluefoot::lcmt_sim_clock&)> substep;
  /// Channels this node publishes on besides its lines, with their message counts so far.
  std::function<std::vector<std::pair<std::string, int64_t>>()> more_published;
  /// Channels this node listens to besides its lines, with the messages arrived so far: a step
  /// waits for as many as the clock says were published, as it does for its lines.
  std::function<std::vector<std::pair<std::string, int64_t>>()> more_received;
  /// True where the answer carries the lines' statistics (utime: the step's end).
  std::function<bool(const bluefoot::lcmt_sim_clock&)> with_line_stats;
};

/// Runs node `name` over `harness`'s lines until the master says stop. Returns false on a timeout
/// or a protocol error; `stop` (polled while waiting) ends it early, also false.
bool run_lockstep_node(SilHarness& harness, const std::string& name, const LockstepNodeHooks& hooks,
                       const std::function<bool()>& stop = nullptr,
                       int timeout_ms = kLockstepTimeout_ms);

/// The HAL demo's node: each step runs SilHarness's tick for the local processors (the board
/// signals are the demo's own hooks, not carried).
bool run_lockstep_node(SilHarness& harness, const std::string& name,
                       int timeout_ms = kLockstepTimeout_ms);

/// The HAL demo's clock: `ticks` steps of `step_us` with the nodes named in `nodes`, nothing
/// simulated here. Returns false (with a message on stderr) if a node does not answer.
bool run_clock_master(lcm::LCM& lcm, const std::vector<std::string>& nodes, int64_t ticks,
                      int64_t step_us, int timeout_ms = kLockstepTimeout_ms);

}  // namespace bluefoot::sim
