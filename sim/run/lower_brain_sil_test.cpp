// The lower brain in SIL: the TM4C board runs LowerBrainApp, the servos move only through its
// AX-12 bytes, the ground station and the RM48 stand-in talk EXI on the Table 2 links.
#include "run/lower_brain_sil.h"

#include <gtest/gtest.h>

#include <cmath>

namespace bluefoot::sim {
namespace {

Scenario scenario(const std::string& extra = "", double duration_s = 4.0) {
  Scenario s = parse_scenario(
      // The stand controller (silent once the servo bus is wired), not the default motion brain.
      "name: lower_brain_sil\ncontroller: {type: stand}\nduration_s: " +
          std::to_string(duration_s) + "\n" + extra,
      "test.yaml");
  return s;
}

RunOptions quiet() {
  RunOptions o;
  o.publish = false;
  return o;
}

void run_for(Simulation& sim, double seconds) {
  const int64_t ticks = static_cast<int64_t>(std::llround(seconds * 1000.0));
  for (int64_t i = 0; i < ticks; ++i) {
    sim.tick();
  }
}

TEST(LowerBrainSil, StandsUpThroughTheWholeChain) {
  Simulation sim(scenario(), quiet());
  LowerBrainSil lb(sim);
  run_for(sim, 4.0);
  EXPECT_EQ(lb.app().safety().state(), apps::SafetyState::kArmed);
  EXPECT_GT(lb.app().bus().counters().full_cycles, 50u);
  // The joints follow the stand controller's pose, delivered as AX-12 goal positions only.
  const StandController pose(bluefoot_default_model(), sim.scenario().controller);
  const auto q = pose.goals(4.0);
  for (int k = 0; k < kJointCount; ++k) {
    EXPECT_NEAR(sim.world().q(k), q[static_cast<size_t>(k)], 0.05) << k;
  }
  EXPECT_GT(sim.world().trunk_pose().translation().z(), 0.12);
  // Full cycles (16 goals written, 16 positions read) counted on the wire: above 100 Hz.
  EXPECT_GT(lb.servo_cycle_hz(), 100.0);
  RecordProperty("servo_cycle_hz", std::to_string(lb.servo_cycle_hz()));
  EXPECT_EQ(lb.app().bus().lost_mask(), 0);
  uint32_t misses = 0;
  for (int k = 0; k < kJointCount; ++k) {
    const ax12::ServoCounters& c = lb.app().bus().servo(k).counters;
    misses += c.no_reply + c.short_reply + c.bad_checksum + c.wrong_id + c.wrong_length;
  }
  RecordProperty("reply_misses", static_cast<int>(misses));
  // Feedback reached the RM48 and the ground station, with both links up.
  EXPECT_GT(lb.rm48().rx().packets, 300u);
  EXPECT_GT(lb.ground_station().rx().packets, 30u);
  EXPECT_EQ((lb.rm48().rx().last_rm48.status.network_info >> 8) & 3, 3);
  for (const LinkReport& r : lb.links()) {
    EXPECT_EQ(r.crc_errors, 0) << r.name;
  }
}

// When the first torque-off event of `cause` was logged, s (-1: none).
double torque_off_s(const apps::Safety& s, uint8_t cause, apps::SafetyAction a) {
  for (int i = 0; i < s.event_count(); ++i) {
    if (s.event(i).cause == cause && s.event(i).action == a) {
      return static_cast<double>(s.event(i).time_us) * 1e-6;
    }
  }
  return -1.0;
}

bool any_torque(Simulation& sim, LowerBrainSil& lb) {
  for (int k = 0; k < kJointCount; ++k) {
    if (lb.servo_bus().bus().torque_enabled(k)) {
      return true;
    }
  }
  (void)sim;
  return false;
}

// Runs to `until_s`; returns when the servos' Torque Enable was 0 on all of them for the first
// time after `after_s` (-1: never).
double run_watching_torque(Simulation& sim, LowerBrainSil& lb, double after_s, double until_s) {
  double off = -1.0;
  while (static_cast<double>(sim.now_us()) * 1e-6 < until_s) {
    sim.tick();
    const double t = static_cast<double>(sim.now_us()) * 1e-6;
    if (off < 0.0 && t > after_s && !any_torque(sim, lb)) {
      off = t;
    }
  }
  return off;
}

void expect_link_cut_handled(const char* link, uint8_t cause, double timeout_s) {
  Simulation sim(
      scenario(std::string("faults: {links: [{link: ") + link + ", cut_s: [[3, 100]]}]}\n", 5.0),
      quiet());
  LowerBrainSil lb(sim);
  const double servos_off = run_watching_torque(sim, lb, 3.0, 5.0);
  const apps::Safety& s = lb.app().safety();
  const double t_off = torque_off_s(s, cause, apps::SafetyAction::kTorqueOff);
  const double t_power = torque_off_s(s, cause, apps::SafetyAction::kPowerOff);
  const double cycle_s = 1.0 / lb.servo_cycle_hz();
  // The last packet left before 3 s: torque off within the timeout + 1 tick after it ...
  ASSERT_GT(t_off, 3.0 + timeout_s - 0.11) << link;
  EXPECT_LE(t_off, 3.0 + timeout_s + 0.001 + 0.002) << link;
  // ... reaching every servo within one bus cycle, and power off 20 ms after.
  ASSERT_GT(servos_off, 0.0);
  EXPECT_LE(servos_off - t_off, cycle_s + 0.001) << link;
  EXPECT_NEAR(t_power - t_off, 0.020, 0.0011) << link;
  // Nothing comes back: the link is still cut, and even a restored one needs a new command.
  EXPECT_EQ(s.state(), apps::SafetyState::kSafe);
  EXPECT_EQ(lb.app().power_on(), 0);
  EXPECT_FALSE(any_torque(sim, lb));
  ::testing::Test::RecordProperty(std::string(link) + "_torque_off_s", std::to_string(t_off));
  ::testing::Test::RecordProperty(std::string(link) + "_servos_off_after_s",
                                  std::to_string(servos_off - t_off));
}

TEST(LowerBrainSil, GroundStationLinkCutTorqueOffThenPowerOffNothingReEnabled) {
  expect_link_cut_handled("gs_tm4c", apps::kCauseGsLinkLost, 1.0);
}

TEST(LowerBrainSil, Rm48LinkCutTheSame) {
  expect_link_cut_handled("rm48_tm4c", apps::kCauseRm48LinkLost, 0.2);
}

TEST(LowerBrainSil, BatterySagCutsPowerAndNothingComesBack) {
  Scenario sc = scenario("sensors: {battery: {net2_charge: 0.2}}\n", 8.0);
  sc.battery.net2_capacity_Ah = 0.01;  // a nearly empty pack that sags within seconds
  Simulation sim(sc, quiet());
  LowerBrainSil lb(sim);
  run_for(sim, 8.0);
  const apps::Safety& s = lb.app().safety();
  const double t_off = torque_off_s(s, apps::kCauseLowBattery, apps::SafetyAction::kTorqueOff);
  ASSERT_GT(t_off, 0.5) << "it armed first, then the battery sagged";
  EXPECT_GT(torque_off_s(s, apps::kCauseLowBattery, apps::SafetyAction::kPowerOff), t_off);
  EXPECT_EQ(s.state(), apps::SafetyState::kSafe);
  EXPECT_EQ(lb.app().power_on(), 0);
  EXPECT_NE(lb.ground_station().rx().last_gs.status.power_faults & 0x40, 0);
  RecordProperty("low_battery_torque_off_s", std::to_string(t_off));
}

TEST(LowerBrainSil, SilentServoIsLostWithinNCyclesTheRobotHoldsNoNan) {
  Simulation sim(scenario("faults: {servos: [{id: 7, silent_s: [[3, 100]]}]}\n", 5.0), quiet());
  LowerBrainSil lb(sim);
  run_for(sim, 5.0);
  const apps::Safety& s = lb.app().safety();
  const double t_lost = torque_off_s(s, apps::kCauseServoLost, apps::SafetyAction::kReport);
  const double cycle_s = 1.0 / lb.servo_cycle_hz();
  const int n = lb.app().bus().model().lost_after_misses;
  ASSERT_GT(t_lost, 3.0);
  EXPECT_LE(t_lost - 3.0, (n + 1) * cycle_s + 0.002);
  EXPECT_EQ(lb.app().bus().lost_mask(), 1u << 6);
  EXPECT_EQ(s.state(), apps::SafetyState::kArmed) << "a lost servo does not stop the others";
  EXPECT_EQ(lb.rm48().rx().last_rm48.joint_position_100urad[6], apps::kJointLost);
  EXPECT_GT(sim.world().trunk_pose().translation().z(), 0.12) << "the robot holds its pose";
  for (int k = 0; k < kJointCount; ++k) {
    EXPECT_TRUE(std::isfinite(sim.world().q(k)));
    EXPECT_TRUE(std::isfinite(lb.app().bus().servo(k).position_rad));
  }
  EXPECT_GT(lb.replies_silenced(), 0);
  RecordProperty("servo_lost_after_s", std::to_string(t_lost - 3.0));
}

TEST(LowerBrainSil, NoisyLinksKeepItStandingAndEveryLossIsCounted) {
  std::string f = "faults:\n  links:\n";
  for (const char* l : {"gs_tm4c", "tm4c_gs", "tm4c_rm48", "rm48_tm4c", "servo_bus"}) {
    f += std::string("    - {link: ") + l + ", bit_error_rate: 1.0e-4, drop_rate: 0.01}\n";
  }
  Simulation sim(scenario(f, 6.0), quiet());
  LowerBrainSil lb(sim);
  run_for(sim, 6.0);
  const apps::Safety& s = lb.app().safety();
  EXPECT_EQ(s.state(), apps::SafetyState::kArmed);
  for (int i = 0; i < s.event_count(); ++i) {
    EXPECT_NE(s.event(i).action, apps::SafetyAction::kTorqueOff)
        << apps::safety_cause_name(s.event(i).cause) << " at " << s.event(i).time_us;
  }
  EXPECT_GT(sim.world().trunk_pose().translation().z(), 0.12);
  // The master keeps its pace (its own count over the 5.5 s after the enable); on the wire, a
  // cycle counts only if its SYNC_WRITE and all 16 READs arrived intact (43 % of the 56-byte
  // SYNC_WRITEs lose a byte at 1 % drops), so fewer are seen there.
  EXPECT_GT(lb.app().bus().counters().full_cycles / 5.5, 100.0);
  EXPECT_GT(lb.servo_cycle_hz(), 0.0);
  ::testing::Test::RecordProperty("master_cycles",
                                  static_cast<int>(lb.app().bus().counters().full_cycles));
  ::testing::Test::RecordProperty("intact_cycle_hz", std::to_string(lb.servo_cycle_hz()));
  // Every EXI frame sent is delivered or counted missing by its receiver (a frame still in
  // flight at the end is neither), and the losses are there.
  for (const LinkReport& r : lb.links()) {
    if (r.name == "servo_bus") {
      EXPECT_GT(r.drops + r.crc_errors, 0);
      EXPECT_GT(r.device_crc_errors, 0);
      continue;
    }
    EXPECT_GE(r.sent - (r.packets + r.drops), 0) << r.name;
    EXPECT_LE(r.sent - (r.packets + r.drops), 2) << r.name;
    EXPECT_GT(r.drops, 0) << r.name;
    RecordProperty(r.name + "_missing", static_cast<int>(r.drops));
  }
}

}  // namespace
}  // namespace bluefoot::sim
