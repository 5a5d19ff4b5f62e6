// Terrain of a scenario as ODE geoms: flat ground, a slope, a step, stairs, a seeded rough
// heightfield, plus box obstacles. Also answers "how high is the ground here" for the metrics.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <ode/ode.h>

#include <Eigen/Geometry>

namespace bluefoot::sim {

struct TerrainConfig {
  enum class Type { kFlat, kSlope, kStep, kStairs, kHeightfield };
  Type type = Type::kFlat;
  double slope_rad = 0.0;             ///< slope: rises along +x, rad
  double step_height_m = 0.03;        ///< step: height of the raised ground
  double step_distance_m = 0.3;       ///< step / stairs: where they start along +x, m
  int stairs_count = 3;               ///< stairs: number of steps
  double stairs_rise_m = 0.02;        ///< stairs: height of each step, m
  double stairs_run_m = 0.15;         ///< stairs: depth of each step, m
  double field_size_m = 4.0;          ///< heightfield: side of the square patch, m
  double field_resolution_m = 0.05;   ///< heightfield: sample spacing, m
  double field_amplitude_m = 0.01;    ///< heightfield: largest deviation from z = 0, m
  double field_flat_radius_m = 0.25;  ///< heightfield: flat disc around the start, m
  uint64_t seed = 1;                  ///< heightfield samples
};

struct BoxObstacle {
  double size_m[3] = {0.1, 0.1, 0.1};
  double position_m[3] = {0.5, 0.0, 0.05};  ///< centre, world frame
  double yaw_rad = 0.0;
};

std::string terrain_type_name(TerrainConfig::Type t);

/// The terrain geoms, owned (destroyed with the object).
class Terrain {
 public:
  Terrain(dSpaceID space, const TerrainConfig& config, const std::vector<BoxObstacle>& boxes);
  ~Terrain();
  Terrain(const Terrain&) = delete;
  Terrain& operator=(const Terrain&) = delete;

  /// Ground height below (x, y) without obstacles, m.
  double height_at(double x_m, double y_m) const;
  /// Orientation of the ground plane at the start (identity except on a slope).
  Eigen::Matrix3d base_rotation() const;
  const TerrainConfig& config() const { return config_; }
  const std::vector<dGeomID>& geoms() const { return geoms_; }

 private:
  double field_sample(int ix, int iz) const;

  TerrainConfig config_;
  std::vector<dGeomID> geoms_;
  dHeightfieldDataID field_data_ = nullptr;
  std::vector<double> field_;  // samples, row-major over (z, x) as ODE stores them
  int field_n_ = 0;
};

}  // namespace bluefoot::sim
