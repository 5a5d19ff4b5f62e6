#include "world/link_frames.h"

#include "bluefoot/kinematics/leg_fk.h"

namespace bluefoot::sim {

namespace {
Pose to_pose(const PoseT<double>& p) {
  Pose T = Pose::Identity();
  T.linear() = p.rotation;
  T.translation() = p.position_m;
  return T;
}
}  // namespace

Pose hip_frame_in_body(const RobotModel& model, int leg) {
  return to_pose(hip_transform<double>(model, leg, TrunkPoseT<double>{}));  // eq. 4.1
}

LinkFrames link_frames(const RobotModel& model, const Pose& T_WB,
                       const std::array<double, kJointCount>& q_rad) {
  // The kinematics library's link frames in the body frame (trunk at the identity), carried into
  // the world by T_WB: any trunk orientation, no roll-pitch-yaw round trip.
  LinkFrames out;
  const TrunkPoseT<double> body{};
  for (int leg = 0; leg < kLegCount; ++leg) {
    PoseT<double> frames[kJointsPerLeg];
    leg_link_frames_world<double>(model, leg, body, q_rad.data() + kJointsPerLeg * leg, frames);
    for (int j = 0; j < kJointsPerLeg; ++j) {
      out.T_WL[static_cast<size_t>(leg)][static_cast<size_t>(j)] = T_WB * to_pose(frames[j]);
    }
  }
  return out;
}

}  // namespace bluefoot::sim
