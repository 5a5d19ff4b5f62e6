// Foothold cost on synthetic maps; the potential field driving a unicycle through 2D worlds that
// provoke its classic failures (the robot's LIDAR is simulated by ray casting line segments).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "nav/foothold_cost.h"
#include "nav/grid_planner.h"
#include "nav/potential_field.h"

namespace bluefoot::upper {
namespace {

ElevationMap stairs_map() {
  ElevationMap map;
  map.recentre(0.45, 0.0, 0.0);
  std::vector<TerrainPoint> pts;
  for (int i = 0; i < 150; ++i) {
    for (int j = 0; j < 150; ++j) {
      const float x = static_cast<float>(map.origin_x_m() + (i + 0.5) * 0.01);
      const float y = static_cast<float>(map.origin_y_m() + (j + 0.5) * 0.01);
      if (x > 0.9f && y > 0.3f)
        continue;  // never seen
      const float z = x < 0.3f ? 0.0f : x < 0.45f ? 0.02f : 0.04f;
      pts.push_back({Eigen::Vector3f(x, y, z), 1e-6f});
    }
  }
  map.fuse(pts);
  return map;
}

TEST(FootholdCost, FlatIsCheapEdgesAndUnseenAreNot) {
  const ElevationMap map = stairs_map();
  FootholdModel m;
  const FootholdCost flat = foothold_cost(map, m, 0.105, 0.0, 0.0);
  ASSERT_TRUE(flat.valid);
  EXPECT_NEAR(flat.slope_rad, 0.0, 1e-6);
  EXPECT_NEAR(flat.roughness_m, 0.0, 1e-6);
  EXPECT_NEAR(flat.cost, 0.0, 1e-6);
  // On the edge at x = 0.30: not valid (the window straddles the 2 cm step).
  EXPECT_FALSE(foothold_cost(map, m, 0.30, 0.0, 0.0).valid);
  // 2 cm from the edge: valid but dearer than the middle of the tread.
  const FootholdCost near = foothold_cost(map, m, 0.325, 0.0, 0.02);
  const FootholdCost mid = foothold_cost(map, m, 0.375, 0.0, 0.02);
  ASSERT_TRUE(near.valid && mid.valid);
  EXPECT_GT(near.cost, mid.cost);
  EXPECT_NEAR(mid.step_m, 0.0, 1e-6);
  EXPECT_NEAR(foothold_cost(map, m, 0.375, 0.0, 0.0).step_m, 0.02, 1e-6);
  // Never seen: no foothold, nothing guessed.
  EXPECT_FALSE(foothold_cost(map, m, 1.0, 0.5, 0.04).valid);
}

TEST(FootholdCost, BestFootholdMovesOffTheEdge) {
  const ElevationMap map = stairs_map();
  FootholdModel m;
  const Foothold f = best_foothold(map, m, 0.30, 0.0, 0.02);
  ASSERT_TRUE(f.found);
  EXPECT_GT(std::abs(f.x_m - 0.30), 0.015);  // away from the riser
  EXPECT_GT(f.cost.edge_distance_m, m.foot_radius_m);
  EXPECT_NEAR(f.z_m, 0.02, 1e-6);  // on the tread it was asked for (reference 2 cm)
}

// ---- potential field in a 2D world ----
struct Segment {
  Eigen::Vector2d a, b;
};

std::vector<Eigen::Vector2d> lidar(const std::vector<Segment>& world, const Eigen::Vector2d& p,
                                   double yaw) {
  std::vector<Eigen::Vector2d> pts;
  for (int k = 0; k < 360; ++k) {
    const double a = yaw + k * M_PI / 180.0;
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    double best = 4.0;
    for (const Segment& s : world) {
      const Eigen::Vector2d e = s.b - s.a;
      const double den = d.x() * e.y() - d.y() * e.x();
      if (std::abs(den) < 1e-12)
        continue;
      const Eigen::Vector2d w = s.a - p;
      const double t = (w.x() * e.y() - w.y() * e.x()) / den;
      const double u = (w.x() * d.y() - w.y() * d.x()) / den;
      if (t > 0 && u >= 0 && u <= 1)
        best = std::min(best, t);
    }
    if (best < 4.0) {
      const double ra = k * M_PI / 180.0;
      pts.emplace_back(best * std::cos(ra), best * std::sin(ra));  // robot frame
    }
  }
  return pts;
}

struct RunResult {
  bool reached = false;
  double min_clearance = 1e9;
  int turn_sign_changes = 0;
  double time_s = 0.0;
};

double clearance(const std::vector<Segment>& world, const Eigen::Vector2d& p) {
  double c = 1e9;
  for (const Segment& s : world) {
    const Eigen::Vector2d e = s.b - s.a;
    const double u = std::clamp((p - s.a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    c = std::min(c, (s.a + u * e - p).norm());
  }
  return c;
}

RunResult drive(const std::vector<Segment>& world, Eigen::Vector2d p, double yaw,
                const Eigen::Vector2d& goal_W, double max_s) {
  PotentialField pf;
  RunResult r;
  const double dt = 0.1;
  double last_turn = 0.0;
  for (double t = 0; t < max_s; t += dt) {
    const Eigen::Rotation2Dd R(yaw);
    const NavCommand c = pf.update(R.inverse() * (goal_W - p), lidar(world, p, yaw), dt);
    if (c.at_goal) {
      r.reached = true;
      r.time_s = t;
      return r;
    }
    if (c.turn_radps * last_turn < 0 && std::abs(c.turn_radps) > 0.05)
      ++r.turn_sign_changes;
    if (std::abs(c.turn_radps) > 0.05)
      last_turn = c.turn_radps;
    yaw += c.turn_radps * dt;
    p += c.forward_mps * dt * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
    r.min_clearance = std::min(r.min_clearance, clearance(world, p));
  }
  return r;
}

Segment seg(double ax, double ay, double bx, double by) {
  return {Eigen::Vector2d(ax, ay), Eigen::Vector2d(bx, by)};
}

TEST(PotentialField, ReachesAGoalInFreeSpaceWithoutWobbling) {
  const RunResult r = drive({}, {0, 0}, 1.0, {2.0, 0.5}, 60);
  EXPECT_TRUE(r.reached);
  EXPECT_LE(r.turn_sign_changes, 1);
}

TEST(PotentialField, GoalNearAnObstacleIsStillReached) {
  // Wall 0.2 m behind the goal (GNRON): a plain field would stop short.
  const std::vector<Segment> w{seg(2.0, -1.0, 2.0, 1.0)};
  const RunResult r = drive(w, {0, 0}, 0, {1.8, 0.0}, 80);
  EXPECT_TRUE(r.reached);
  EXPECT_GT(r.min_clearance, 0.08);
}

TEST(PotentialField, PassesANarrowGap) {
  // Two walls leave a 0.5 m gap (the robot is ~0.24 m wide).
  const std::vector<Segment> w{seg(1.0, 0.25, 1.0, 2.0), seg(1.0, -0.25, 1.0, -2.0)};
  const RunResult r = drive(w, {0, 0}, 0, {2.0, 0.0}, 80);
  EXPECT_TRUE(r.reached);
  EXPECT_GT(r.min_clearance, 0.1);
  EXPECT_LE(r.turn_sign_changes, 4);
}

TEST(PotentialField, EscapesALocalMinimum) {
  // A U-shaped trap opening toward the robot, goal behind it.
  const std::vector<Segment> w{seg(1.0, -0.6, 1.0, 0.6), seg(1.0, 0.6, 0.4, 0.6),
                               seg(1.0, -0.6, 0.4, -0.6)};
  const RunResult r = drive(w, {0, 0.05}, 0, {2.0, 0.0}, 300);
  EXPECT_TRUE(r.reached);
  EXPECT_GT(r.min_clearance, 0.05);
}

TEST(PotentialField, NonFiniteInputStandsStill) {
  PotentialField pf;
  const NavCommand c = pf.update(Eigen::Vector2d(NAN, 0), {}, 0.1);
  EXPECT_EQ(c.forward_mps, 0.0);
  EXPECT_EQ(c.turn_radps, 0.0);
  std::vector<Eigen::Vector2d> bad{Eigen::Vector2d(NAN, 1)};
  const NavCommand d = pf.update(Eigen::Vector2d(1, 0), bad, 0.1);
  EXPECT_TRUE(std::isfinite(d.forward_mps) && std::isfinite(d.turn_radps));
}

}  // namespace
}  // namespace bluefoot::upper

namespace bluefoot::upper {
namespace {

// A wall of obstacle cells 0.6 m ahead seen in the map: the planner routes around its end.
TEST(GridPlanner, RoutesAroundASeenWallAndForgetsItWhenSeenFree) {
  ElevationMap map;
  map.recentre(0.5, 0.0, 0.0);
  std::vector<TerrainPoint> pts;
  for (int i = 0; i < 150; ++i) {
    for (int j = 0; j < 150; ++j) {
      const float x = static_cast<float>(map.origin_x_m() + (i + 0.5) * 0.01);
      const float y = static_cast<float>(map.origin_y_m() + (j + 0.5) * 0.01);
      const bool wall = x > 0.55f && x < 0.65f && y > -0.5f && y < 0.3f;
      pts.push_back({Eigen::Vector3f(x, y, wall ? 0.2f : 0.0f), 1e-6f});
    }
  }
  map.fuse(pts);
  GridPlanner planner;
  planner.update(map, 0.0);
  planner.update(map, 0.0);  // two sightings make a cell occupied
  EXPECT_TRUE(planner.occupied({0.6, 0.0}));
  EXPECT_FALSE(planner.occupied({0.3, 0.0}));
  const PlanResult p = planner.plan({0.0, 0.0}, {1.2, 0.0});
  ASSERT_TRUE(p.found);
  EXPECT_FALSE(p.carrot_is_goal);
  EXPECT_GT(p.carrot.y(), 0.05);  // toward the wall's open end (y > 0.3 + footprint)
  EXPECT_GT(p.length_m, 1.3);     // longer than the straight 1.2 m
  // Seen as ground again (the box was moved): the memory clears and the way is straight.
  for (TerrainPoint& t : pts)
    t.p_W_m.z() = 0.0f;
  ElevationMap flat;
  flat.recentre(0.5, 0.0, 0.0);
  flat.fuse(pts);
  for (int k = 0; k < 3; ++k)
    planner.update(flat, 0.0);
  EXPECT_FALSE(planner.occupied({0.6, 0.0}));
  const PlanResult q = planner.plan({0.0, 0.0}, {1.2, 0.0});
  ASSERT_TRUE(q.found);
  EXPECT_NEAR(q.length_m, 1.2, 0.06);
  // Outside the memory, or a non-finite goal: no plan, never a crash.
  EXPECT_FALSE(planner.plan({0.0, 0.0}, {100.0, 0.0}).found);
  EXPECT_FALSE(planner.plan({0.0, 0.0}, {NAN, 0.0}).found);
}

}  // namespace
}  // namespace bluefoot::upper
