// Where each rigid body of the robot sits for a given trunk pose and joint vector: the kinematics
// library's link frames (leg_link_frames_world, from the robot model's DH table and eq. 4.1)
// carried into the world by an arbitrary trunk pose. For the simulator's body placement.
#pragma once

#include <array>

#include <Eigen/Geometry>

#include "bluefoot/robot_model/robot_model.h"

namespace bluefoot::sim {

using Pose = Eigen::Isometry3d;

/// World poses of the link frames L_j (robot_model.h: origin on joint j's axis, x toward joint
/// j+1, z along the axis) of every leg, for trunk pose `T_WB` and joint angles `q` (index
/// 4*leg + j).
struct LinkFrames {
  std::array<std::array<Pose, kJointsPerLeg>, kLegCount> T_WL;
};

/// Frame O_{i,0} of `leg` (hip, x radially outward, z = body z) in the body frame (eq. 4.1).
Pose hip_frame_in_body(const RobotModel& model, int leg);

LinkFrames link_frames(const RobotModel& model, const Pose& T_WB,
                       const std::array<double, kJointCount>& q_rad);

}  // namespace bluefoot::sim
