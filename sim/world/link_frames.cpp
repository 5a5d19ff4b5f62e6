#include "world/link_frames.h"

namespace bluefoot::sim {

Pose hip_frame_in_body(const RobotModel& model, int leg) {
  const double sigma = model.leg_angle_rad[leg];
  Pose T = Pose::Identity();
  T.rotate(Eigen::AngleAxisd(sigma, Eigen::Vector3d::UnitZ()));
  T.translate(Eigen::Vector3d(model.hip_offset_m, 0.0, 0.0));  // nu = R_z(sigma) beta, eq. 4.1
  return T;
}

LinkFrames link_frames(const RobotModel& model, const Pose& T_WB,
                       const std::array<double, kJointCount>& q_rad) {
  LinkFrames out;
  for (int leg = 0; leg < kLegCount; ++leg) {
    // H_{i,0}: the hip frame; then for each joint L_j = H_{j-1} Rz(theta_j) and
    // H_j = L_j Tz(d_j) Tx(a_j) Rx(alpha_j) (standard DH, Table 9).
    Pose H = T_WB * hip_frame_in_body(model, leg);
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const DhRow& dh = model.dh[j];
      const double theta = static_cast<double>(dh.theta_offset_rad) +
                           q_rad[static_cast<size_t>(leg * kJointsPerLeg + j)];
      Pose L = H;
      L.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
      out.T_WL[static_cast<size_t>(leg)][static_cast<size_t>(j)] = L;
      H = L;
      H.translate(Eigen::Vector3d(dh.a_m, 0.0, dh.d_m));
      H.rotate(Eigen::AngleAxisd(dh.alpha_rad, Eigen::Vector3d::UnitX()));
    }
  }
  return out;
}

}  // namespace bluefoot::sim
