// The multi-process summary takes each field from the process whose parts computed it; the
// master's bridge crosses each line once.
#include "run/lockstep_sim.h"

#include <gtest/gtest.h>

#include "link/table2_links.h"

namespace bluefoot::sim {
namespace {

using J = nlohmann::ordered_json;

TEST(MergeNodeSummary, TakesWhatTheNodeChangedAndKeepsTheRest) {
  const J master_base = J::parse(R"({"distance_m": 0, "links": {"a": {"bytes": 0, "sent": 0}},
                                     "safety_events": [], "firmware": null})");
  const J master_final = J::parse(R"({"distance_m": 0.5, "links": {"a": {"bytes": 0, "sent": 9}},
                                      "safety_events": [], "firmware": null})");
  const J node_base = master_base;
  const J node_final = J::parse(R"({"distance_m": 0, "links": {"a": {"bytes": 120, "sent": 0}},
      "safety_events": [{"time_s": 1.5, "cause": "watchdog"}], "firmware": {"steps": 3}})");
  std::vector<std::string> conflicts;
  const J m = merge_node_summary(master_final, master_base, node_base, node_final, conflicts);
  EXPECT_TRUE(conflicts.empty());
  EXPECT_EQ(m["distance_m"], 0.5);           // the world's
  EXPECT_EQ(m["links"]["a"]["sent"], 9);     // the ground station's (master)
  EXPECT_EQ(m["links"]["a"]["bytes"], 120);  // the node's
  EXPECT_EQ(m["safety_events"].size(), 1u);
  EXPECT_EQ(m["firmware"]["steps"], 3);
  // Key order stays the master's.
  EXPECT_EQ(m.begin().key(), "distance_m");
}

TEST(MergeNodeSummary, AFieldBothSidesChangedIsAConflict) {
  const J base = J::parse(R"({"x": 1, "y": {"z": 2}})");
  const J master_final = J::parse(R"({"x": 5, "y": {"z": 2}})");
  const J node_final = J::parse(R"({"x": 6, "y": {"z": 3}})");
  std::vector<std::string> conflicts;
  const J m = merge_node_summary(master_final, base, base, node_final, conflicts);
  ASSERT_EQ(conflicts.size(), 1u);
  EXPECT_EQ(conflicts[0], "/x");
  EXPECT_EQ(m["x"], 5);  // kept, and reported
  EXPECT_EQ(m["y"]["z"], 3);
}

TEST(MergeNodeSummary, ANodeThatChangedNothingLeavesTheMastersSummary) {
  const J base = J::parse(R"({"x": 1, "v": null, "a": [1, 2]})");
  const J master_final = J::parse(R"({"x": 4, "v": 2.5, "a": [1, 2, 3]})");
  std::vector<std::string> conflicts;
  EXPECT_EQ(merge_node_summary(master_final, base, base, base, conflicts), master_final);
  EXPECT_TRUE(conflicts.empty());
}

struct Count {
  int n = 0;
  void on(const lcm::ReceiveBuffer*, const std::string&) { ++n; }
};

void handle_all(lcm::LCM& lcm) {
  while (lcm.handleTimeout(0) > 0) {
  }
}

// Two processors joined by two device links, as the RM48 and the ODROID on Table 2's USB-serial
// line (each end made with connect_device()), both nodes: what the ODROID's node publishes goes
// to the log once and is not sent back to the network (the device direction that lists the same
// channel has no device behind it).
TEST(LockstepSimMaster, ADevicePairBetweenTwoNodesCrossesOncePerChannel) {
  RunOptions opt;
  opt.publish = false;
  opt.processor_is_local = [](const std::string& p) { return p != "rm48" && p != "odroid"; };
  Simulation sim(parse_scenario("name: pair\nduration_s: 1\nseed: 1\nterrain: {type: flat}\n"
                                "controller: {type: firmware}\n",
                                "pair.yaml"),
                 opt);
  SilHarness& h = sim.harness();
  const Table2Link& o = table2_link(hal::UartId::kUpperBrain);
  SimProcessor& odroid = h.add_processor("odroid", 10000);
  h.connect_device(o.b_to_a, o.a_to_b, odroid, hal::UartId::kUpperBrain, LineConfig{});
  lcm::LCM net("memq://");
  LockstepSimMaster master(sim, net, {"rm48", "odroid"});
  Count on_net, in_log;
  net.subscribe(o.b_to_a, &Count::on, &on_net);
  sim.lcm().subscribe(o.b_to_a, &Count::on, &in_log);
  const uint8_t byte = 0x5a;
  net.publish(o.b_to_a, &byte, 1);  // the ODROID node's line message
  handle_all(net);
  master.pump_lines(0);  // handed on to the simulator's bus, in its place
  handle_all(sim.lcm());
  handle_all(net);
  EXPECT_EQ(in_log.n, 1);
  EXPECT_EQ(on_net.n, 1);  // only the node's own: nothing echoed back
}

}  // namespace
}  // namespace bluefoot::sim
