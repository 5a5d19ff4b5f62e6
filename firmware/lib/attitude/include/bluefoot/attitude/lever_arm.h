// The two accelerometers at known mounting points r1, r2 (B frame, from the trunk origin O):
// the specific force at a point r of a rigid body is f(r) = f_O + alpha x r + w x (w x r)
// (alpha: angular acceleration). The filter wants f_O, whose only non-gravity part is the
// trunk origin's own linear acceleration. With w from the gyro:
//  1. the centripetal terms w x (w x r_i) are subtracted from each reading;
//  2. the corrected readings are interpolated linearly to p, the point of the baseline
//     d = r2 - r1 closest to O: f_p = (1 - s) f1' + s f2' = f_O + alpha x p (exact, alpha x r
//     is linear in r: the lever arms r_i - p cancel without any estimate of alpha), and the
//     two sensors' noise averages;
//  3. alpha x p is subtracted with alpha_g, the gyro's difference of consecutive samples.
// Why not alpha from the pair (d x (f2' - f1') / |d|^2)? It is blind along d and, with
// BlueFoot's |p| = |d| = 4 cm, its noise on alpha x p (1.4 sigma_accel per axis) is larger
// than the differenced gyro's (sqrt(2) sigma_gyro / dt |p|: 0.03 m/s^2 for 0.003 rad/s at
// 200 Hz). A single accelerometer gets steps 1 and 3 with p = r1.
#pragma once

#include "bluefoot/attitude/rotation_math.h"

namespace bluefoot::attitude {

/// Specific force at the trunk origin from one accelerometer: the centripetal term and the
/// angular-acceleration term (alpha_g from the gyro) removed.
template <typename T>
Vec3T<T> specific_force_at_origin(const Vec3T<T>& f1, const Vec3T<T>& r1, const Vec3T<T>& w,
                                  const Vec3T<T>& alpha_g) {
  return f1 - w.cross(w.cross(r1)) - alpha_g.cross(r1);
}

/// Specific force at the trunk origin from both accelerometers (steps 1-3 above). Falls back to
/// their centripetal-corrected mean minus alpha_g x r when the mounting points coincide.
template <typename T>
Vec3T<T> specific_force_at_origin(const Vec3T<T>& f1, const Vec3T<T>& r1, const Vec3T<T>& f2,
                                  const Vec3T<T>& r2, const Vec3T<T>& w, const Vec3T<T>& alpha_g) {
  const Vec3T<T> c1 = f1 - w.cross(w.cross(r1));
  const Vec3T<T> c2 = f2 - w.cross(w.cross(r2));
  const Vec3T<T> d = r2 - r1;
  const T d2 = d.squaredNorm();
  if (d2 < T(1e-8)) {
    return T(0.5) * (c1 + c2) - alpha_g.cross(r1);
  }
  const T s = -r1.dot(d) / d2;
  const Vec3T<T> p = r1 + s * d;
  const Vec3T<T> f_p = (T(1) - s) * c1 + s * c2;
  return f_p - alpha_g.cross(p);
}

}  // namespace bluefoot::attitude
