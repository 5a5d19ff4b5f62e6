// The 16 Dynamixel AX-12A servos on their half-duplex bus, as the TM4C's servo UART sees them
// (docs/hardware_facts.md 1, ROBOTIS Protocol 1.0): packet parsing with checksum and resync, the
// control table (EEPROM defaults, goal position, torque enable, present
// position/speed/load/voltage), PING, READ, WRITE, REG_WRITE/ACTION, SYNC_WRITE, and status packets
// released one return delay time (register 5, 2 us per unit) after the request's last byte. Plain
// model, no LCM, no world.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "bluefoot/robot_model/robot_model.h"

namespace bluefoot::sim {

struct Ax12Counters {
  int64_t packets = 0;          ///< instruction packets with a correct checksum
  int64_t bad_checksum = 0;     ///< dropped: checksum wrong
  int64_t discarded_bytes = 0;  ///< bytes outside any packet (hunting for 0xFF 0xFF)
  int64_t instruction_errors =
      0;                  ///< answered with the Instruction error bit (unknown / bad range)
  int64_t responses = 0;  ///< status packets sent
  int64_t goals = 0;      ///< goal positions written
};

class Ax12Bus {
 public:
  static constexpr int kTableSize = 50;
  static constexpr uint8_t kBroadcastId = 0xFE;

  /// Servos with ids first_id .. first_id + count - 1; servo k (0-based) is joint k.
  Ax12Bus(const ServoModel& servo, int count = kJointCount, uint8_t first_id = 1);

  /// One byte from the bus master, its stop bit at `arrival_ns`.
  void receive(uint8_t b, int64_t arrival_ns);

  struct Response {
    int64_t release_ns;  ///< when the servo starts sending (request end + return delay)
    std::vector<uint8_t> bytes;
  };
  /// Status packets waiting to go out, oldest first.
  std::deque<Response>& responses() { return responses_; }

  /// Present values of servo k from the simulated joint (quantised into the control table).
  void set_present(int k, double q_rad, double qd_radps, double tau_Nm, double supply_volts);
  /// True (once) if servo k got a new goal position since the last call; `q_rad` is its angle.
  bool take_goal(int k, double& q_rad);
  /// Torque Enable (register 24) of servo k.
  bool torque_enabled(int k) const;
  uint8_t reg(int k, int addr) const {
    return table_[static_cast<size_t>(k)][static_cast<size_t>(addr)];
  }
  const Ax12Counters& counters() const { return counters_; }

  /// Checksum of Protocol 1.0: ~(sum of ID, LEN and the bytes after LEN but the last) & 0xFF.
  static uint8_t checksum(const uint8_t* from_id, size_t n_without_chk);

 private:
  int servo_of(uint8_t id) const;
  void execute(int64_t end_ns);
  void write(int k, int addr, const uint8_t* data, int n);
  void respond(int k, uint8_t error, const uint8_t* params, int n, int64_t end_ns);

  const ServoModel& servo_;
  int count_;
  uint8_t first_id_;
  std::vector<std::array<uint8_t, kTableSize>> table_;
  std::vector<bool> goal_dirty_;
  std::vector<std::vector<uint8_t>> registered_;  // REG_WRITE data (addr, bytes) per servo
  std::deque<Response> responses_;
  Ax12Counters counters_;
  // Parser.
  std::vector<uint8_t> pkt_;  // from ID on
  int ff_seen_ = 0;
  int64_t last_byte_ns_ = 0;
};

}  // namespace bluefoot::sim
