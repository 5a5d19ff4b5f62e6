// The multi-process summary takes each field from the process whose parts computed it.
#include "run/lockstep_sim.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace bluefoot::sim
