// The lower brain (TM4C123, thesis 3.1.1): the robot's safety and communications co-processor.
// It owns the AX-12A bus (ax12::BusScheduler), the power switches, the battery and foot-contact
// inputs, and routes EXI packets: GsToTm4c from the ground station (scripts on to the RM48 as
// Tm4cToRm48Script), Rm48ToTm4c joint targets to the servos, Tm4cToRm48 feedback at 100 Hz and
// Tm4cToGs at 10 Hz. The same source runs on the chip and in SIL.
//
// Two entry points, neither ever waits: step() once per tick (1 ms: links, inputs, safety,
// feedback, and the bus), and poll_bus() as often as the port can call it in between (the chip
// calls it on every interrupt wake-up, so a servo reply is answered within microseconds rather
// than at the next tick).
#pragma once

#include <cstdint>

#include "bluefoot/apps/lower_brain/inputs.h"
#include "bluefoot/apps/lower_brain/lower_brain_model.h"
#include "bluefoot/apps/lower_brain/safety.h"
#include "bluefoot/ax12/bus_scheduler.h"
#include "bluefoot/exi/packets.h"
#include "bluefoot/exi/stream_decoder.h"
#include "bluefoot/hal/hal.h"
#include "bluefoot/robot_model/robot_model.h"

namespace bluefoot::apps {

/// Packets of one EXI link that passed the decoder but not the application's checks.
struct LinkCounters {
  uint32_t accepted;      ///< packets used
  uint32_t wrong_type;    ///< a valid frame of a type this link does not carry
  uint32_t out_of_range;  ///< a field outside its range (joint beyond its limit, reserved bits)
  uint32_t bad_script;    ///< a script with a byte that is not printable ASCII
  uint32_t bytes;         ///< bytes received
};

struct LowerBrainCounters {
  uint32_t steps;
  uint32_t bus_polls;
  LinkCounters gs;
  LinkCounters rm48;
  uint32_t scripts_routed;
  uint32_t scripts_dropped;  ///< a new script arrived before the last one could be sent
  uint32_t tx_refused;       ///< bytes a UART did not accept (ring full)
  uint32_t feedback_rm48;    ///< Tm4cToRm48 sent
  uint32_t feedback_gs;      ///< Tm4cToGs sent
};

/// The value of a joint in Tm4cToRm48/Tm4cToGs whose servo is lost (outside +-3.2767 rad).
inline constexpr int16_t kJointLost = INT16_MIN;

class LowerBrainApp {
 public:
  /// `hal` must hold the ground-station, motion-brain and servo-bus UARTs, the GPIO, the ADC and
  /// the clock. `after_watchdog_reset`: the port saw the watchdog's reset (reported once).
  LowerBrainApp(const hal::Hal& hal, const LowerBrainModel& model, const RobotModel& robot,
                bool after_watchdog_reset = false);

  void step();
  void poll_bus();

  const Safety& safety() const { return safety_; }
  const ax12::BusScheduler& bus() const { return bus_; }
  const LowerBrainCounters& counters() const { return counters_; }
  const exi::DecoderCounters& gs_decoder() const { return gs_decoder_.counters(); }
  const exi::DecoderCounters& rm48_decoder() const { return rm48_decoder_.counters(); }
  bool gs_link_ok() const { return gs_ok_; }
  bool rm48_link_ok() const { return rm48_ok_; }
  float battery_volts(int net) const { return battery_[net].volts(); }
  uint8_t contacts() const { return contacts_; }
  uint8_t power_on() const { return out_.power_on; }
  const LowerBrainModel& model() const { return model_; }

 private:
  static void on_gs_frame(void* ctx, const exi::Frame& f);
  static void on_rm48_frame(void* ctx, const exi::Frame& f);
  void handle_gs(const exi::Frame& f);
  void handle_rm48(const exi::Frame& f);
  void read_link(hal::Uart* uart, exi::StreamDecoder& dec, LinkCounters& c);
  void read_inputs(uint32_t dt_us);
  void run_safety();
  void send_feedback();
  exi::StatusVector status_vector() const;
  void send(hal::Uart* uart, const uint8_t* frame, size_t n);

  hal::Hal hal_;
  LowerBrainModel model_;
  const RobotModel& robot_;
  ax12::BusScheduler bus_;
  Safety safety_;
  exi::StreamDecoder gs_decoder_;
  exi::StreamDecoder rm48_decoder_;
  LowerBrainCounters counters_ = {};

  uint64_t now_us_ = 0;
  uint64_t last_step_us_ = 0;
  bool started_ = false;
  // Links.
  bool gs_heard_ = false, rm48_heard_ = false;
  uint64_t gs_last_us_ = 0, rm48_last_us_ = 0;
  bool gs_ok_ = false, rm48_ok_ = false;
  uint8_t gs_master_ = 0;
  uint8_t gs_power_request_ = 0;
  uint8_t gs_prev_state_ = 2;  ///< "online": an enable needs a fresh transition to online
  bool enable_pending_ = false;
  bool estop_ = false;
  exi::Tm4cToRm48Script script_ = {};
  bool script_pending_ = false;
  // Targets.
  float target_rad_[kJointCount] = {};
  bool targets_valid_ = false;
  // Inputs.
  Debounced feet_[kLegCount];
  Debounced power_fault_;
  BatteryMonitor battery_[2];
  uint8_t contacts_ = 0;
  // Outputs.
  SafetyOutputs out_ = {false, 0};
  uint16_t lost_reported_ = 0;
  // Feedback schedule.
  uint64_t next_rm48_fb_us_ = 0, next_gs_fb_us_ = 0;
  uint8_t seq_rm48_ = 0, seq_gs_ = 0;
};

}  // namespace bluefoot::apps
