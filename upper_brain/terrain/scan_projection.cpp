#include "terrain/scan_projection.h"

#include <algorithm>
#include <cmath>

namespace bluefoot::upper {

Eigen::Isometry3d ProjectionModel::T_BS() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(p_BS_m);
  T.rotate(Eigen::AngleAxisd(mount_yaw_rad, Eigen::Vector3d::UnitZ()));
  T.rotate(Eigen::AngleAxisd(mount_pitch_rad, Eigen::Vector3d::UnitY()));
  return T;
}

ProjectionStats project_scan(const ProjectionModel& m, const PoseHistory& poses,
                             const ScanView& scan, std::vector<TerrainPoint>* out) {
  out->clear();
  ProjectionStats st;
  const Eigen::Isometry3d T_BS = m.T_BS();
  TrunkPose pose;
  // Beams come in time order: the pose is looked up once per 8 beams (0.8 ms of sweep, under
  // 0.1 mm of trunk motion at walking speed) and interpolated exactly at each group's centre.
  constexpr size_t kGroup = 8;
  Eigen::Isometry3d T_WS = Eigen::Isometry3d::Identity();
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  bool have_pose = false;
  for (size_t i = 0; i < scan.count; ++i) {
    if (i % kGroup == 0) {
      const double t_mid =
          scan.t_first_beam_s + (static_cast<double>(i) + 0.5 * kGroup) * scan.time_increment_s;
      have_pose = poses.at(t_mid, &pose);
      if (have_pose) {
        Eigen::Isometry3d T_WB = Eigen::Isometry3d::Identity();
        T_WB.translate(pose.p_WB_m);
        T_WB.rotate(pose.q_WB);
        T_WS = T_WB * T_BS;
        p_WB = pose.p_WB_m;
      }
    }
    const double r = scan.ranges_m[i];
    if (!(r >= m.min_range_m && r <= m.max_range_m)) {
      ++st.no_return;
      continue;
    }
    if (!have_pose) {
      ++st.no_pose;
      continue;
    }
    const double a = scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
    const Eigen::Vector3d p_S(r * std::cos(a), r * std::sin(a), 0.0);
    const Eigen::Vector3d p_B = T_BS * p_S;
    if ((p_B.cwiseAbs() - m.self_half_extent_m).maxCoeff() < 0.0) {
      ++st.self_hits;
      continue;
    }
    const Eigen::Vector3d p_W = T_WS * p_S;
    // Height variance: range noise along the beam's vertical component, attitude error times
    // the horizontal lever arm from the trunk, and the trunk's own height error.
    const double sr = std::max(m.range_sigma_floor_m, m.range_sigma_fraction * r);
    const double dz_dr = (T_WS.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0)).z();
    const double lever = (p_W - p_WB).head<2>().norm();
    const double var = dz_dr * dz_dr * sr * sr +
                       lever * lever * m.attitude_sigma_rad * m.attitude_sigma_rad +
                       m.height_sigma_m * m.height_sigma_m;
    out->push_back({p_W.cast<float>(), static_cast<float>(var)});
    ++st.projected;
  }
  return st;
}

}  // namespace bluefoot::upper
