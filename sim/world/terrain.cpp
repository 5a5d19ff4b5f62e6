#include "world/terrain.h"

#include <algorithm>
#include <cmath>

#include "support/rng.h"

namespace bluefoot::sim {

std::string terrain_type_name(TerrainConfig::Type t) {
  switch (t) {
    case TerrainConfig::Type::kFlat:
      return "flat";
    case TerrainConfig::Type::kSlope:
      return "slope";
    case TerrainConfig::Type::kStep:
      return "step";
    case TerrainConfig::Type::kStairs:
      return "stairs";
    case TerrainConfig::Type::kHeightfield:
      return "heightfield";
  }
  return "?";
}

namespace {
dGeomID add_box(dSpaceID space, double sx, double sy, double sz, double x, double y, double z,
                double yaw) {
  dGeomID g = dCreateBox(space, sx, sy, sz);
  dGeomSetPosition(g, x, y, z);
  dMatrix3 R;
  dRFromAxisAndAngle(R, 0, 0, 1, yaw);
  dGeomSetRotation(g, R);
  return g;
}
constexpr double kFar_m = 20.0;  // extent of steps and stairs along +x and across y
}  // namespace

Terrain::Terrain(dSpaceID space, const TerrainConfig& config, const std::vector<BoxObstacle>& boxes)
    : config_(config) {
  using T = TerrainConfig::Type;
  switch (config_.type) {
    case T::kSlope: {
      // The plane z = x tan(a): normal (-sin a, 0, cos a) through the origin.
      geoms_.push_back(
          dCreatePlane(space, -std::sin(config_.slope_rad), 0.0, std::cos(config_.slope_rad), 0.0));
      break;
    }
    case T::kHeightfield: {
      field_n_ = std::max(
          2, static_cast<int>(std::lround(config_.field_size_m / config_.field_resolution_m)) + 1);
      field_.assign(static_cast<size_t>(field_n_ * field_n_), 0.0);
      Rng rng(config_.seed);
      const double half = 0.5 * config_.field_size_m;
      const double step = config_.field_size_m / (field_n_ - 1);
      for (int iz = 0; iz < field_n_; ++iz) {
        for (int ix = 0; ix < field_n_; ++ix) {
          const double x = -half + ix * step;
          const double y = half - iz * step;  // local z maps to world -y (rotation below)
          double h = (2.0 * rng.uniform() - 1.0) * config_.field_amplitude_m;
          if (std::hypot(x, y) < config_.field_flat_radius_m) {
            h = 0.0;
          }
          field_[static_cast<size_t>(iz * field_n_ + ix)] = h;
        }
      }
      field_data_ = dGeomHeightfieldDataCreate();
      dGeomHeightfieldDataBuildDouble(field_data_, field_.data(), 0, config_.field_size_m,
                                      config_.field_size_m, field_n_, field_n_, 1.0, 0.0, 0.05, 0);
      dGeomHeightfieldDataSetBounds(field_data_, -config_.field_amplitude_m - 0.01,
                                    config_.field_amplitude_m + 0.01);
      dGeomID g = dCreateHeightfield(space, field_data_, 1);
      // ODE's heightfield is y-up; turn it so its y is world z.
      dMatrix3 R;
      dRFromAxisAndAngle(R, 1, 0, 0, M_PI / 2);
      dGeomSetRotation(g, R);
      geoms_.push_back(g);
      // Beyond the patch, flat ground slightly below (so the robot never falls through).
      geoms_.push_back(dCreatePlane(space, 0, 0, 1, -config_.field_amplitude_m - 0.005));
      break;
    }
    default:
      geoms_.push_back(dCreatePlane(space, 0, 0, 1, 0));
      break;
  }
  if (config_.type == T::kStep) {
    const double h = config_.step_height_m;
    geoms_.push_back(
        add_box(space, kFar_m, kFar_m, h, config_.step_distance_m + 0.5 * kFar_m, 0, 0.5 * h, 0));
  }
  if (config_.type == T::kStairs) {
    for (int k = 0; k < config_.stairs_count; ++k) {
      const double x0 = config_.step_distance_m + k * config_.stairs_run_m;
      const double h = (k + 1) * config_.stairs_rise_m;
      geoms_.push_back(add_box(space, kFar_m, kFar_m, h, x0 + 0.5 * kFar_m, 0, 0.5 * h, 0));
    }
  }
  for (const BoxObstacle& b : boxes) {
    geoms_.push_back(add_box(space, b.size_m[0], b.size_m[1], b.size_m[2], b.position_m[0],
                             b.position_m[1], b.position_m[2], b.yaw_rad));
  }
}

Terrain::~Terrain() {
  for (dGeomID g : geoms_) {
    dGeomDestroy(g);
  }
  if (field_data_ != nullptr) {
    dGeomHeightfieldDataDestroy(field_data_);
  }
}

double Terrain::field_sample(int ix, int iz) const {
  ix = std::clamp(ix, 0, field_n_ - 1);
  iz = std::clamp(iz, 0, field_n_ - 1);
  return field_[static_cast<size_t>(iz * field_n_ + ix)];
}

double Terrain::height_at(double x_m, double y_m) const {
  using T = TerrainConfig::Type;
  switch (config_.type) {
    case T::kFlat:
      return 0.0;
    case T::kSlope:
      return x_m * std::tan(config_.slope_rad);
    case T::kStep:
      return x_m >= config_.step_distance_m ? config_.step_height_m : 0.0;
    case T::kStairs: {
      if (x_m < config_.step_distance_m) {
        return 0.0;
      }
      const int k =
          std::min(config_.stairs_count - 1,
                   static_cast<int>((x_m - config_.step_distance_m) / config_.stairs_run_m));
      return (k + 1) * config_.stairs_rise_m;
    }
    case T::kHeightfield: {
      const double half = 0.5 * config_.field_size_m;
      if (std::fabs(x_m) > half || std::fabs(y_m) > half) {
        return -config_.field_amplitude_m - 0.005;
      }
      // ODE triangulates each cell; bilinear interpolation is within the cell's bounds.
      const double step = config_.field_size_m / (field_n_ - 1);
      const double fx = (x_m + half) / step;
      const double fz = (half - y_m) / step;
      const int ix = static_cast<int>(std::floor(fx));
      const int iz = static_cast<int>(std::floor(fz));
      const double tx = fx - ix;
      const double tz = fz - iz;
      return (1 - tx) * (1 - tz) * field_sample(ix, iz) + tx * (1 - tz) * field_sample(ix + 1, iz) +
             (1 - tx) * tz * field_sample(ix, iz + 1) + tx * tz * field_sample(ix + 1, iz + 1);
    }
  }
  return 0.0;
}

Eigen::Matrix3d Terrain::base_rotation() const {
  if (config_.type == TerrainConfig::Type::kSlope) {
    // Nose up the slope: a rotation of -a about y takes x to (cos a, 0, sin a).
    return Eigen::AngleAxisd(-config_.slope_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  }
  return Eigen::Matrix3d::Identity();
}

}  // namespace bluefoot::sim
