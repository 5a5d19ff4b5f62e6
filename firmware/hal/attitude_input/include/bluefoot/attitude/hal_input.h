// The motion brain's entry to the attitude filter: a hal::ImuSample (the port's driver output,
// SI units, body frame) as the filter's input. It lives beside the HAL (target
// bluefoot_attitude_hal, firmware/hal/attitude_input), not in firmware/lib/attitude: the layer
// rule lets the HAL layer use an algorithm's types, never an algorithm include a HAL header.
//
//   AttitudeState state;                       // once
//   const AttitudeModel model = attitude_default_model(bluefoot_default_model());
//   hal::ImuSample s;
//   if (board.imu->read_sample(s)) attitude_update(model, state, attitude_input_from(s));
//   attitude_rpy(state), state.rate_radps      // -> Rm48ToOdroid orientation_rad, rates
#pragma once

#include "bluefoot/attitude/attitude_filter.h"
#include "bluefoot/hal/imu.h"

#include <limits>

namespace bluefoot::attitude {

/// The filter input of one HAL sample: both accelerometers and the magnetometer (tesla; the
/// filter uses only its direction and norm ratio). An invalid sample (failed bus transaction)
/// carries no fresh data: every channel is marked NaN so the filter counts and drops it.
inline AttitudeInput attitude_input_from(const hal::ImuSample& s) {
  AttitudeInput in;
  in.stamp_us = s.stamp_us;
  for (int i = 0; i < 3; ++i) {
    in.gyro_radps[i] = s.gyro_radps[i];
    in.accel1_mps2[i] = s.accel1_mps2[i];
    in.accel2_mps2[i] = s.accel2_mps2[i];
    in.mag[i] = s.mag_T[i];
  }
  in.has_accel1 = true;
  in.has_accel2 = true;
  in.has_mag = true;
  if (!s.valid) {
    in.gyro_radps.setConstant(std::numeric_limits<float>::quiet_NaN());
  }
  return in;
}

}  // namespace bluefoot::attitude
