#include "bluefoot/apps/motion_brain/given_foothold.h"

#include <cmath>

#include "bluefoot/kinematics/kinematics.h"

namespace bluefoot::apps {

GivenStatus given_foothold_to_walk(const float f_o[3], const float trunk_o[3], float yaw_o_rad,
                                   const Vec3f& body_w, float yaw_w_rad, Vec3f* p_w) {
  if (f_o[0] == 0.0f && f_o[1] == 0.0f && f_o[2] == 0.0f) {
    return GivenStatus::kNone;
  }
  bool finite = std::isfinite(yaw_o_rad) && std::isfinite(yaw_w_rad) && body_w.allFinite();
  for (int a = 0; a < 3; ++a) {
    finite = finite && std::isfinite(f_o[a]) && std::isfinite(trunk_o[a]);
  }
  if (!finite) {
    return GivenStatus::kNonFinite;
  }
  const float dx = f_o[0] - trunk_o[0], dy = f_o[1] - trunk_o[1];
  const float a = yaw_w_rad - yaw_o_rad;
  const float c = std::cos(a), s = std::sin(a);
  *p_w = Vec3f(body_w.x() + c * dx - s * dy, body_w.y() + s * dx + c * dy, body_w.z());
  // Finite inputs of any size can still overflow (|f| near FLT_MAX): that is not a point either.
  return p_w->allFinite() ? GivenStatus::kPoint : GivenStatus::kNonFinite;
}

FootholdVerdict judge_given_foothold(const RobotModel& model, int leg, const GivenFoothold& g,
                                     const Vec3f& given_w, const Vec3f& own_w,
                                     const TrunkPose& trunk_td, const AdoptionLimits& lim) {
  if (!g.valid) {
    return FootholdVerdict::kNone;
  }
  if (!(g.age_s <= lim.timeout_s)) {
    return FootholdVerdict::kStale;
  }
  const float d = std::hypot(given_w.x() - own_w.x(), given_w.y() - own_w.y());
  if (!(d <= lim.max_offset_m)) {
    return FootholdVerdict::kFar;
  }
  const Vec3f p(given_w.x(), given_w.y(), own_w.z());
  const IkResult r = leg_ik_world<float>(model, leg, trunk_td, p, lim.gamma_rad);
  return r.status == kIkOk ? FootholdVerdict::kAdopted : FootholdVerdict::kUnreachable;
}

}  // namespace bluefoot::apps
