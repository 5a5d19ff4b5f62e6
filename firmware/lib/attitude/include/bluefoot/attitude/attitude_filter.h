// The trunk attitude filter as the motion brain and the tools call it: one function per IMU
// sample, attitude_update(model, state, input), that checks the input (NaN/inf, time), starts
// from the first sample, predicts over the interval, runs the rest detector and the accelerometer
// and magnetometer updates with their gates, and counts every rejection.
#pragma once

#include "bluefoot/attitude/attitude_types.h"

namespace bluefoot::attitude {

/// Processes one sample. Returns true when the sample was taken (the estimate then refers to
/// input.stamp_us); false when it was rejected (counted in state.counters) or could not yet
/// start the filter (no usable accelerometer reading).
template <typename T>
bool attitude_update(const AttitudeModelT<T>& model, AttitudeStateT<T>& state,
                     const AttitudeInputT<T>& input);

/// Roll, pitch, yaw [rad] (ZYX) of the estimate.
template <typename T>
Vec3T<T> attitude_rpy(const AttitudeStateT<T>& state) {
  return euler_zyx<T>(state.q_WB.toRotationMatrix());
}

/// Inclination error [rad] between two attitudes: the angle between their up directions.
template <typename T>
T inclination_error(const QuatT<T>& a_WB, const QuatT<T>& b_WB) {
  const Vec3T<T> ua = a_WB.conjugate() * Vec3T<T>::UnitZ();
  const Vec3T<T> ub = b_WB.conjugate() * Vec3T<T>::UnitZ();
  return std::atan2(ua.cross(ub).norm(), ua.dot(ub));
}

extern template bool attitude_update<float>(const AttitudeModelT<float>&, AttitudeStateT<float>&,
                                            const AttitudeInputT<float>&);
extern template bool attitude_update<double>(const AttitudeModelT<double>&, AttitudeStateT<double>&,
                                             const AttitudeInputT<double>&);

}  // namespace bluefoot::attitude
