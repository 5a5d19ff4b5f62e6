// The servos' end of the simulated AX-12 bus: takes the bus master's bytes from LCM (with their
// arrival times) into the Ax12Bus model and sends its status packets back on the line, each
// starting one return delay after its request (or when the line is free), with the line's faults.
#pragma once

#include <string>
#include <vector>

#include <bluefoot/lcmt_uart_bytes.hpp>
#include <lcm/lcm-cpp.hpp>

#include "link/uart_line.h"
#include "world/ax12_bus.h"

namespace bluefoot::sim {

class ServoBusEndpoint {
 public:
  ServoBusEndpoint(lcm::LCM& lcm, std::string from_master, std::string to_master,
                   const LineConfig& config, const ServoModel& servo);
  ~ServoBusEndpoint();
  ServoBusEndpoint(const ServoBusEndpoint&) = delete;
  ServoBusEndpoint& operator=(const ServoBusEndpoint&) = delete;

  /// Sends every status packet released before `until_ns` (one lcmt_uart_bytes message).
  void pump(int64_t until_ns);
  Ax12Bus& bus() { return bus_; }
  const UartLine& line() const { return line_; }

 private:
  void on_bytes(const lcm::ReceiveBuffer*, const std::string&, const bluefoot::lcmt_uart_bytes* m);

  lcm::LCM& lcm_;
  std::string to_master_;
  lcm::Subscription* sub_ = nullptr;
  Ax12Bus bus_;
  UartLine line_;
  std::vector<LineByte> batch_;
  int64_t seq_ = 0;
};

}  // namespace bluefoot::sim
