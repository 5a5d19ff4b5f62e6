// The grid search of the navigation metrics and the random box worlds (free_path.h,
// random_boxes.h), and the scenario keys goal and random_boxes.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario/free_path.h"
#include "scenario/random_boxes.h"
#include "scenario/scenario.h"

namespace bluefoot::sim {
namespace {

BoxObstacle box(double x, double y, double sx, double sy) {
  BoxObstacle b;
  b.position_m[0] = x;
  b.position_m[1] = y;
  b.size_m[0] = sx;
  b.size_m[1] = sy;
  return b;
}

TEST(FreePath, StraightLineInFreeSpaceIsItsLength) {
  const FreePath p = shortest_free_path({}, {0, 0}, {2.0, 0.7}, FreePathConfig{});
  ASSERT_TRUE(p.found);
  EXPECT_NEAR(p.length_m, std::hypot(2.0, 0.7), 0.01);
}

TEST(FreePath, GoesAroundAWallByTheInflatedCorner) {
  FreePathConfig c;
  c.footprint_radius_m = 0.1;
  // A wall from y = -1.5 to 0.5 at x = 1: around its top end, which grows by 0.1 m.
  const FreePath p = shortest_free_path({box(1.0, -0.5, 0.1, 2.0)}, {0, 0}, {2, 0}, c);
  ASSERT_TRUE(p.found);
  const double corner_y = 0.5 + 0.1;
  const double ideal = 2.0 * std::hypot(1.0 - 0.05, corner_y) + 0.1;  // two legs and the top
  EXPECT_GT(p.length_m, ideal - 0.02);
  EXPECT_LT(p.length_m, ideal + 0.08);
}

TEST(FreePath, NoPathThroughAGapNarrowerThanTheFootprint) {
  FreePathConfig c;
  c.footprint_radius_m = 0.16;
  c.min_m = {-0.5, -1.0};
  c.max_m = {2.5, 1.0};
  // Walls from the area's edges leave a 0.25 m gap: narrower than 2 x 0.16 m.
  const std::vector<BoxObstacle> walls = {box(1.0, 0.5625, 0.1, 0.875),
                                          box(1.0, -0.5625, 0.1, 0.875)};
  EXPECT_FALSE(shortest_free_path(walls, {0, 0}, {2, 0}, c).found);
  c.footprint_radius_m = 0.10;  // a smaller robot passes
  EXPECT_TRUE(shortest_free_path(walls, {0, 0}, {2, 0}, c).found);
}

TEST(RandomBoxes, SeededWalkableAndClearOfTheEnds) {
  RandomBoxesConfig c;
  c.count = 5;  // as nav_random (each box costs a path search: slow under ASan)
  const Eigen::Vector2d start(0, 0), goal(2.2, 0);
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const std::vector<BoxObstacle> a = random_boxes(c, seed, start, goal, {});
    const std::vector<BoxObstacle> b = random_boxes(c, seed, start, goal, {});
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].position_m[0], b[k].position_m[0]);
      EXPECT_GE(box_distance_m(a[k], start), c.clearance_m);
      EXPECT_GE(box_distance_m(a[k], goal), c.clearance_m);
    }
    FreePathConfig fp;
    fp.footprint_radius_m = c.footprint_radius_m + c.gap_margin_m;
    fp.min_m = {-0.6, -1.5};
    fp.max_m = {2.8, 1.5};
    fp.cell_m = 0.04;
    EXPECT_TRUE(shortest_free_path(a, start, goal, fp).found) << "seed " << seed;
  }
  EXPECT_NE(random_boxes(c, 1, start, goal, {})[0].position_m[0],
            random_boxes(c, 2, start, goal, {})[0].position_m[0]);
}

TEST(ScenarioGoal, ParsedAndRangeChecked) {
  const Scenario s = parse_scenario(
      "goal: {position_m: [2.0, -0.5]}\nrandom_boxes: {count: 3, area_min_m: [0.5, -1], "
      "area_max_m: [1.5, 1]}\n",
      "t");
  ASSERT_TRUE(s.goal_xy_m.has_value());
  EXPECT_EQ(s.goal_xy_m->y(), -0.5);
  EXPECT_EQ(s.random_boxes.count, 3);
  EXPECT_FALSE(parse_scenario("name: x\n", "t").goal_xy_m.has_value());
  EXPECT_THROW(parse_scenario("goal: {position_m: [2.0]}\n", "t"), ScenarioError);
  EXPECT_THROW(parse_scenario("goal: {position_m: [200.0, 0]}\n", "t"), ScenarioError);
  EXPECT_THROW(parse_scenario("goal: {position: [2.0, 0]}\n", "t"), ScenarioError);
  EXPECT_THROW(parse_scenario("random_boxes: {count: 3}\n", "t"), ScenarioError);  // no goal
  EXPECT_THROW(parse_scenario("goal: {position_m: [2, 0]}\nrandom_boxes: {count: 3, "
                              "area_min_m: [1, 0], area_max_m: [0, 1]}\n",
                              "t"),
               ScenarioError);
}

}  // namespace
}  // namespace bluefoot::sim
