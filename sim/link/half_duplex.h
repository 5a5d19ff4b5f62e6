// The TM4C's half-duplex AX-12 bus (thesis 2.3.1, docs/hardware_facts.md 1): one wire, driven
// either by the TM4C's UART TX through a tristate buffer or by a servo, chosen by the direction pin
// (GPIO kServoBusTxEnable, true = transmit). The same pin disables the buffer from the bus to the
// TM4C's RX (the "two-state" buffer of 2.3.1, as ROBOTIS's 74LS241 reference circuit), so while it
// transmits the TM4C's receiver sees an idle line: no echo, nothing.
//
// Pure timing logic, no LCM: the direction pin as a time line, and what each byte on the wire
// becomes at the other end. Times are simulation ns; a byte occupies [start, start + byte time).
#pragma once

#include <cstdint>
#include <deque>

namespace bluefoot::sim {

/// Bytes the direction pin or a collision took away, per direction (cumulative).
struct HalfDuplexCounters {
  int64_t blocked = 0;     ///< not driven (TM4C -> servos) or receiver disabled (servos -> TM4C)
  int64_t truncated = 0;   ///< TM4C byte cut by the pin mid-frame: its undriven bits read as 1
  int64_t collisions = 0;  ///< lost because the TM4C and a servo drove the wire at once
};

enum class WireFate : uint8_t {
  kDelivered,  ///< arrives intact
  kTruncated,  ///< arrives with the bits after the turn-around read as idle (1)
  kBlocked,    ///< never seen by the receiver
  kCollision,  ///< garbled by a second driver: dropped
};

class HalfDuplexWire {
 public:
  /// `byte_time_ns`: one 8N1 frame (10 bits) at the bus rate.
  explicit HalfDuplexWire(double byte_time_ns);

  /// The direction pin from `t_ns` on (true = TM4C transmits). Times must not decrease; a change
  /// at the same time as the previous one replaces it. At power-up the pin is low (receive).
  void set_direction(int64_t t_ns, bool tx);
  /// The pin at `t_ns`.
  bool direction_at(int64_t t_ns) const;

  /// A byte the TM4C's UART shifted out from `start_ns` (known as soon as it leaves the UART,
  /// before its fate is decided): kept for the collision check of servo bytes.
  void note_master_byte(int64_t start_ns);
  /// A byte a servo drives from `start_ns`: kept for the collision check of TM4C bytes.
  void note_device_byte(int64_t start_ns);

  /// What the servos see of the TM4C byte starting at `start_ns` (pin and servo bytes up to its
  /// end must be known). Blocked if the pin is in receive at its start bit; a collision if a
  /// servo byte overlaps it; truncated if the pin leaves transmit before the frame's end: each
  /// data bit is sampled at its centre (UART 16x oversampling) and reads 1 where the bus was
  /// released (idle level of the pull-up). Updates `value` and the counters.
  WireFate master_to_devices(int64_t start_ns, uint8_t& value);
  /// Whether the servo byte starting at `start_ns` reaches the TM4C's RX: only if the pin is in
  /// receive for the whole frame and no TM4C byte it drove overlaps it. Counts the losses.
  WireFate device_to_master(int64_t start_ns);

  /// Forgets pin changes and byte intervals that ended before `t_ns` (keeps the pin's value).
  void forget_before(int64_t t_ns);

  const HalfDuplexCounters& to_devices() const { return to_devices_; }
  const HalfDuplexCounters& to_master() const { return to_master_; }
  double byte_time_ns() const { return byte_time_ns_; }

 private:
  struct Edge {
    int64_t t_ns;
    bool tx;
  };
  /// True if the pin is `tx` over all of [a, b).
  bool holds(int64_t a_ns, int64_t b_ns, bool tx) const;
  static bool overlaps(const std::deque<int64_t>& starts, int64_t a_ns, int64_t b_ns,
                       int64_t len_ns);

  double byte_time_ns_;
  int64_t byte_ns_;
  bool initial_tx_ = false;  ///< the pin before the first kept edge
  std::deque<Edge> edges_;
  std::deque<int64_t> master_starts_;  ///< TM4C bytes driven onto the wire
  std::deque<int64_t> device_starts_;
  HalfDuplexCounters to_devices_;
  HalfDuplexCounters to_master_;
};

}  // namespace bluefoot::sim
