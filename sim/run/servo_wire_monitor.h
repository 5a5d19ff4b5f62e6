// Counts full AX-12 bus cycles from the bytes the bus master put on the wire (LCM channel
// UART_TM4C_TO_SERVOS): a full cycle is a SYNC_WRITE of goal positions to every servo followed
// by a READ of Present Position of every servo before the next SYNC_WRITE (thesis 2.3.1). This is
// how `sim --json` reports `servo_cycle_hz`: from the wire, not from the master's own counters.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <bluefoot/lcmt_uart_bytes.hpp>
#include <lcm/lcm-cpp.hpp>

namespace bluefoot::sim {

class ServoWireMonitor {
 public:
  ServoWireMonitor(lcm::LCM& lcm, const std::string& channel, int servo_count = 16,
                   uint8_t first_id = 1);
  ~ServoWireMonitor();
  ServoWireMonitor(const ServoWireMonitor&) = delete;
  ServoWireMonitor& operator=(const ServoWireMonitor&) = delete;

  /// Full cycles per second between the first and the last completed cycle (0 if fewer than 2).
  double cycle_hz() const;
  int64_t full_cycles() const { return full_cycles_; }
  int64_t sync_writes() const { return sync_writes_; }
  int64_t packets() const { return packets_; }
  int64_t bad_packets() const { return bad_; }

 private:
  void on_bytes(const lcm::ReceiveBuffer*, const std::string&, const bluefoot::lcmt_uart_bytes* m);
  void on_byte(uint8_t b, int64_t t_ns);
  void on_packet(const uint8_t* p, size_t n, int64_t t_ns);

  lcm::LCM& lcm_;
  lcm::Subscription* sub_ = nullptr;
  int servo_count_;
  uint8_t first_id_;
  std::vector<uint8_t> buf_;
  uint32_t read_mask_ = 0;  ///< servos read since the last SYNC_WRITE
  bool in_cycle_ = false;
  int64_t full_cycles_ = 0, sync_writes_ = 0, packets_ = 0, bad_ = 0;
  int64_t first_end_ns_ = -1, last_end_ns_ = -1;
};

}  // namespace bluefoot::sim
