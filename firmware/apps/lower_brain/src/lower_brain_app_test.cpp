// The lower brain on the host port (HostBoard) with simulated peers: a ground station and an
// RM48 exchanging EXI packets on its UARTs, and 16 fake AX-12A servos on its bus UART.
#include "bluefoot/apps/lower_brain/lower_brain_app.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "bluefoot/ax12/fake_servos.h"
#include "bluefoot/exi/packets.h"
#include "bluefoot/ports/host/host_board.h"
#include "bluefoot/robot_model/servo_units.h"

namespace bluefoot::apps {
namespace {

using ax12::testing::FakeBus;
using ports::host::HostBoard;

constexpr float kStand[4] = {0.0f, 0.3f, -0.9f, 0.6f};

struct Rig {
  Rig(bool after_watchdog = false)
      : app(make(), lower_brain_default_model(), bluefoot_default_model(), after_watchdog) {
    rm48_rx.set_handler(&Rig::on_rm48, this);
    gs_rx.set_handler(&Rig::on_gs, this);
    set_battery(12.2f);
  }
  const hal::Hal& make() {
    board.enable_uart(hal::UartId::kGroundStation, 57600);
    board.enable_uart(hal::UartId::kMotionBrain, 223400);
    board.enable_uart(hal::UartId::kServoBus, 1000000);
    hal_ = board.hal();
    return hal_;
  }
  void set_battery(float pack_V) {
    board.adc.set_pin_volts(hal::AnalogIn::kBatteryComputeNet, pack_V * 0.25f);
    board.adc.set_pin_volts(hal::AnalogIn::kBatteryMotorNet, pack_V * 0.25f);
  }
  void push(hal::UartId id, const uint8_t* b, size_t n) {
    for (size_t i = 0; i < n; ++i) {
      board.uart_at(id).push_rx(b[i]);
    }
  }
  void send_gs(uint8_t state, uint8_t power, const std::string& script = "") {
    exi::GsToTm4c p{};
    p.status.master_toggles = state;
    p.status.power_toggles = power;
    p.status.network_info = 1;
    p.script_len = static_cast<uint8_t>(script.size());
    std::memcpy(p.script, script.data(), script.size());
    uint8_t buf[exi::kMaxFrame];
    push(hal::UartId::kGroundStation, buf, exi::encode(p, gs_seq++, buf, sizeof buf));
  }
  /// `state`: the motion brain's master state (2 online: drive the targets).
  void send_rm48(const int16_t* q100urad, uint8_t state = 2) {
    exi::Rm48ToTm4c p{};
    p.status.master_toggles = state;
    p.status.network_info = 3;
    std::memcpy(p.joint_command_100urad, q100urad, sizeof p.joint_command_100urad);
    uint8_t buf[exi::kMaxFrame];
    push(hal::UartId::kMotionBrain, buf, exi::encode(p, rm48_seq++, buf, sizeof buf));
  }
  void send_stand() {
    int16_t q[16];
    for (int k = 0; k < 16; ++k) {
      q[k] = static_cast<int16_t>(kStand[k % 4] * 1e4f);
    }
    send_rm48(q, rm48_state);
  }
  static void on_rm48(void* c, const exi::Frame& f) {
    Rig* r = static_cast<Rig*>(c);
    if (f.type_id == static_cast<uint8_t>(exi::PacketType::kTm4cToRm48)) {
      ++r->fb_rm48;
      exi::decode(f, &r->last_rm48);
    } else if (exi::decode(f, &r->last_script)) {
      ++r->scripts;
    }
  }
  static void on_gs(void* c, const exi::Frame& f) {
    Rig* r = static_cast<Rig*>(c);
    if (exi::decode(f, &r->last_gs)) {
      ++r->fb_gs;
    }
  }
  void drain(hal::UartId id, exi::StreamDecoder& d) {
    uint8_t b = 0;
    while (board.uart_at(id).pop_tx(b)) {
      d.push(b);
    }
  }
  // Runs to `until_us`: the app's step() every 1 ms, poll_bus() every 100 us in between (the
  // chip's interrupt wake-ups); the GS sends at 10 Hz and the RM48 at 100 Hz unless cut.
  void run(uint64_t until_us) {
    for (; now_us < until_us; now_us += 100) {
      board.clock.set_now_us(now_us);
      uint8_t b = 0;
      std::vector<uint8_t> tx;
      while (board.uart_at(hal::UartId::kServoBus).pop_tx(b)) {
        tx.push_back(b);
      }
      servos.transmit(now_us, tx.data(), tx.size());
      uint8_t rx[64];
      const size_t n = servos.receive(now_us, rx, sizeof rx);
      push(hal::UartId::kServoBus, rx, n);
      if (now_us % 1000 == 0) {
        if (!gs_cut && now_us % 100000 == 0) {
          send_gs(gs_state, gs_power);
        }
        if (!rm48_cut && now_us % 10000 == 0) {
          send_stand();
        }
        app.step();
      } else {
        app.poll_bus();
      }
      drain(hal::UartId::kMotionBrain, rm48_rx);
      drain(hal::UartId::kGroundStation, gs_rx);
    }
  }
  // The operator's explicit enable: standby, then online with the legs' power toggles.
  void enable() {
    gs_state = 1;
    run(now_us + 200000);
    gs_state = 2;
    gs_power = 0x0F;
    run(now_us + 300000);
  }
  bool legs_powered() const {
    bool any = false;
    for (int i = 0; i < 4; ++i) {
      any = any || board.gpio.output_state(static_cast<hal::DigitalOut>(i));
    }
    return any;
  }
  int torque_servos() const {
    int n = 0;
    for (const auto& s : servos.servo) {
      n += s.table[ax12::kTorqueEnable];
    }
    return n;
  }
  // When the last torque-off event of `cause` was logged, or 0.
  uint64_t event_time(uint8_t cause, SafetyAction a) const {
    uint64_t t = 0;
    for (int i = 0; i < app.safety().event_count(); ++i) {
      const SafetyEvent& e = app.safety().event(i);
      if (e.cause == cause && e.action == a) {
        t = e.time_us;
      }
    }
    return t;
  }

  HostBoard board;
  hal::Hal hal_{};
  LowerBrainApp app;
  FakeBus servos;
  exi::StreamDecoder rm48_rx, gs_rx;
  exi::Tm4cToRm48 last_rm48{};
  exi::Tm4cToRm48Script last_script{};
  exi::Tm4cToGs last_gs{};
  int fb_rm48 = 0, fb_gs = 0, scripts = 0;
  uint8_t gs_seq = 0, rm48_seq = 0;
  uint8_t gs_state = 1, gs_power = 0;
  uint8_t rm48_state = 2;  ///< the motion brain's master state in Rm48ToTm4c
  bool gs_cut = false, rm48_cut = false;
  uint64_t now_us = 0;
};

TEST(LowerBrain, StartsSafeAndReportsAtItsRates) {
  Rig r;
  r.gs_state = 2;  // already online at boot: not an enable
  r.gs_power = 0x0F;
  r.run(1000000);
  EXPECT_EQ(r.app.safety().state(), SafetyState::kSafe);
  EXPECT_FALSE(r.legs_powered());
  EXPECT_EQ(r.torque_servos(), 0);
  EXPECT_NEAR(r.fb_rm48, 100, 1);
  EXPECT_NEAR(r.fb_gs, 10, 1);
  EXPECT_EQ(r.last_rm48.status.network_info & 0xF, 2);
  EXPECT_EQ((r.last_rm48.status.network_info >> 8) & 3, 3) << "both links heard";
  EXPECT_EQ(r.last_rm48.status.battery_voltage_dV, 122);
}

TEST(LowerBrain, EnableDrivesTheServosToTheRm48TargetsAboveOneHundredHertz) {
  Rig r;
  r.enable();
  ASSERT_EQ(r.app.safety().state(), SafetyState::kArmed);
  EXPECT_TRUE(r.legs_powered());
  EXPECT_EQ(r.torque_servos(), 16);
  const ServoModel& sm = bluefoot_default_model().servo;
  for (int k = 0; k < 16; ++k) {
    EXPECT_EQ(r.servos.goal(k), servo_position_from_rad(sm, kStand[k % 4])) << k;
    EXPECT_EQ(r.servos.servo[k].table[ax12::kReturnDelayTime], 10) << k;
  }
  const uint32_t c0 = r.app.bus().counters().full_cycles;
  r.run(r.now_us + 1000000);
  EXPECT_GE(r.app.bus().counters().full_cycles - c0, 100u);
  // Feedback carries the servos' present positions (fake: 100 + 37 k steps).
  for (int k = 0; k < 16; ++k) {
    const float q = servo_rad_from_position(sm, static_cast<uint16_t>(100 + 37 * k));
    EXPECT_NEAR(r.last_rm48.joint_position_100urad[k] * 1e-4f, q, 1e-4f) << k;
  }
  EXPECT_EQ(r.last_rm48.status.power_toggles, 0x0F);
}

TEST(LowerBrain, AServoNotHeardYetHasNoPositionUpstream) {
  Rig r;
  r.run(1000);  // one step: the first Tm4cToRm48 leaves before any servo has answered
  ASSERT_GE(r.fb_rm48, 1);
  for (int k = 0; k < 16; ++k) {
    EXPECT_EQ(r.last_rm48.joint_position_100urad[k], kJointLost) << k;
  }
  r.run(50000);
  EXPECT_NE(r.last_rm48.joint_position_100urad[15], kJointLost);
}

TEST(LowerBrain, Rm48StandbyLeavesTheServosWithoutTorqueSuspendedHolds) {
  Rig r;
  r.rm48_state = 1;  // the motion brain is off: its targets are not a pose
  r.enable();
  ASSERT_EQ(r.app.safety().state(), SafetyState::kArmed);
  EXPECT_TRUE(r.legs_powered());
  EXPECT_EQ(r.torque_servos(), 0);
  r.rm48_state = 3;  // suspended: hold the last safe pose, driven
  r.run(r.now_us + 50000);
  EXPECT_EQ(r.torque_servos(), 16);
  r.rm48_state = 0;  // offline
  r.run(r.now_us + 50000);
  EXPECT_EQ(r.torque_servos(), 0);
  EXPECT_EQ(r.app.safety().state(), SafetyState::kArmed) << "not a stop: no cause is active";
}

TEST(LowerBrain, GroundStationCutTorqueOffWithinTheTimeoutThenPowerOffAndStaysOff) {
  Rig r;
  r.enable();
  const uint64_t cut = r.now_us;
  r.gs_cut = true;
  r.run(cut + 2000000);
  const LowerBrainModel m = lower_brain_default_model();
  const uint64_t t_off = r.event_time(kCauseGsLinkLost, SafetyAction::kTorqueOff);
  // The last packet came at most 100 ms before the cut; torque off within the timeout + 1 tick.
  ASSERT_GT(t_off, cut);
  EXPECT_LE(t_off, cut + m.gs_link_timeout_us + m.tick_us);
  RecordProperty("gs_cut_to_torque_off_us", static_cast<int>(t_off - cut));
  RecordProperty("gs_last_packet_to_torque_off_us", static_cast<int>(t_off - (cut - 100000)));
  EXPECT_EQ(r.event_time(kCauseGsLinkLost, SafetyAction::kPowerOff), t_off + m.power_off_delay_us);
  EXPECT_EQ(r.torque_servos(), 0);
  EXPECT_FALSE(r.legs_powered());
  EXPECT_NE(r.last_gs.status.power_faults & 0x80, 0) << "comm_lost reported";
  // The link returns, still online: nothing comes back until standby -> online again.
  r.gs_cut = false;
  r.run(r.now_us + 1000000);
  EXPECT_FALSE(r.legs_powered());
  EXPECT_EQ(r.app.safety().state(), SafetyState::kSafe);
  r.enable();
  EXPECT_TRUE(r.legs_powered());
  EXPECT_EQ(r.torque_servos(), 16);
}

TEST(LowerBrain, Rm48CutTheSame) {
  Rig r;
  r.enable();
  const uint64_t cut = r.now_us;
  r.rm48_cut = true;
  r.run(cut + 500000);
  const LowerBrainModel m = lower_brain_default_model();
  const uint64_t t_off = r.event_time(kCauseRm48LinkLost, SafetyAction::kTorqueOff);
  ASSERT_GT(t_off, cut);
  EXPECT_LE(t_off, cut + m.rm48_link_timeout_us + m.tick_us);
  RecordProperty("rm48_last_packet_to_torque_off_us", static_cast<int>(t_off - (cut - 10000)));
  RecordProperty(
      "rm48_torque_off_to_power_off_us",
      static_cast<int>(r.event_time(kCauseRm48LinkLost, SafetyAction::kPowerOff) - t_off));
  EXPECT_EQ(r.torque_servos(), 0);
  EXPECT_FALSE(r.legs_powered());
  r.rm48_cut = false;
  r.run(r.now_us + 500000);
  EXPECT_FALSE(r.legs_powered());
}

TEST(LowerBrain, BatterySagCutsPowerUntilRecoveredAndCommanded) {
  Rig r;
  r.enable();
  const uint64_t sag = r.now_us;
  r.set_battery(10.0f);
  r.run(r.now_us + 3000000);
  EXPECT_NE(r.event_time(kCauseLowBattery, SafetyAction::kPowerOff), 0u);
  RecordProperty("battery_sag_to_torque_off_us",
                 static_cast<int>(r.event_time(kCauseLowBattery, SafetyAction::kTorqueOff) - sag));
  EXPECT_FALSE(r.legs_powered());
  EXPECT_NE(r.last_gs.status.power_faults & 0x40, 0);
  r.enable();  // refused: the cause is still there
  EXPECT_FALSE(r.legs_powered());
  EXPECT_GT(r.app.safety().refused_enables(), 0u);
  r.set_battery(12.0f);
  r.run(r.now_us + 3000000);
  EXPECT_FALSE(r.legs_powered()) << "recovered, but not commanded";
  r.enable();
  EXPECT_TRUE(r.legs_powered());
}

TEST(LowerBrain, MalformedInputNeverChangesThePowerStateAndIsCounted) {
  Rig r;
  // Safe: a damaged "online" packet, a reserved bit, a non-ASCII script enable nothing.
  r.gs_cut = true;
  r.send_gs(1, 0);
  r.run(r.now_us + 5000);
  uint8_t buf[exi::kMaxFrame];
  exi::GsToTm4c p{};
  p.status.master_toggles = 2;
  p.status.power_toggles = 0x0F;
  size_t n = exi::encode(p, 50, buf, sizeof buf);
  buf[n - 1] ^= 0xFF;  // bad CRC
  r.push(hal::UartId::kGroundStation, buf, n);
  p.status.master_toggles = 2 | 0x10;  // reserved bit
  n = exi::encode(p, 51, buf, sizeof buf);
  r.push(hal::UartId::kGroundStation, buf, n);
  p.status.master_toggles = 2;
  p.script_len = 3;
  std::memcpy(p.script, "a\x01z", 3);
  n = exi::encode(p, 52, buf, sizeof buf);
  r.push(hal::UartId::kGroundStation, buf, n);
  exi::Tm4cToGs wrong{};  // a type the ground station never sends
  n = exi::encode(wrong, 53, buf, sizeof buf);
  r.push(hal::UartId::kGroundStation, buf, n);
  r.run(r.now_us + 50000);
  EXPECT_EQ(r.app.safety().state(), SafetyState::kSafe);
  EXPECT_FALSE(r.legs_powered());
  EXPECT_EQ(r.app.gs_decoder().bad_crc, 1u);
  EXPECT_EQ(r.app.counters().gs.out_of_range, 1u);
  EXPECT_EQ(r.app.counters().gs.bad_script, 1u);
  EXPECT_EQ(r.app.counters().gs.wrong_type, 1u);
  EXPECT_EQ(r.scripts, 0) << "a rejected script is not routed";
  // Armed: an out-of-range joint target and garbage bytes do not stop or move anything.
  r.gs_cut = false;
  r.enable();
  ASSERT_TRUE(r.legs_powered());
  int16_t q[16] = {};
  q[2] = 30000;  // 3 rad on a knee: beyond its limit
  r.send_rm48(q);
  const uint8_t junk[] = {0xB1, 0xF0, 0x01, 0x99, 0x00, 0xFF, 0x13, 0x37};
  r.push(hal::UartId::kMotionBrain, junk, sizeof junk);
  r.run(r.now_us + 100000);
  EXPECT_TRUE(r.legs_powered());
  EXPECT_EQ(r.app.counters().rm48.out_of_range, 1u);
  EXPECT_GT(r.app.rm48_decoder().discarded_bytes, 0u);
  const ServoModel& sm = bluefoot_default_model().servo;
  EXPECT_EQ(r.servos.goal(2), servo_position_from_rad(sm, kStand[2]));
}

TEST(LowerBrain, ScriptsAreRoutedToTheRm48AsTheyCame) {
  Rig r;
  r.run(200000);
  r.send_gs(1, 0, "walk 0.08 0.0\n");
  r.run(r.now_us + 5000);
  ASSERT_EQ(r.scripts, 1);
  EXPECT_EQ(std::string(r.last_script.script, r.last_script.script_len), "walk 0.08 0.0\n");
  EXPECT_EQ(r.app.counters().scripts_routed, 1u);
}

TEST(LowerBrain, SilentServoIsReportedLostTheOthersHoldNoNan) {
  Rig r;
  r.enable();
  const uint64_t silent = r.now_us;
  r.servos.servo[6].fault = ax12::testing::Fault::kSilent;
  r.run(r.now_us + 300000);
  RecordProperty("servo_silent_to_lost_us",
                 static_cast<int>(r.event_time(kCauseServoLost, SafetyAction::kReport) - silent));
  EXPECT_TRUE(r.app.bus().servo(6).lost);
  EXPECT_NE(r.event_time(kCauseServoLost, SafetyAction::kReport), 0u);
  EXPECT_EQ(r.last_rm48.joint_position_100urad[6], kJointLost);
  EXPECT_EQ(r.app.safety().state(), SafetyState::kArmed);
  EXPECT_EQ(r.torque_servos(), 16);
  EXPECT_TRUE(r.legs_powered());
}

TEST(LowerBrain, AfterAWatchdogResetItReportsItAndStaysSafe) {
  Rig r(true);
  r.gs_state = 2;
  r.gs_power = 0x0F;
  r.run(500000);
  ASSERT_GE(r.app.safety().event_count(), 1);
  EXPECT_EQ(r.app.safety().event(0).cause, kCauseWatchdog);
  EXPECT_FALSE(r.legs_powered());
}

TEST(LowerBrain, FootContactsAreDebouncedIntoTheStatusVector) {
  Rig r;
  r.board.gpio.set_input(hal::DigitalIn::kFootContact2, true);
  r.run(3000);
  EXPECT_EQ(r.app.contacts(), 0) << "3 ms < the 5 ms debounce";
  r.run(20000);
  EXPECT_EQ(r.app.contacts(), 0x02);
  EXPECT_EQ(r.last_rm48.status.feedback_toggles, 0x02);
}

TEST(LowerBrain, PowerFaultStopsLikeTheOthers) {
  Rig r;
  r.enable();
  const uint64_t fault = r.now_us;
  r.board.gpio.set_input(hal::DigitalIn::kPowerFault, true);
  r.run(r.now_us + 100000);
  RecordProperty(
      "power_fault_to_torque_off_us",
      static_cast<int>(r.event_time(kCausePowerFault, SafetyAction::kTorqueOff) - fault));
  EXPECT_NE(r.event_time(kCausePowerFault, SafetyAction::kPowerOff), 0u);
  EXPECT_FALSE(r.legs_powered());
  EXPECT_EQ(r.last_rm48.status.power_faults & 0x3F, 0x3F);
}

}  // namespace
}  // namespace bluefoot::apps
