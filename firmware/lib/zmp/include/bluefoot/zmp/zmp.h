// Static ZMP and trunk placement, eq. 5.10-5.13 with errata 12-13. Header templates (float32 in
// the firmware, double in the host tests); float instantiations in src/zmp_float.cpp.
//
//   eq. 5.11  COG of the trunk and the supporting legs: p_s = (m_b p_b + sum_i mu_i sum_k m p) /
//   m_s eq. 5.10  moment of the swinging legs about it: tau_legs = sum_i (1 - mu_i) sum_k m g x (p
//   - p_s) eq. 5.12  p_ZMP = p_s - (g^ x tau_legs) / (|g| m_T)  (= p_s + R_z(pi/2) tau_legs / (m_T
//   |g|)
//             for g = -|g| z, errata 12), then along g onto the support plane. For any mu this
//             is exactly the ground projection of the whole-robot COG (docs/gait.md).
//   eq. 5.13  p_b^r'' = K (p_target - p_ZMP) + F_r - b p_b^r'   (the target is the centre of
//             the support polygon; damping b added: eq. 5.13 as printed oscillates)
//             F_r = g_r sum_i (exp(k_l (|r_i| - r_max)) - exp(k_l (r_min - |r_i|))) r_i / |r_i|,
//             r_i = foot_i - hip_i (horizontal): pulled toward a foot that is too far, pushed
//             away from one too close (errata 13, with the sign its text asks for).
#pragma once

#include <cmath>

#include "bluefoot/kinematics/cog.h"
#include "bluefoot/zmp/zmp_types.h"

namespace bluefoot {
namespace zmp {

/// Eq. 5.10-5.12: the static ZMP in W, on the plane through plane_point with normal
/// plane_normal (unit), for the trunk pose and joints in W and support weights mu_i in [0, 1].
/// gravity_dir: unit. cog_out (optional) receives the whole-robot COG.
template <typename T>
Vec3T<T> zmp_static(const RobotModel& robot, const TrunkPoseT<T>& trunk, const T q_rad[kJointCount],
                    const T support_weight[kLegs], const Vec3T<T>& gravity_dir,
                    const Vec3T<T>& plane_point, const Vec3T<T>& plane_normal,
                    Vec3T<T>* cog_out = nullptr);

/// The centre of the support: weighted mean of the feet (weights mu_i); all feet if the weights
/// sum to ~0 [m].
template <typename T>
Vec3T<T> zmp_support_center(const Vec3T<T> feet[kLegs], const T support_weight[kLegs]);

/// Signed distance of point p from the edge of the polygon of the feet whose weight exceeds
/// `threshold` (taken in leg order FL, RL, RR, FR, counter-clockwise seen from above), in the
/// horizontal plane: > 0 inside. Two feet or fewer: minus the distance to their segment/point.
template <typename T>
T zmp_support_margin(const Vec3T<T> feet[kLegs], const T support_weight[kLegs], T threshold,
                     const Vec3T<T>& p, int* feet_used = nullptr);

/// Eq. 5.13's F_r / m_P (errata 13), horizontal, in W [m/s^2].
template <typename T>
void zmp_reach_force(const ZmpModelT<T>& m, const RobotModel& robot, const TrunkPoseT<T>& trunk,
                     const Vec3T<T> feet[kLegs], T force_xy[2]);

/// Trunk reference at rest: zero offset and velocity, counters cleared.
template <typename T>
void zmp_reset(ZmpStateT<T>& s) {
  s.offset_m[0] = s.offset_m[1] = T(0);
  s.velocity_mps[0] = s.velocity_mps[1] = T(0);
  s.rejected_inputs = 0;
}

/// One step of dt seconds: ZMP, target, workspace force, and the trunk reference offset moved
/// by implicit Euler and bounded to max_offset_m. Non-finite inputs or dt: the step is skipped
/// (counted) and the offset held.
template <typename T>
void zmp_update(const ZmpModelT<T>& m, const RobotModel& robot, ZmpStateT<T>& s,
                const ZmpInputT<T>& in, T dt, ZmpOutputT<T>& out);

}  // namespace zmp
}  // namespace bluefoot

#include "bluefoot/zmp/zmp_impl.h"
