// The software-in-the-loop harness: simulated processors (each a HostBoard and an application
// step) at their own rates inside the simulator's fixed step, wired by simulated UARTs over LCM.
//
// One tick at time t: (1) bytes that have arrived by t reach the receiving UARTs; (2) pre-step
// hooks (sensors -> boards); (3) every processor due at t steps once; (4) each line carries the
// bytes that start in [t, t + step); (5) post-step hooks (physics); (6) LCM messages are handled.
// In multi-process mode (sim/harness/lockstep.h) the same tick runs split across processes.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "bluefoot/ports/host/host_board.h"
#include "link/lcm_uart.h"

namespace bluefoot::sim {

struct SimProcessor {
  std::string name;
  int64_t period_us = 1000;      ///< the application's tick, microseconds
  bool local = true;             ///< stepped in this process
  ports::host::HostBoard board;  ///< its drivers
  std::function<void()> step;    ///< one period of the application
  /// Work the chip does on every interrupt between its steps (the lower brain's servo bus); the
  /// servo-bus phase calls it at its sub-step times when the processor is the bus master.
  std::function<void()> poll;
  /// What the simulator reads of the application after each step (multi-process: it crosses in
  /// lcmt_board_io, and `remote_status` holds it where the processor is not local).
  std::function<int32_t()> status;
  int32_t remote_status = 0;
  int64_t steps = 0;  ///< how often it has stepped
};

/// A UART connection between two processors: one channel per direction.
struct UartConnection {
  std::string from, to;
  hal::UartId from_uart, to_uart;
  std::string channel;
  LineConfig config;
};

class SilHarness {
 public:
  explicit SilHarness(lcm::LCM& lcm, int64_t step_us = 1000);

  /// Adds a processor stepping every `period_us` (a multiple of the step). The board lives as long
  /// as the harness; the application is bound afterwards with set_step(). It is local unless
  /// `local` is false or the filter of set_local_filter() says otherwise.
  SimProcessor& add_processor(const std::string& name, int64_t period_us, bool local = true);
  /// Multi-process (lockstep.h): which processors this process steps; the others get a proxy
  /// board and no line ends here. Set before the processors are added.
  void set_local_filter(std::function<bool(const std::string& name)> is_local) {
    is_local_ = std::move(is_local);
  }
  SimProcessor* processor(const std::string& name);
  /// One direction of a UART from `from`'s `from_uart` to `to`'s `to_uart` on LCM `channel`.
  /// Creates the sender where `from` is local and the receiver where `to` is local.
  void connect(const std::string& channel, const std::string& from, hal::UartId from_uart,
               const std::string& to, hal::UartId to_uart, const LineConfig& config);

  /// The two ends connect_device() made on the processor's side.
  struct DeviceLink {
    LcmUartSender* to_device;
    LcmUartReceiver* from_device;
  };
  /// Both directions between `p`'s `uart` and a simulated device (the servos, a LIDAR) that is
  /// not a HAL processor: a sender on `to_device` and a receiver on `from_device` (both nullptr
  /// where `p` is not local). The device's side is named "" in connections().
  DeviceLink connect_device(const std::string& to_device, const std::string& from_device,
                            SimProcessor& p, hal::UartId uart, const LineConfig& config);

  void add_pre_step(std::function<void(int64_t t_us)> hook) { pre_.push_back(std::move(hook)); }
  void add_post_step(std::function<void(int64_t t_us)> hook) { post_.push_back(std::move(hook)); }

  /// Runs one whole tick in this process (memq:// or single-process udpm).
  void step();

  // The pieces of step(), for Simulation::tick() and the lockstep node (multi-process).
  void deliver_bytes();    ///< (1) bytes that have arrived by now reach the receiving UARTs
  void run_pre_hooks();    ///< (2)
  void step_processors();  ///< (3) every local processor due now steps once
  void deliver_and_step_processors();  ///< (1) to (3)
  void pump_lines();
  void run_post_hooks();
  void handle_pending_messages();
  void advance() { now_us_ += step_us_; }

  int64_t now_us() const { return now_us_; }
  const int64_t* now_us_ptr() const { return &now_us_; }
  int64_t step_us() const { return step_us_; }
  lcm::LCM& lcm() { return lcm_; }
  const std::vector<std::unique_ptr<LcmUartSender>>& senders() const { return senders_; }
  const std::vector<std::unique_ptr<LcmUartReceiver>>& receivers() const { return receivers_; }
  const std::vector<std::unique_ptr<SimProcessor>>& processors() const { return processors_; }
  /// Every UART direction added, local or not (the lockstep bridges the ones that cross).
  const std::vector<UartConnection>& connections() const { return connections_; }
  LcmUartSender* sender(const std::string& channel);
  LcmUartReceiver* receiver(const std::string& channel);
  /// Publishes lcmt_link_stats for every local sender.
  void publish_link_stats();

 private:
  lcm::LCM& lcm_;
  int64_t step_us_;
  int64_t now_us_ = 0;
  std::vector<std::unique_ptr<SimProcessor>> processors_;
  std::vector<std::unique_ptr<LcmUartSender>> senders_;
  std::vector<std::unique_ptr<LcmUartReceiver>> receivers_;
  std::vector<UartConnection> connections_;
  std::vector<std::function<void(int64_t)>> pre_, post_;
  std::function<bool(const std::string&)> is_local_;
};

}  // namespace bluefoot::sim
