// Trunk poses from the RM48's state packets (Table 7, Rm48ToOdroid), stamped with the robot time
// they arrived, and interpolated at any instant inside the history: each LIDAR beam gets the pose
// of the moment it was measured (the trunk pitches and walks while the mirror sweeps).
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

namespace bluefoot::upper {

struct TrunkPose {
  double t_s = 0.0;                                  ///< robot time
  Eigen::Vector3d p_WB_m = Eigen::Vector3d::Zero();  ///< trunk origin in the world frame O_0
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
};

/// The pose from roll, pitch, yaw (REP-103: R_WB = Rz(yaw) Ry(pitch) Rx(roll), docs/protocol.md).
TrunkPose trunk_pose_from_rpy(const float rpy_rad[3], const float p_m[3], double t_s);

class PoseHistory {
 public:
  /// Keeps `capacity` poses (at the RM48's 100 Hz, 256 = 2.5 s).
  explicit PoseHistory(size_t capacity = 256);
  /// Appends a pose; out-of-order or non-finite poses are refused (false) and counted.
  bool add(const TrunkPose& pose);
  /// The pose at `t_s`: linear in position, slerp in orientation between the two poses around
  /// it. False when t_s lies outside the history by more than `max_extrapolation_s`.
  bool at(double t_s, TrunkPose* out, double max_extrapolation_s = 0.02) const;
  size_t size() const { return count_; }
  size_t refused() const { return refused_; }
  /// Distance the trunk travelled (m), summed over the poses added.
  double travel_m() const { return travel_m_; }
  const TrunkPose& latest() const;

 private:
  const TrunkPose& get(size_t i) const;  ///< i = 0 oldest

  std::vector<TrunkPose> ring_;
  size_t head_ = 0, count_ = 0, refused_ = 0;
  double travel_m_ = 0.0;
};

}  // namespace bluefoot::upper
