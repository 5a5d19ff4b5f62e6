// The host port's GPIO: outputs the application writes and the simulator reads (power switches,
// the half-duplex direction pin), inputs the simulator sets (foot contacts, power fault). One
// output can be watched: its changes are stamped with simulation time into a small edge log, so
// the simulator knows when, inside its tick, the AX-12 bus direction changed.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "bluefoot/hal/gpio.h"
#include "bluefoot/ports/host/host_devices.h"

namespace bluefoot::ports::host {

/// A change of the watched output.
struct OutputEdge {
  uint64_t t_ns;  ///< simulation time of the change, ns
  bool value;     ///< the level after the change
};

class HostGpio final : public hal::Gpio {
 public:
  static constexpr size_t kEdgeLogSize = 32;

  // hal::Gpio
  void write(hal::DigitalOut pin, bool value) override;
  bool read(hal::DigitalIn pin) const override;
  bool output_state(hal::DigitalOut pin) const override;

  /// The clock application writes are stamped with (the board's).
  void attach_clock(const HostClock* clock) { clock_ = clock; }
  /// A port driver's write at a known time inside the step (the UART's turn-around), ns.
  void write_at(hal::DigitalOut pin, bool value, uint64_t t_ns);

  // Simulator side.
  /// Sets an input as the application will read it (already in logical sense: true = contact).
  void set_input(hal::DigitalIn pin, bool value);
  /// How many times the application changed `pin` (edges written).
  uint32_t toggles(hal::DigitalOut pin) const;
  /// Logs the changes of `pin` from now on (one watched output per board).
  void watch(hal::DigitalOut pin);
  /// Takes the oldest logged change; false if none. Changes at the same instant are merged.
  bool pop_edge(OutputEdge& e);
  /// Changes lost because the log was full (the oldest is overwritten; counted, never silent).
  uint32_t edges_lost() const { return edges_lost_; }

 private:
  static constexpr int kOut = static_cast<int>(hal::DigitalOut::kCount);
  static constexpr int kIn = static_cast<int>(hal::DigitalIn::kCount);
  void log_edge(uint64_t t_ns, bool value);

  std::array<bool, kOut> out_{};
  std::array<uint32_t, kOut> toggles_{};
  std::array<bool, kIn> in_{};
  const HostClock* clock_ = nullptr;
  int watched_ = -1;
  std::array<OutputEdge, kEdgeLogSize> edges_{};
  size_t edge_head_ = 0;
  size_t edge_count_ = 0;
  uint32_t edges_lost_ = 0;
};

}  // namespace bluefoot::ports::host
