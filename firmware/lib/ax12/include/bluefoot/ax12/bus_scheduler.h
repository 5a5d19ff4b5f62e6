// The non-blocking AX-12A bus master (thesis 2.3.1; docs/lower_brain.md): one full cycle is a
// SYNC_WRITE of every goal position followed by a READ of each servo's present position, one
// servo per cycle reading position, speed, load, voltage and temperature instead (the slow
// rotation). A plain state machine: step() takes the time and the bytes received since the last
// call and returns the bytes to send; it never waits. The UART (not this code) turns the
// half-duplex direction pin around after the last stop bit.
//
// Every reply is checked (parser.h); a bad one (no reply, short, wrong checksum, wrong id, wrong
// length) is counted for its servo, the last good value is kept and marked stale, and
// lost_after_misses failures in a row mark the servo lost. A servo that answers again is
// configured again (Return Delay Time) and no longer lost.
#pragma once

#include <cstddef>
#include <cstdint>

#include "bluefoot/ax12/bus_model.h"
#include "bluefoot/robot_model/robot_model.h"

namespace bluefoot::ax12 {

/// Per-servo reply outcomes (all wrap at 2^32).
struct ServoCounters {
  uint32_t ok;            ///< replies accepted
  uint32_t no_reply;      ///< nothing arrived before the timeout
  uint32_t short_reply;   ///< some bytes, but the packet was not complete by the timeout
  uint32_t bad_checksum;  ///< a complete packet with a wrong checksum
  uint32_t wrong_id;      ///< a correct packet from another id
  uint32_t wrong_length;  ///< LEN not what the request asks for
  uint32_t error_bits;    ///< accepted replies whose error byte was not 0
};

/// What the master knows about one servo.
struct ServoState {
  uint16_t position;      ///< Present Position, 0..1023 (last good value)
  float position_rad;     ///< the same as a joint angle (robot_model/servo_units.h)
  uint16_t speed_raw;     ///< Present Speed register (slow rotation)
  uint16_t load_raw;      ///< Present Load register (slow rotation)
  uint8_t voltage_dV;     ///< Present Voltage, 0.1 V (slow rotation)
  uint8_t temperature_C;  ///< Present Temperature (slow rotation)
  uint8_t last_error;     ///< error byte of the last accepted reply
  uint8_t misses_in_row;  ///< failed replies since the last good one
  bool seen;              ///< answered at least once since power-up
  bool stale;             ///< the last request for it failed (values are older)
  bool lost;              ///< misses_in_row reached lost_after_misses
  bool configured;        ///< Return Delay Time written since its last contact
  uint64_t updated_us;    ///< when position was last read
  ServoCounters counters;
};

struct BusCounters {
  uint32_t full_cycles;    ///< cycles finished (every servo asked once, goals written)
  uint32_t sync_writes;    ///< SYNC_WRITE packets of goal positions sent
  uint32_t torque_writes;  ///< broadcast Torque Enable packets sent
  uint32_t config_writes;  ///< Return Delay Time writes sent
  uint32_t stray_bytes;    ///< bytes received when no reply was expected, or before a header
  uint32_t tx_refused;     ///< step() could not hand over a packet (buffer too small)
  uint32_t last_cycle_us;  ///< duration of the last full cycle
};

class BusScheduler {
 public:
  /// Largest tx buffer step() may need: torque write + SYNC_WRITE of 16 goals + one request.
  static constexpr size_t kMaxTxBytes = 8 + (6 + 2 + 3 * kMaxServos) + 9;

  BusScheduler(const BusModel& model, const ServoModel& servo);

  /// Goal of joint k (0-based), radians; applied from the next SYNC_WRITE. NaN is ignored (the
  /// last goal stays), so no NaN ever becomes a goal position.
  void set_goal_rad(int k, float q_rad);
  /// Torque on (goals written) or off (Torque Enable 0 broadcast every cycle, no goals).
  void set_torque(bool on) { torque_on_ = on; }
  bool torque_on() const { return torque_on_; }

  /// One step at `now_us`: `rx` are the bytes received since the last call. Writes up to `cap`
  /// bytes to send into `tx` and returns how many (0: nothing to send now).
  size_t step(uint64_t now_us, const uint8_t* rx, size_t rx_len, uint8_t* tx, size_t cap);

  const ServoState& servo(int k) const { return servos_[k]; }
  /// Bit k set: servo of joint k is lost.
  uint16_t lost_mask() const;
  /// Bit k set: the last value of joint k is stale.
  uint16_t stale_mask() const;
  const BusCounters& counters() const { return counters_; }
  uint16_t goal_position(int k) const { return goal_[k]; }
  const BusModel& model() const { return model_; }

 private:
  enum class Request : uint8_t { kPosition, kFull, kConfigure };
  size_t start_transaction(uint8_t* tx, size_t cap);
  size_t begin_cycle(uint64_t now_us, uint8_t* tx, size_t cap);
  void accept(uint64_t now_us, const uint8_t* params);
  void miss(int kind);
  bool next_servo();
  size_t expected_params() const;

  BusModel model_;
  const ServoModel& servo_model_;
  ServoState servos_[kMaxServos] = {};
  uint16_t goal_[kMaxServos] = {};
  bool goal_set_ = false;
  bool torque_on_ = false;
  bool torque_sent_on_ = false;
  BusCounters counters_ = {};

  // The cycle in progress.
  bool in_cycle_ = false;
  bool waiting_ = false;
  int current_ = -1;  ///< servo index of the transaction in progress
  Request request_ = Request::kPosition;
  uint64_t deadline_us_ = 0;
  uint64_t cycle_start_us_ = 0;
  uint32_t cycle_index_ = 0;
  uint8_t reply_[32] = {};
  size_t reply_len_ = 0;
};

}  // namespace bluefoot::ax12
