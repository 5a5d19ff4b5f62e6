// The lower brain in SIL: the TM4C board runs LowerBrainApp, the servos move only through its
// AX-12 bytes, the ground station and the RM48 stand-in talk EXI on the Table 2 links.
#include "run/lower_brain_sil.h"

#include <gtest/gtest.h>

#include <cmath>

namespace bluefoot::sim {
namespace {

Scenario scenario(const std::string& extra = "", double duration_s = 4.0) {
  Scenario s = parse_scenario(
      "name: lower_brain_sil\nduration_s: " + std::to_string(duration_s) + "\n" + extra,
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
    sim.step();
  }
}

TEST(LowerBrainSil, StandsUpThroughTheWholeChain) {
  Simulation sim(scenario(), quiet());
  LowerBrainSil lb(sim);
  run_for(sim, 4.0);
  EXPECT_EQ(lb.app().safety().state(), apps::SafetyState::kArmed);
  EXPECT_GT(lb.app().bus().counters().full_cycles, 50u);
  // The joints follow the stand controller's pose, delivered as AX-12 goal positions only.
  const StandController pose(bluefoot_default_model(), StandControllerConfig{});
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

}  // namespace
}  // namespace bluefoot::sim
