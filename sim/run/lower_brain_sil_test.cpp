// The lower brain in SIL, while trotting, through the whole chain of the default run: the motion
// brain on the RM48 board, the lower brain on the TM4C board, the simulated ground station on the
// XBee link, the servos moved only by the TM4C's AX-12 bytes (docs/lower_brain.md, "In SIL").
#include "run/lower_brain_sil.h"

#include <gtest/gtest.h>

#include <cmath>

#include "firmware/firmware_rig.h"

namespace bluefoot::sim {
namespace {

constexpr double kFault_s = 5.0;  // every fault starts here: the robot trots from about 3.1 s

// The default run's trot (trot_flat.yaml) with `extra` keys.
Scenario scenario(const std::string& extra, double duration_s) {
  return parse_scenario("name: lower_brain_sil\nduration_s: " + std::to_string(duration_s) +
                            "\nseed: 1\nterrain: {type: flat}\n"
                            "commands: [{time_s: 0, gait: trot, speed_mps: 0.10}]\n"
                            "sensors: {imu: {enabled: true}, battery: {net2_charge: 1.0}}\n" +
                            extra,
                        "test.yaml");
}

RunOptions quiet() {
  RunOptions o;
  o.publish = false;
  return o;
}

void run_until(Simulation& sim, double t_s) {
  while (static_cast<double>(sim.now_us()) * 1e-6 < t_s - 1e-9) {
    sim.tick();
  }
}

LowerBrainSil& lower(Simulation& sim) {
  return sim.firmware()->lower_brain();
}

bool trotting(Simulation& sim) {
  return sim.firmware()->app().state() == apps::MotionState::kWalk;
}

bool any_torque(Simulation& sim) {
  for (int k = 0; k < kJointCount; ++k) {
    if (lower(sim).servo_bus().bus().torque_enabled(k)) {
      return true;
    }
  }
  return false;
}

// When the first event of `cause` and `action` was logged, s (-1: none).
double event_s(const apps::Safety& s, uint8_t cause, apps::SafetyAction a) {
  for (int i = 0; i < s.event_count(); ++i) {
    if (s.event(i).cause == cause && s.event(i).action == a) {
      return static_cast<double>(s.event(i).time_us) * 1e-6;
    }
  }
  return -1.0;
}

// What the robot did between a fault and the torque-off, and after it (docs/lower_brain.md,
// "Link timeouts": what a timeout costs physically).
struct Watch {
  double servos_off_s = -1.0;    ///< every servo's Torque Enable 0, first time after the fault
  double travel_m = 0.0;         ///< trunk travel from the fault to the torque-off
  double peak_tilt_rad = 0.0;    ///< largest roll or pitch in that time
  double height_at_off_m = 0.0;  ///< trunk height when the torque went off
  double min_height_m = 1.0;     ///< lowest trunk height after it
};

double tilt_rad(Simulation& sim) {
  const Eigen::Matrix3d R = sim.world().trunk_pose().linear();
  return std::max(std::fabs(std::atan2(R(2, 1), R(2, 2))), std::fabs(std::asin(-R(2, 0))));
}

// Runs to `until_s`, watching from `after_s`.
Watch run_watching_torque(Simulation& sim, double after_s, double until_s) {
  Watch w;
  const Eigen::Vector3d p0 = sim.world().trunk_pose().translation();
  while (static_cast<double>(sim.now_us()) * 1e-6 < until_s - 1e-9) {
    sim.tick();
    const double t = static_cast<double>(sim.now_us()) * 1e-6;
    const Eigen::Vector3d p = sim.world().trunk_pose().translation();
    if (t <= after_s) {
      continue;
    }
    if (w.servos_off_s < 0.0) {
      w.travel_m = (p - p0).head<2>().norm();
      w.peak_tilt_rad = std::max(w.peak_tilt_rad, tilt_rad(sim));
      w.height_at_off_m = p.z();
      if (!any_torque(sim)) {
        w.servos_off_s = t;
      }
    } else {
      w.min_height_m = std::min(w.min_height_m, p.z());
    }
  }
  return w;
}

// The sender side of one of the lower brain's EXI links, by its `faults:` name.
const LineStats& line_stats(Simulation& sim, const std::string& name) {
  const Table2Link& xbee = table2_link(hal::UartId::kGroundStation);
  const Table2Link& rm48 = table2_link(hal::UartId::kMotionBrain);
  const std::string channel = name == "gs_tm4c"     ? xbee.b_to_a
                              : name == "tm4c_gs"   ? xbee.a_to_b
                              : name == "tm4c_rm48" ? rm48.a_to_b
                                                    : rm48.b_to_a;
  for (const auto& snd : sim.harness().senders()) {
    if (snd->channel() == channel) {
      return snd->line().stats();
    }
  }
  static const LineStats none;
  return none;
}

TEST(LowerBrainSil, TrotsThroughTheWholeChain) {
  Simulation sim(scenario("", 6.0), quiet());
  const double x0 = sim.world().trunk_pose().translation().x();
  run_until(sim, 6.0);
  LowerBrainSil& lb = lower(sim);
  EXPECT_EQ(lb.app().safety().state(), apps::SafetyState::kArmed);
  EXPECT_TRUE(trotting(sim));
  EXPECT_GT(sim.world().trunk_pose().translation().x() - x0, 0.1) << "it walked forward";
  EXPECT_GT(sim.world().trunk_pose().translation().z(), 0.1);
  // Full cycles (16 goals written, 16 positions read) counted on the wire: above 100 Hz.
  EXPECT_GT(lb.servo_cycle_hz(), 100.0);
  RecordProperty("servo_cycle_hz", std::to_string(lb.servo_cycle_hz()));
  EXPECT_EQ(lb.app().bus().lost_mask(), 0);
  uint32_t misses = 0;
  for (int k = 0; k < kJointCount; ++k) {
    const ax12::ServoCounters& c = lb.app().bus().servo(k).counters;
    misses += c.no_reply + c.short_reply + c.bad_checksum + c.wrong_id + c.wrong_length;
  }
  EXPECT_EQ(misses, 0u);
  // The motion brain's targets and scripts went through the TM4C; its feedback came back.
  const apps::MotionBrainApp& mb = sim.firmware()->app();
  EXPECT_EQ(lb.app().counters().rm48.accepted, mb.counters().steps);
  EXPECT_GT(mb.counters().feedback_packets, 550u);
  // Only the first packets, sent before every servo had answered once (the first bus cycle also
  // writes each servo's Return Delay Time, about 15 ms), carry joints without a value.
  EXPECT_LE(mb.counters().bad_feedback, 2u);
  EXPECT_GE(mb.script_counters().accepted, 8u) << "the script: 3 packets, then once a second";
  EXPECT_EQ(lb.app().counters().scripts_routed, lb.ground_station().scripts_sent());
  EXPECT_GT(lb.ground_station().rx().packets, 55u);
  for (const LinkReport& r : lb.links()) {
    EXPECT_EQ(r.crc_errors, 0) << r.name;
    EXPECT_EQ(r.drops, 0) << r.name;
    EXPECT_GT(r.packets, 0) << r.name;
  }
}

// A cut of `link` from kFault_s to `cut_end_s` while trotting; a premature enable while the
// cause is active at `early_enable_s` (<= 0: none); the operator's enable at `enable_s`.
void expect_link_cut_handled(const char* link, uint8_t cause, double timeout_s,
                             double sender_period_s, double cut_end_s, double early_enable_s,
                             double enable_s) {
  Simulation sim(
      scenario(std::string("faults: {links: [{link: ") + link + ", cut_s: [[" +
                   std::to_string(kFault_s) + ", " + std::to_string(cut_end_s) + "]]}]}\n",
               enable_s + 0.6),
      quiet());
  LowerBrainSil& lb = lower(sim);
  if (early_enable_s > 0.0) {
    lb.ground_station().schedule_enable(early_enable_s);
  }
  lb.ground_station().schedule_enable(enable_s);
  run_until(sim, kFault_s);
  ASSERT_TRUE(trotting(sim));
  ASSERT_EQ(lb.app().safety().state(), apps::SafetyState::kArmed);
  const Watch w = run_watching_torque(sim, kFault_s, enable_s - 0.05);
  const double servos_off = w.servos_off_s;
  const apps::Safety& s = lb.app().safety();
  const double t_off = event_s(s, cause, apps::SafetyAction::kTorqueOff);
  const double t_power = event_s(s, cause, apps::SafetyAction::kPowerOff);
  const double cycle_s = 1.0 / lb.servo_cycle_hz();
  // The last packet left at most one sender period before the cut: torque off within the
  // timeout + its time on the line + 1 tick after it ...
  ASSERT_GT(t_off, kFault_s + timeout_s - sender_period_s) << link;
  EXPECT_LE(t_off, kFault_s + timeout_s + 0.003) << link;
  // ... reaching every servo within one bus cycle, and power off 20 ms after.
  ASSERT_GT(servos_off, 0.0);
  EXPECT_LE(servos_off - t_off, cycle_s + 0.001) << link;
  EXPECT_NEAR(t_power - t_off, 0.020, 0.0011) << link;
  // Nothing comes back: not while the cause is active (even when commanded), not after it is
  // gone until the operator commands it (the ground station kept sending "online").
  EXPECT_EQ(s.state(), apps::SafetyState::kSafe) << link;
  EXPECT_EQ(lb.app().power_on(), 0);
  EXPECT_FALSE(any_torque(sim));
  if (early_enable_s > 0.0) {
    EXPECT_GE(s.refused_enables(), 1u) << "the enable during the cut was refused";
  }
  // The operator's enable after the cause is gone arms it again.
  run_until(sim, enable_s + 0.6);
  EXPECT_EQ(s.state(), apps::SafetyState::kArmed) << link;
  EXPECT_NE(lb.app().power_on(), 0);
  EXPECT_TRUE(any_torque(sim));
  EXPECT_GT(event_s(s, 0, apps::SafetyAction::kEnable), 0.0);
  ::testing::Test::RecordProperty(std::string(link) + "_torque_off_s", std::to_string(t_off));
  ::testing::Test::RecordProperty(std::string(link) + "_servos_off_after_s",
                                  std::to_string(servos_off - t_off));
  ::testing::Test::RecordProperty(std::string(link) + "_travel_before_off_m",
                                  std::to_string(w.travel_m));
  ::testing::Test::RecordProperty(std::string(link) + "_peak_tilt_before_off_rad",
                                  std::to_string(w.peak_tilt_rad));
  ::testing::Test::RecordProperty(std::string(link) + "_height_at_off_m",
                                  std::to_string(w.height_at_off_m));
  ::testing::Test::RecordProperty(std::string(link) + "_min_height_after_off_m",
                                  std::to_string(w.min_height_m));
}

TEST(LowerBrainSil, GroundStationLinkCutWhileTrottingTorqueOffPowerOffNothingReEnabled) {
  // The XBee is cut for 1.5 s: nothing re-arms when it returns, only the enable at 7 s does.
  expect_link_cut_handled("gs_tm4c", apps::kCauseGsLinkLost, 1.0, 0.1, 6.5, -1.0, 7.0);
}

TEST(LowerBrainSil, Rm48LinkCutWhileTrottingTheSame) {
  // An enable during the cut (5.6 s) is refused; the one at 6.3 s, after the link is back, arms.
  expect_link_cut_handled("rm48_tm4c", apps::kCauseRm48LinkLost, 0.2, 0.01, 5.8, 5.6, 6.3);
}

TEST(LowerBrainSil, BatterySagWhileTrottingCutsPowerAndNothingComesBack) {
  Scenario sc = scenario("", 8.0);
  sc.battery.net2_initial_fraction = 0.2;
  sc.battery.net2_capacity_Ah = 0.012;  // a nearly empty pack that sags once the trot loads it
  Simulation sim(sc, quiet());
  LowerBrainSil& lb = lower(sim);
  lb.ground_station().schedule_enable(7.0);  // refused: the pack is still low
  run_until(sim, 8.0);
  const apps::Safety& s = lb.app().safety();
  const double t_off = event_s(s, apps::kCauseLowBattery, apps::SafetyAction::kTorqueOff);
  ASSERT_GT(t_off, 3.5) << "it armed, stood up and trotted first, then the battery sagged";
  EXPECT_GT(event_s(s, apps::kCauseLowBattery, apps::SafetyAction::kPowerOff), t_off);
  EXPECT_EQ(s.state(), apps::SafetyState::kSafe);
  EXPECT_EQ(lb.app().power_on(), 0);
  EXPECT_FALSE(any_torque(sim));
  EXPECT_GE(s.refused_enables(), 1u);
  EXPECT_NE(lb.ground_station().rx().last.status.power_faults & 0x40, 0);
  RecordProperty("low_battery_torque_off_s", std::to_string(t_off));
}

TEST(LowerBrainSil, SilentServoWhileTrottingIsLostWithinNCyclesTheRobotHoldsNoNan) {
  Simulation sim(scenario("faults: {servos: [{id: 7, silent_s: [[5, 100]]}]}\n", 7.0), quiet());
  LowerBrainSil& lb = lower(sim);
  run_until(sim, kFault_s);
  ASSERT_TRUE(trotting(sim));
  run_until(sim, 6.5);
  const Eigen::Vector3d p0 = sim.world().trunk_pose().translation();
  run_until(sim, 7.0);
  const apps::Safety& s = lb.app().safety();
  const double t_lost = event_s(s, apps::kCauseServoLost, apps::SafetyAction::kReport);
  const double cycle_s = 1.0 / lb.servo_cycle_hz();
  const int n = lb.app().bus().model().lost_after_misses;
  ASSERT_GT(t_lost, kFault_s);
  EXPECT_LE(t_lost - kFault_s, (n + 1) * cycle_s + 0.002);
  EXPECT_EQ(lb.app().bus().lost_mask(), 1u << 6);
  EXPECT_EQ(s.state(), apps::SafetyState::kArmed) << "a lost servo does not stop the others";
  // Upstream the joint reads lost; the motion brain refuses that feedback and holds its pose.
  const apps::MotionBrainApp& mb = sim.firmware()->app();
  EXPECT_GT(mb.counters().bad_feedback, 0u);
  EXPECT_EQ(mb.state(), apps::MotionState::kFault);
  EXPECT_GT(sim.world().trunk_pose().translation().z(), 0.1) << "the robot holds a pose";
  EXPECT_LT((sim.world().trunk_pose().translation() - p0).norm(), 0.01) << "and stays there";
  for (int k = 0; k < kJointCount; ++k) {
    EXPECT_TRUE(std::isfinite(sim.world().q(k)));
    EXPECT_TRUE(std::isfinite(lb.app().bus().servo(k).position_rad));
    EXPECT_TRUE(std::isfinite(mb.joint_targets()[k]));
  }
  EXPECT_GT(lb.replies_silenced(), 0);
  RecordProperty("servo_lost_after_s", std::to_string(t_lost - kFault_s));
}

// Bit errors 1e-4 and 1 % byte drops on every UART of the chain for the whole run: it keeps
// trotting with the trot scenario's metrics (gait.trot_010: speed within 15 %, lateral drift
// under 10 %, phase offsets within 0.05 of the trot's; over the last half of the run), nothing
// trips, and every receiver's counters account for every frame sent.
TEST(LowerBrainSil, NoisyLinksWhileTrottingKeepTheTrotAndEveryLossIsCounted) {
  std::string f = "faults:\n  links:\n";
  for (const char* l : {"gs_tm4c", "tm4c_gs", "tm4c_rm48", "rm48_tm4c", "servo_bus"}) {
    f += std::string("    - {link: ") + l + ", bit_error_rate: 1.0e-4, drop_rate: 0.01}\n";
  }
  constexpr double kDuration_s = 30.0;
  Simulation sim(scenario(f, kDuration_s), quiet());
  run_until(sim, kDuration_s);
  LowerBrainSil& lb = lower(sim);
  const apps::Safety& s = lb.app().safety();
  EXPECT_EQ(s.state(), apps::SafetyState::kArmed);
  for (int i = 0; i < s.event_count(); ++i) {
    EXPECT_NE(s.event(i).action, apps::SafetyAction::kTorqueOff)
        << apps::safety_cause_name(s.event(i).cause) << " at " << s.event(i).time_us;
  }
  EXPECT_TRUE(trotting(sim));
  EXPECT_EQ(sim.firmware()->app().fault_reason(), apps::FaultReason::kNone);
  const GaitFigures g = sim.firmware()->gait_figures();
  EXPECT_EQ(sim.metrics().falls, 0);
  EXPECT_NEAR(g.forward_speed_mps, 0.10, 0.015);
  EXPECT_LT(std::fabs(g.lateral_speed_mps), 0.10 * std::fabs(g.forward_speed_mps));
  ASSERT_TRUE(g.have_phases);
  const double trot[4] = {0.0, 0.5, 0.0, 0.5};
  for (int i = 0; i < 4; ++i) {
    const double d = std::fmod(std::fabs(g.phase_offsets[i] - trot[i]), 1.0);
    EXPECT_LE(std::min(d, 1.0 - d), 0.05) << "leg " << i;
  }
  RecordProperty("forward_speed_mps", std::to_string(g.forward_speed_mps));
  // The master keeps its pace; on the wire a cycle counts only if its SYNC_WRITE and all 16
  // READs arrived intact (43 % of the 56-byte SYNC_WRITEs lose a byte at 1 % drops).
  EXPECT_GT(lb.app().bus().counters().full_cycles / kDuration_s, 100.0);
  RecordProperty("master_cycle_hz",
                 std::to_string(lb.app().bus().counters().full_cycles / kDuration_s));
  RecordProperty("intact_cycle_hz", std::to_string(lb.servo_cycle_hz()));
  // Every EXI frame sent is delivered or counted missing by its receiver, and the losses are
  // there; the bus master and the servos count the damaged packets they refused. A frame still in
  // flight at the end (at most 2) or lost after the last delivered one (no later sequence number
  // shows the gap; at the RM48 link's 41 % frame loss, 8 in a row have p = 8e-4) is neither.
  constexpr int64_t kUncountedTail = 2 + 8;
  for (const LinkReport& r : lb.links()) {
    if (r.name == "servo_bus") {
      EXPECT_GT(r.drops + r.crc_errors, 0);
      EXPECT_GT(r.device_crc_errors, 0);
      continue;
    }
    EXPECT_GE(r.sent - (r.packets + r.drops), 0) << r.name;
    EXPECT_LE(r.sent - (r.packets + r.drops), kUncountedTail) << r.name;
    EXPECT_GT(r.drops, 0) << r.name;
    EXPECT_GT(r.crc_errors, 0) << r.name;
    // The frames counted missing match the faults the line injected: a frame of L bytes is lost
    // when any of its bytes was dropped or corrupted, p = 1 - (1 - p_byte)^L with p_byte the
    // line's own count of damaged bytes (L: its mean frame length), within 5 sigma.
    const LineStats& st = line_stats(sim, r.name);
    ASSERT_GT(st.bytes_sent, 0) << r.name;
    const double p_byte = static_cast<double>(st.bytes_dropped + st.bytes_corrupted) /
                          static_cast<double>(st.bytes_sent);
    const double len = static_cast<double>(st.bytes_sent) / static_cast<double>(r.sent);
    const double p_frame = 1.0 - std::pow(1.0 - p_byte, len);
    const double n = static_cast<double>(r.sent);
    EXPECT_NEAR(static_cast<double>(r.drops), n * p_frame,
                5.0 * std::sqrt(n * p_frame * (1.0 - p_frame)) + kUncountedTail)
        << r.name;
    RecordProperty(r.name + "_expected_missing", std::to_string(n * p_frame));
    RecordProperty(r.name + "_missing", static_cast<int>(r.drops));
  }
}

// The RM48's USB-serial line to the ODROID takes its `faults:` entry too (rm48_odroid): no fault
// name the scenario accepts is read and then ignored.
TEST(LowerBrainSil, Rm48ToOdroidLineTakesItsFaults) {
  Simulation sim(scenario("faults: {links: [{link: rm48_odroid, drop_rate: 0.2, "
                          "bit_error_rate: 0.001, cut_s: [[1.0, 1.5]]}]}\n",
                          2.0),
                 quiet());
  run_until(sim, 2.0);
  const std::string channel = table2_link(hal::UartId::kUpperBrain).a_to_b;
  LineStats st;
  for (const auto& snd : sim.harness().senders()) {
    if (snd->channel() == channel) {
      st = snd->line().stats();
    }
  }
  ASSERT_GT(st.bytes_sent, 1000);
  const double p = static_cast<double>(st.bytes_dropped) / static_cast<double>(st.bytes_sent);
  EXPECT_NEAR(p, 0.2, 0.05);
  EXPECT_GT(st.bytes_corrupted, 0);
  EXPECT_GT(st.bytes_cut, 0);
  // The TM4C's lines had no faults.
  const LineStats& tm = line_stats(sim, "rm48_tm4c");
  ASSERT_GT(tm.bytes_sent, 1000);
  EXPECT_EQ(tm.bytes_dropped + tm.bytes_corrupted + tm.bytes_cut, 0);
}

}  // namespace
}  // namespace bluefoot::sim
