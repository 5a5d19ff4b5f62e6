// Pose interpolation, scan projection, the elevation map's ring buffer and fusion, the PCL guards.
#include <gtest/gtest.h>

#include <pcl/filters/voxel_grid.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "terrain/elevation_map.h"
#include "terrain/pcl_terrain.h"
#include "terrain/pose_history.h"
#include "terrain/scan_projection.h"
#include "terrain/terrain_mapper.h"

namespace bluefoot::upper {
namespace {

TrunkPose pose_at(double t, double x, double z, double pitch = 0.0) {
  TrunkPose p;
  p.t_s = t;
  p.p_WB_m = Eigen::Vector3d(x, 0.0, z);
  p.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()));
  return p;
}

TEST(PoseHistory, InterpolatesPositionAndOrientation) {
  PoseHistory h(8);
  ASSERT_TRUE(h.add(pose_at(0.0, 0.0, 0.1, 0.0)));
  ASSERT_TRUE(h.add(pose_at(0.01, 0.001, 0.1, 0.02)));
  TrunkPose p;
  ASSERT_TRUE(h.at(0.0025, &p));
  EXPECT_NEAR(p.p_WB_m.x(), 0.00025, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(p.q_WB).angle(), 0.005, 1e-9);
  EXPECT_FALSE(h.at(0.5, &p));                // far past the newest pose
  EXPECT_FALSE(h.add(pose_at(0.005, 0, 0)));  // out of order
  TrunkPose bad = pose_at(0.02, NAN, 0.1);
  EXPECT_FALSE(h.add(bad));
  EXPECT_EQ(h.refused(), 2u);
}

TEST(PoseHistory, RingKeepsTheNewest) {
  PoseHistory h(4);
  for (int k = 0; k < 10; ++k)
    h.add(pose_at(0.01 * k, 0.001 * k, 0.1));
  TrunkPose p;
  EXPECT_FALSE(h.at(0.0, &p));
  ASSERT_TRUE(h.at(0.085, &p));
  EXPECT_NEAR(p.p_WB_m.x(), 0.0085, 1e-12);
  EXPECT_NEAR(h.travel_m(), 0.009, 1e-12);
}

// Ranges that a tilted sensor at a known pose measures to flat ground z = 0.
std::vector<float> flat_ground_ranges(const ProjectionModel& m, const TrunkPose& p, int beams,
                                      double a0, double da) {
  Eigen::Isometry3d T_WB = Eigen::Isometry3d::Identity();
  T_WB.translate(p.p_WB_m);
  T_WB.rotate(p.q_WB);
  const Eigen::Isometry3d T_WS = T_WB * m.T_BS();
  std::vector<float> r(static_cast<size_t>(beams), 0.0f);
  for (int i = 0; i < beams; ++i) {
    const double a = a0 + i * da;
    const Eigen::Vector3d d = T_WS.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
    if (d.z() < -1e-3) {
      const double t = -T_WS.translation().z() / d.z();
      if (t < 3.9)
        r[static_cast<size_t>(i)] = static_cast<float>(t);
    }
  }
  return r;
}

TEST(ScanProjection, FlatGroundProjectsToZeroWithVariances) {
  ProjectionModel m;
  PoseHistory h;
  h.add(pose_at(0.0, 0.0, 0.12, 0.05));
  h.add(pose_at(1.0, 0.0, 0.12, 0.05));
  const auto r = flat_ground_ranges(m, pose_at(0.5, 0, 0.12, 0.05), 682, -2.086, 0.00613);
  ScanView v{r.data(), r.size(), -2.086, 0.00613, 0.5, 0.0};
  std::vector<TerrainPoint> pts;
  const ProjectionStats st = project_scan(m, h, v, &pts);
  ASSERT_GT(st.projected, 300u);
  for (const auto& p : pts) {
    ASSERT_NEAR(p.p_W_m.z(), 0.0f, 2e-6f);
    ASSERT_GT(p.var_z_m2, 0.0f);
  }
  // The variance grows with the lever arm (attitude error).
  EXPECT_GT(pts.front().var_z_m2 + pts.back().var_z_m2, 2.0f * pts[pts.size() / 2].var_z_m2);
}

TEST(ScanProjection, EachBeamUsesThePoseOfItsOwnInstant) {
  // The trunk rises 10 mm during the sweep; with per-beam poses the ground stays at 0, with
  // the pose of the scan's start it would tilt by up to 10 mm.
  ProjectionModel m;
  PoseHistory h;
  const double dt = 0.1 / 1024;
  for (int k = 0; k <= 100; ++k)
    h.add(pose_at(0.001 * k, 0.0, 0.12 + 0.1 * 0.001 * k));
  std::vector<float> r(682);
  for (int i = 0; i < 682; ++i) {
    const auto one =
        flat_ground_ranges(m, pose_at(0, 0, 0.12 + 0.1 * dt * i), 1, -2.086 + 0.00613 * i, 0.0);
    r[static_cast<size_t>(i)] = one[0];
  }
  ScanView v{r.data(), r.size(), -2.086, 0.00613, 0.0, dt};
  std::vector<TerrainPoint> pts;
  project_scan(m, h, v, &pts);
  ASSERT_GT(pts.size(), 300u);
  for (const auto& p : pts)
    ASSERT_NEAR(p.p_W_m.z(), 0.0f, 2e-4f);  // 8-beam pose groups
}

TEST(ElevationMap, ScrollsWithoutCopyingAndKeepsWorldPositions) {
  ElevationMap map;
  map.recentre(0.0, 0.0, 0.0);
  std::vector<TerrainPoint> pts{{Eigen::Vector3f(0.105f, -0.205f, 0.03f), 1e-4f}};
  map.fuse(pts);
  const uint64_t cleared0 = map.cleared_cells();
  map.recentre(0.2, 0.05, 0.0);  // 20 columns and 5 rows scroll in
  EXPECT_EQ(map.cleared_cells() - cleared0, 25u * 150u);
  int i, j;
  ASSERT_TRUE(map.index_of(0.105, -0.205, &i, &j));
  EXPECT_EQ(map.state(i, j), CellState::kObserved);
  EXPECT_FLOAT_EQ(map.cell(i, j).height_m, 0.03f);
  // A cell that scrolled in is never seen, not zero-height.
  ASSERT_TRUE(map.index_of(0.94, 0.7, &i, &j));
  EXPECT_EQ(map.state(i, j), CellState::kNeverSeen);
  // Moving it out of the window and back: forgotten.
  map.recentre(2.0, 0.05, 0.0);
  map.recentre(0.2, 0.05, 0.0);
  ASSERT_TRUE(map.index_of(0.105, -0.205, &i, &j));
  EXPECT_EQ(map.state(i, j), CellState::kNeverSeen);
}

TEST(ElevationMap, KalmanFusionOutliersResetsAndAgeing) {
  ElevationMap map;
  map.recentre(0, 0, 0);
  const Eigen::Vector3f at(0.005f, 0.005f, 0.0f);
  auto point = [&](float z, float var) {
    return std::vector<TerrainPoint>{{Eigen::Vector3f(at.x(), at.y(), z), var}};
  };
  map.fuse(point(0.010f, 1e-4f));
  map.fuse(point(0.020f, 1e-4f));
  int i, j;
  ASSERT_TRUE(map.index_of(at.x(), at.y(), &i, &j));
  EXPECT_NEAR(map.cell(i, j).height_m, 0.015, 1e-6);
  EXPECT_NEAR(map.variance(i, j), 5e-5, 1e-9);
  // 0.3 m away at sigma ~1 cm: an outlier, rejected, and the cell is "unknown" meanwhile.
  const FusionStats s = map.fuse(point(0.3f, 1e-4f));
  EXPECT_EQ(s.rejected, 1u);
  EXPECT_NEAR(map.cell(i, j).height_m, 0.015, 1e-6);
  EXPECT_EQ(map.state(i, j), CellState::kUnknown);
  for (int k = 0; k < 3; ++k)
    map.fuse(point(0.3f, 1e-4f));
  EXPECT_NEAR(map.cell(i, j).height_m, 0.3, 1e-6);  // persistent: the ground changed
  EXPECT_EQ(map.state(i, j), CellState::kObserved);
  // Walking 30 m without seeing the cell again: its variance grows past the limit.
  map.recentre(0, 0, 30.0);
  EXPECT_EQ(map.state(i, j), CellState::kUnknown);
  // NaN never enters.
  EXPECT_EQ(map.fuse(point(NAN, 1e-4f)).non_finite, 1u);
}

TEST(PclTerrain, VoxelFilterGuardSplitsWhatPclWouldRefuse) {
  Cloud c;
  for (int k = 0; k < 2000; ++k) {
    c.push_back(pcl::PointXYZ(static_cast<float>(k % 100) * 0.0002f, 0.0f, 0.0f));
  }
  c.push_back(pcl::PointXYZ(3000.0f, 3000.0f, 50.0f));  // one far point: 3e6 x 3e6 x 5e4 voxels
  c.push_back(pcl::PointXYZ(NAN, 0.0f, 0.0f));
  ASSERT_TRUE(
      voxel_index_overflows(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(3000, 3000, 50), 0.001f));
  // Plain PCL gives the input back unfiltered here.
  pcl::VoxelGrid<pcl::PointXYZ> vg;
  Cloud plain;
  Cloud::Ptr cp(new Cloud(c));
  cp->is_dense = false;
  vg.setInputCloud(cp);
  vg.setLeafSize(0.001f, 0.001f, 0.001f);
  vg.filter(plain);
  EXPECT_GT(plain.size(), 1000u);
  Cloud out;
  const size_t parts = safe_voxel_filter(c, 0.001f, &out);
  EXPECT_GT(parts, 1u);
  EXPECT_EQ(out.size(), 21u);  // 20 voxels of 1 mm along the 20 mm line + the far point
}

TEST(PclTerrain, VoxelGuardCatchesTheOverflowPclsOwnCheckMisses) {
  // Leaf 1 m, 0.5 .. 1290.4 m per axis: PCL checks trunc(1289.9) + 1 = 1290 voxels per axis
  // (1290^3 < INT32_MAX) but lays out floor(1290.4) - floor(0.5) + 1 = 1291 (1291^3 > INT32_MAX).
  const Eigen::Vector3f lo(0.5f, 0.5f, 0.5f), hi(1290.4f, 1290.4f, 1290.4f);
  ASSERT_LT(std::pow(std::trunc(1290.4 - 0.5) + 1.0, 3.0), 2147483647.0);
  EXPECT_TRUE(voxel_index_overflows(lo, hi, 1.0f));
  Cloud c;
  c.push_back(pcl::PointXYZ(lo.x(), lo.y(), lo.z()));
  c.push_back(pcl::PointXYZ(0.7f, 0.6f, 0.9f));  // the same voxel as the first
  c.push_back(pcl::PointXYZ(hi.x(), hi.y(), hi.z()));
  Cloud out;
  EXPECT_GT(safe_voxel_filter(c, 1.0f, &out), 1u);
  ASSERT_EQ(out.size(), 2u);
  std::sort(out.points.begin(), out.points.end(),
            [](const pcl::PointXYZ& a, const pcl::PointXYZ& b) { return a.x < b.x; });
  EXPECT_NEAR(out.points[0].x, 0.6f, 1e-5f);  // the centroid of the two in voxel (0, 0, 0)
  EXPECT_NEAR(out.points[1].z, 1290.4f, 1e-3f);
}

TEST(PclTerrain, VoxelGuardMovesACloudFarFromTheOriginBeforePclSeesIt) {
  // 30 km from the origin at a 10 um leaf: floor(x / leaf) = 3e9 does not fit PCL's int (and is
  // far past float's exact integers), though the extent (0.4 m = 40 000 voxels) is small.
  Cloud c;
  for (int k = 0; k < 100; ++k) {
    c.push_back(pcl::PointXYZ(30000.0f + 0.00390625f * static_cast<float>(k), 0.0f, 0.0f));
  }
  const Eigen::Vector3f lo(30000.0f, 0.0f, 0.0f), hi(30000.4f, 0.0f, 0.0f);
  EXPECT_TRUE(voxel_index_overflows(lo, hi, 1e-5f));
  EXPECT_FALSE(voxel_index_overflows(lo - lo, hi - lo, 1e-5f));
  Cloud out;
  EXPECT_EQ(safe_voxel_filter(c, 1e-5f, &out), 1u);  // one part, shifted
  ASSERT_EQ(out.size(), 100u);                       // every point its own voxel
  std::sort(out.points.begin(), out.points.end(),
            [](const pcl::PointXYZ& a, const pcl::PointXYZ& b) { return a.x < b.x; });
  for (size_t k = 0; k < 100; ++k) {
    EXPECT_NEAR(out.points[k].x, c.points[k].x, 0.002f) << k;  // float's step at 30 km
  }
}

TEST(PclTerrain, VoxelGuardSplitsALineLongerThanFloatsExactIndices) {
  // 20 km along x at 1 mm: 2e7 voxels on one axis (within int, beyond float's 2^24 = 1.7e7).
  Cloud c;
  for (int k = 0; k <= 20; ++k) {
    c.push_back(pcl::PointXYZ(1000.0f * static_cast<float>(k), 0.0f, 0.0f));
  }
  EXPECT_TRUE(voxel_index_overflows(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(20000, 0, 0), 1e-3f));
  Cloud out;
  EXPECT_GT(safe_voxel_filter(c, 1e-3f, &out), 1u);
  ASSERT_EQ(out.size(), 21u);
  std::sort(out.points.begin(), out.points.end(),
            [](const pcl::PointXYZ& a, const pcl::PointXYZ& b) { return a.x < b.x; });
  for (size_t k = 0; k <= 20; ++k) {
    EXPECT_NEAR(out.points[k].x, c.points[k].x, 0.002f) << k;
  }
}

TEST(PclTerrain, VoxelGuardGivesPclsResultWherePclWorks) {
  Cloud c;
  for (int k = 0; k < 5000; ++k) {
    c.push_back(pcl::PointXYZ(0.001f * static_cast<float>((k * 7919) % 1000),
                              0.001f * static_cast<float>((k * 104729) % 1000),
                              0.0005f * static_cast<float>(k % 97)));
  }
  pcl::VoxelGrid<pcl::PointXYZ> vg;
  vg.setInputCloud(Cloud::Ptr(new Cloud(c)));
  vg.setLeafSize(0.02f, 0.02f, 0.02f);
  Cloud plain, guarded;
  vg.filter(plain);
  EXPECT_EQ(safe_voxel_filter(c, 0.02f, &guarded), 1u);
  EXPECT_EQ(guarded.size(), plain.size());
}

TEST(PclTerrain, OutlierRemovalDropsAnIsolatedPoint) {
  std::vector<TerrainPoint> pts;
  for (int k = 0; k < 200; ++k) {
    pts.push_back({Eigen::Vector3f(0.3f, -0.5f + 0.005f * static_cast<float>(k), 0.0f), 1e-4f});
  }
  pts[100].p_W_m.z() = 0.25f;  // a mixed pixel in mid-air
  std::vector<TerrainPoint> kept;
  Cloud scratch;
  remove_scan_outliers(pts, &kept, &scratch);
  EXPECT_EQ(kept.size(), 199u);
  for (const auto& p : kept)
    EXPECT_LT(p.p_W_m.z(), 0.1f);
}

TEST(PclTerrain, PlanesOfAStaircaseMap) {
  ElevationMap map;
  map.recentre(0.5, 0.0, 0.0);
  std::vector<TerrainPoint> pts;
  for (int i = 0; i < 150; ++i) {
    for (int j = 0; j < 150; ++j) {
      const float x = static_cast<float>(map.origin_x_m() + (i + 0.5) * 0.01);
      const float y = static_cast<float>(map.origin_y_m() + (j + 0.5) * 0.01);
      const float z = x < 0.3f ? 0.0f : x < 0.45f ? 0.02f : x < 0.6f ? 0.04f : 0.06f;
      pts.push_back({Eigen::Vector3f(x, y, z), 1e-5f});
    }
  }
  map.fuse(pts);
  const auto planes = segment_planes(map);
  ASSERT_EQ(planes.size(), 4u);
  for (size_t k = 0; k < 4; ++k)
    EXPECT_NEAR(planes[k].height_m, 0.02 * static_cast<double>(k), 1e-4);
  EXPECT_NEAR(planes[1].x_min_m, 0.305, 1e-3);
}

TEST(TerrainMapper, MessageAndPng) {
  TerrainMapper tm(ProjectionModel{}, ElevationMapConfig{});
  PoseHistory h;
  h.add(pose_at(0.0, 0.0, 0.12));
  h.add(pose_at(0.2, 0.0, 0.12));
  const auto r = flat_ground_ranges(ProjectionModel{}, pose_at(0.1, 0, 0.12), 682, -2.086, 0.00613);
  tm.add_scan(h, ScanView{r.data(), r.size(), -2.086, 0.00613, 0.1, 0.0});
  const auto m = to_message(tm.map(), 100000);
  EXPECT_EQ(m.num_cells, 22500);
  int observed = 0, never = 0;
  for (int8_t s : m.state) {
    observed += s == 1;
    never += s == 0;
  }
  EXPECT_GT(observed, 100);
  EXPECT_GT(never, 20000);
  const std::string png = ::testing::TempDir() + "/map.png";
  EXPECT_TRUE(write_map_png(tm.map(), png));
  EXPECT_FALSE(write_map_png(tm.map(), "/nonexistent/dir/map.png"));
}

}  // namespace
}  // namespace bluefoot::upper
