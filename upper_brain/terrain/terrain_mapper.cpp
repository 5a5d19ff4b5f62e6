#include "terrain/terrain_mapper.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace bluefoot::upper {

TerrainMapper::TerrainMapper(const ProjectionModel& projection, const ElevationMapConfig& map)
    : projection_(projection), map_(map) {
  points_.reserve(2048);
  kept_.reserve(2048);
}

TerrainMapper::~TerrainMapper() = default;

void TerrainMapper::add_scan(const PoseHistory& poses, const ScanView& scan) {
  const ProjectionStats ps = project_scan(projection_, poses, scan, &points_);
  remove_scan_outliers(points_, &kept_, &scratch_);
  stats_.outliers_removed += points_.size() - kept_.size();
  if (poses.size() > 0) {
    const TrunkPose& p = poses.latest();
    map_.recentre(p.p_WB_m.x(), p.p_WB_m.y(), poses.travel_m());
  }
  const FusionStats fs = map_.fuse(kept_);
  stats_.projection.projected += ps.projected;
  stats_.projection.no_return += ps.no_return;
  stats_.projection.no_pose += ps.no_pose;
  stats_.projection.self_hits += ps.self_hits;
  stats_.fusion.fused += fs.fused;
  stats_.fusion.outside += fs.outside;
  stats_.fusion.rejected += fs.rejected;
  stats_.fusion.resets += fs.resets;
  stats_.fusion.non_finite += fs.non_finite;
  ++stats_.scans;
  last_t_ = scan.t_first_beam_s;
}

bluefoot::lcmt_elevation_map to_message(const ElevationMap& map, int64_t utime) {
  bluefoot::lcmt_elevation_map m;
  m.utime = utime;
  m.origin_x_m = static_cast<float>(map.origin_x_m());
  m.origin_y_m = static_cast<float>(map.origin_y_m());
  m.resolution_m = static_cast<float>(map.resolution_m());
  m.nx = m.ny = map.cells();
  m.num_cells = m.nx * m.ny;
  m.height_m.assign(static_cast<size_t>(m.num_cells), 0.0f);
  m.variance_m2.assign(static_cast<size_t>(m.num_cells), 0.0f);
  m.state.assign(static_cast<size_t>(m.num_cells), 0);
  for (int i = 0; i < map.cells(); ++i) {
    for (int j = 0; j < map.cells(); ++j) {
      const size_t k = static_cast<size_t>(i * m.ny + j);
      const CellState s = map.state(i, j);
      m.state[k] = static_cast<int8_t>(s);
      if (s == CellState::kObserved) {
        m.height_m[k] = map.cell(i, j).height_m;
        m.variance_m2[k] = static_cast<float>(map.variance(i, j));
      }
    }
  }
  return m;
}

bool write_map_png(const ElevationMap& map, const std::string& path) {
  const int n = map.cells();
  float lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (map.state(i, j) == CellState::kObserved) {
        lo = std::min(lo, map.cell(i, j).height_m);
        hi = std::max(hi, map.cell(i, j).height_m);
      }
    }
  }
  const float span = hi > lo ? hi - lo : 1.0f;
  cv::Mat grey(n, n, CV_8UC1, cv::Scalar(0));
  cv::Mat mask(n, n, CV_8UC1, cv::Scalar(0));
  cv::Mat unknown(n, n, CV_8UC1, cv::Scalar(0));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const int row = n - 1 - j;  // y up
      const CellState s = map.state(i, j);
      if (s == CellState::kObserved) {
        grey.at<uint8_t>(row, i) =
            static_cast<uint8_t>(std::lround(255.0f * (map.cell(i, j).height_m - lo) / span));
        mask.at<uint8_t>(row, i) = 255;
      } else if (s == CellState::kUnknown) {
        unknown.at<uint8_t>(row, i) = 255;
      }
    }
  }
  cv::Mat colour;
  cv::applyColorMap(grey, colour, cv::COLORMAP_VIRIDIS);
  cv::Mat img(n, n, CV_8UC3, cv::Scalar(0, 0, 0));
  colour.copyTo(img, mask);
  img.setTo(cv::Scalar(128, 128, 128), unknown);
  cv::Mat big;
  cv::resize(img, big, cv::Size(4 * n, 4 * n), 0, 0, cv::INTER_NEAREST);
  return cv::imwrite(path, big);
}

}  // namespace bluefoot::upper
