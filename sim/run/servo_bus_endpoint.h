// The servos' end of the simulated AX-12 bus: takes the bus master's bytes from LCM (with their
// arrival times) into the Ax12Bus model and sends its status packets back on the line, each
// starting one return delay after its request (or when the line is free), with the line's faults.
// The wire is half duplex (link/half_duplex.h): the TM4C's direction pin, whose time-stamped
// changes it takes from the board every tick, decides which of its bytes reach the servos and
// which replies reach its receiver.
#pragma once

#include <deque>
#include <functional>
#include <string>
#include <vector>

#include <bluefoot/lcmt_link_stats.hpp>
#include <bluefoot/lcmt_uart_bytes.hpp>
#include <lcm/lcm-cpp.hpp>

#include "bluefoot/ports/host/host_gpio.h"
#include "link/half_duplex.h"
#include "link/lcm_uart.h"
#include "link/uart_line.h"
#include "world/ax12_bus.h"

namespace bluefoot::sim {

class ServoBusEndpoint {
 public:
  /// `master_gpio` is the bus master's GPIO: its kServoBusTxEnable is the direction pin, watched
  /// from now on (HostGpio::watch). It must outlive the endpoint.
  ServoBusEndpoint(lcm::LCM& lcm, std::string from_master, std::string to_master,
                   const LineConfig& config, const ServoModel& servo,
                   ports::host::HostGpio& master_gpio);
  ~ServoBusEndpoint();
  ServoBusEndpoint(const ServoBusEndpoint&) = delete;
  ServoBusEndpoint& operator=(const ServoBusEndpoint&) = delete;

  /// Call once per tick at `now_ns`, after the master has stepped and the lines were pumped: takes
  /// the direction pin's changes (the pin then holds until the master's next step, at `until_ns`
  /// or later, or until its UART's turn-around in a later tick), hands the master's bytes that
  /// have ended by `until_ns` to the servos as the wire lets them through, and sends every status
  /// packet released before `until_ns` (one lcmt_uart_bytes message).
  void pump(int64_t now_ns, int64_t until_ns);
  /// The gate of the master's receiver (LcmUartReceiver::set_gate): true if the servo byte
  /// reaches its RX through the direction pin.
  bool reaches_master(const LineByte& b);

  /// Fault injection (scenario `faults.servos`): called with the servo id, the status packet's
  /// bytes and its release time before it goes on the line; false drops it (the servo is
  /// silent), and the bytes may be changed (a corrupted reply).
  using ReplyFilter = std::function<bool(uint8_t id, std::vector<uint8_t>& bytes, int64_t t_ns)>;
  void set_reply_filter(ReplyFilter f) { filter_ = std::move(f); }

  Ax12Bus& bus() { return bus_; }
  const UartLine& line() const { return line_; }
  const HalfDuplexWire& wire() const { return wire_; }
  /// lcmt_link_stats of the servos -> master direction (the harness publishes the other one).
  bluefoot::lcmt_link_stats stats(int64_t utime, int64_t rx_overruns) const;
  /// Status-byte messages published so far (lets the sub-step loop skip empty LCM polls).
  int64_t published() const { return seq_; }

 private:
  void on_bytes(const lcm::ReceiveBuffer*, const std::string&, const bluefoot::lcmt_uart_bytes* m);
  void release_responses(int64_t before_ns);
  int64_t start_of(const LineByte& b) const;

  lcm::LCM& lcm_;
  std::string to_master_;
  lcm::Subscription* sub_ = nullptr;
  ports::host::HostGpio& master_gpio_;
  Ax12Bus bus_;
  UartLine line_;
  HalfDuplexWire wire_;
  std::deque<LineByte> from_master_;  ///< on the wire, fate not decided yet
  std::vector<LineByte> batch_;
  int64_t seq_ = 0;
  ReplyFilter filter_;
};

}  // namespace bluefoot::sim
