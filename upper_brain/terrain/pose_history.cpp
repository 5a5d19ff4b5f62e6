#include "terrain/pose_history.h"

#include <cmath>

namespace bluefoot::upper {

TrunkPose trunk_pose_from_rpy(const float rpy[3], const float pos[3], double t_s) {
  TrunkPose p;
  p.t_s = t_s;
  p.p_WB_m = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  p.q_WB = Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX());
  return p;
}

PoseHistory::PoseHistory(size_t capacity) : ring_(capacity < 2 ? 2 : capacity) {}

const TrunkPose& PoseHistory::get(size_t i) const {
  return ring_[(head_ + ring_.size() - count_ + i) % ring_.size()];
}

const TrunkPose& PoseHistory::latest() const {
  return get(count_ - 1);
}

bool PoseHistory::add(const TrunkPose& pose) {
  const bool finite = std::isfinite(pose.t_s) && pose.p_WB_m.allFinite() &&
                      pose.q_WB.coeffs().allFinite() && std::abs(pose.q_WB.norm() - 1.0) < 1e-3;
  if (!finite || (count_ > 0 && pose.t_s <= latest().t_s)) {
    ++refused_;
    return false;
  }
  if (count_ > 0) {
    travel_m_ += (pose.p_WB_m - latest().p_WB_m).norm();
  }
  ring_[head_] = pose;
  head_ = (head_ + 1) % ring_.size();
  if (count_ < ring_.size()) {
    ++count_;
  }
  return true;
}

bool PoseHistory::at(double t, TrunkPose* out, double max_extrapolation_s) const {
  if (count_ == 0 || !std::isfinite(t)) {
    return false;
  }
  const TrunkPose& first = get(0);
  const TrunkPose& last = latest();
  if (t < first.t_s - max_extrapolation_s || t > last.t_s + max_extrapolation_s) {
    return false;
  }
  if (count_ == 1 || t <= first.t_s) {
    *out = first;
    out->t_s = t;
    return true;
  }
  if (t >= last.t_s) {
    *out = last;  // held, within the allowed extrapolation
    out->t_s = t;
    return true;
  }
  // Binary search for the pair around t.
  size_t lo = 0, hi = count_ - 1;
  while (hi - lo > 1) {
    const size_t mid = (lo + hi) / 2;
    (get(mid).t_s <= t ? lo : hi) = mid;
  }
  const TrunkPose& a = get(lo);
  const TrunkPose& b = get(hi);
  const double u = (t - a.t_s) / (b.t_s - a.t_s);
  out->t_s = t;
  out->p_WB_m = a.p_WB_m + u * (b.p_WB_m - a.p_WB_m);
  out->q_WB = a.q_WB.slerp(u, b.q_WB);
  return true;
}

}  // namespace bluefoot::upper
