// The terrain pipeline per scan: project (pose per beam) -> PCL outlier removal -> recentre the
// map on the trunk -> fuse. Plus the map's outputs: the lcmt_elevation_map message and a PNG.
#pragma once

#include <string>
#include <vector>

#include "bluefoot/lcmt_elevation_map.hpp"
#include "terrain/elevation_map.h"
#include "terrain/pcl_terrain.h"
#include "terrain/scan_projection.h"

namespace bluefoot::upper {

struct TerrainStats {
  ProjectionStats projection;
  FusionStats fusion;
  size_t outliers_removed = 0;
  size_t scans = 0;
};

class TerrainMapper {
 public:
  TerrainMapper(const ProjectionModel& projection, const ElevationMapConfig& map);
  ~TerrainMapper();  ///< out of line: PCL members are destroyed where PCL was compiled
  /// Fuses one scan; `poses` must cover its beams' times.
  void add_scan(const PoseHistory& poses, const ScanView& scan);
  const ElevationMap& map() const { return map_; }
  const TerrainStats& stats() const { return stats_; }
  const std::vector<TerrainPoint>& last_points() const { return kept_; }
  double last_scan_time_s() const { return last_t_; }

 private:
  ProjectionModel projection_;
  ElevationMap map_;
  std::vector<TerrainPoint> points_, kept_;
  Cloud scratch_;
  TerrainStats stats_;
  double last_t_ = 0.0;
};

/// The map as an LCM message (robot time `utime`).
bluefoot::lcmt_elevation_map to_message(const ElevationMap& map, int64_t utime);
/// Writes the map as a colour PNG (height as a colour map, unknown grey, never seen black),
/// x to the right, y up, 4 pixels per cell. False if the file cannot be written.
bool write_map_png(const ElevationMap& map, const std::string& path);

}  // namespace bluefoot::upper
