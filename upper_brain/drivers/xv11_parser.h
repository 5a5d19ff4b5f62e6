// The Neato XV-11 / Piccolo PLDS stream as a byte-in state machine: 22-byte packets (start 0xFA,
// index 0xA0..0xF9, speed, 4 readings, checksum), assembled into turns of 360 readings. A packet
// with a bad checksum or index is dropped, counted, and the parser looks for the next 0xFA among
// the bytes it already holds (so a false start inside garbage never costs the packet after it).
// Invalid readings (d1 bit 7) and weak ones (bit 6) are flagged; a packet whose speed is outside
// the range in which the sensor's ranges are valid (180-349 rpm) has all its readings marked
// invalid and is counted. Readings of packets that never arrived stay "missing" (range 0).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace bluefoot::upper {

struct Xv11Config {
  double min_rpm = 180.0;  ///< below: ranges not valid (docs/upper_brain.md, "XV-11")
  double max_rpm = 349.0;  ///< above: the 115 200 baud line cannot carry a turn per revolution
};

enum class Xv11Flag : uint8_t {
  kValid = 0,
  kMissing,     ///< its packet never arrived this turn
  kInvalid,     ///< the sensor flagged it (d1 bit 7)
  kWeak,        ///< strength warning (d1 bit 6): kept out of mapping
  kSpeedRange,  ///< the head turned outside min_rpm..max_rpm
};

struct Xv11Turn {
  std::array<uint16_t, 360> distance_mm{};  ///< 0 unless kValid or kWeak
  std::array<uint16_t, 360> strength{};
  std::array<Xv11Flag, 360> flag{};
  double rpm = 0.0;  ///< mean speed of the packets of this turn
  int packets = 0;   ///< packets received this turn (90 when none was lost)
};

struct Xv11Counters {
  uint64_t bytes = 0;
  uint64_t packets = 0;
  uint64_t bad_checksum = 0;
  uint64_t bad_index = 0;
  uint64_t discarded_bytes = 0;
  uint64_t speed_out_of_range = 0;  ///< packets
  uint64_t turns = 0;
};

class Xv11Parser {
 public:
  explicit Xv11Parser(const Xv11Config& config = Xv11Config{});
  /// Consumes one byte; true when it completed a turn (turn() is then valid until the next push).
  bool push(uint8_t byte);
  const Xv11Turn& turn() const { return done_; }
  const Xv11Counters& counters() const { return counters_; }
  void reset();
  static uint16_t checksum(const uint8_t* first20);
  /// Index (0..89) and speed (rpm) of the last packet accepted; -1 and 0 before the first. The
  /// driver reads them after each accepted packet to time the readings (xv11_driver.h).
  int last_index() const { return last_index_; }
  double last_rpm() const { return last_rpm_; }

 private:
  bool packet_complete();
  bool take_packet(const uint8_t* p);
  void clear_turn(Xv11Turn* t);

  Xv11Config config_;
  std::array<uint8_t, 22> buf_{};
  size_t len_ = 0;
  int last_index_ = -1;
  double last_rpm_ = 0.0;
  double rpm_sum_ = 0.0;
  Xv11Turn current_;
  Xv11Turn done_;
  Xv11Counters counters_;
};

}  // namespace bluefoot::upper
