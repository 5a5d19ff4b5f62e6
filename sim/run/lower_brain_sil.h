// The lower brain application in SIL (docs/lower_brain.md, docs/simulator.md): a simulated TM4C
// board running LowerBrainApp, wired to the robot (feet, battery nets, leg power) and to the 16
// emulated AX-12A servos (only its AX-12 bytes move the joints), the simulated ground station on
// the XBee link and the motion brain's RM48 board on the 223.4 kbaud link (Table 2), with the
// scenario's `faults:` on each line. Part of the `type: firmware` rig (sim/firmware/).
#pragma once

#include <memory>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bluefoot/apps/lower_brain/lower_brain_app.h"
#include "bluefoot/apps/motion_brain/motion_brain_app.h"
#include "link/table2_links.h"
#include "run/ground_station.h"
#include "run/servo_wire_monitor.h"
#include "run/simulation.h"
#include "support/rng.h"

namespace bluefoot::sim {

/// What one receiver counted on one link (for `sim --json` "links").
struct LinkReport {
  std::string name;     ///< kFaultLinkNames entry
  int64_t bytes = 0;    ///< bytes the receiver got
  int64_t packets = 0;  ///< packets it accepted
  int64_t crc_errors = 0;
  int64_t drops = 0;           ///< packets known missing (EXI sequence gaps; servo bus: no reply)
  int64_t sent = 0;            ///< packets the sender sent (0 where not known)
  int64_t device_packets = 0;  ///< servo bus only: instruction packets the servos accepted
  int64_t device_crc_errors = 0;  ///< servo bus only: the servos' bad checksums
};

class LowerBrainSil {
 public:
  /// When the simulated ground station first commands online (the explicit enable): its second
  /// packet, after one standby packet at 0 s.
  static constexpr double kEnableAt_s = 0.1;

  /// Adds the processors "ground_station" and "tm4c" to `sim`'s harness and wires them: the TM4C
  /// to the robot, the servos and `rm48` (the motion brain's board; before its application is
  /// built, which takes its UARTs from the board).
  LowerBrainSil(Simulation& sim, SimProcessor& rm48);
  /// The motion brain application on `rm48`, whose receiver counts the tm4c_rm48 link.
  void attach_rm48(const apps::MotionBrainApp& app) { rm48_app_ = &app; }

  const apps::LowerBrainApp& app() const { return *app_; }
  const GroundStation& ground_station() const { return *gs_; }
  GroundStation& ground_station() { return *gs_; }
  const ServoWireMonitor& wire() const { return *monitor_; }
  ServoBusEndpoint& servo_bus() { return *servo_bus_; }
  /// Full bus cycles per second counted on the wire.
  double servo_cycle_hz() const { return monitor_->cycle_hz(); }
  std::vector<LinkReport> links() const;
  /// The `sim --json` fields: servo_cycle_hz, safety_events [{time_s, cause, action}], links
  /// {name: {bytes, packets, crc_errors, drops, sent}}.
  nlohmann::ordered_json report() const;
  /// The same fields for a run without the lower brain (null, [], {}).
  static nlohmann::ordered_json empty_report();
  /// Replies the scenario's servo faults suppressed (silent windows) and damaged (corrupt_rate).
  int64_t replies_silenced() const { return silenced_; }
  int64_t replies_corrupted() const { return corrupted_; }

 private:
  void connect(const char* channel, const char* from, hal::UartId from_uart, const char* to,
               hal::UartId to_uart, const Table2Link& link, const char* fault_name);
  LineConfig line(const char* channel, uint32_t baud, int64_t latency_ns,
                  const char* fault_name) const;
  int64_t line_bytes(const char* channel) const;

  Simulation& sim_;
  SimProcessor* tm4c_ = nullptr;
  std::unique_ptr<apps::LowerBrainApp> app_;
  const apps::MotionBrainApp* rm48_app_ = nullptr;
  std::unique_ptr<GroundStation> gs_;
  std::unique_ptr<ServoWireMonitor> monitor_;
  ServoBusEndpoint* servo_bus_ = nullptr;
  Rng fault_rng_;
  int64_t silenced_ = 0, corrupted_ = 0;
};

}  // namespace bluefoot::sim
