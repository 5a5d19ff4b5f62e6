// The attitude filter's model: the tuning constants of the parameter table's `attitude` group
// (firmware/lib/params/schema/attitude.toml) and the accelerometers' mounting points and g of
// the robot model. Values, units and sources: docs/attitude.md, docs/parameters.md.
#pragma once

#include "bluefoot/attitude/attitude_types.h"
#include "bluefoot/params/attitude_params.h"
#include "bluefoot/robot_model/robot_model.h"

namespace bluefoot::attitude {

/// The model in scalar T from parameters `p` and the robot's IMU mounting.
template <typename T>
AttitudeModelT<T> attitude_model_from(const params::AttitudeParams& p, const RobotModel& robot);

/// The model from the table's defaults, in scalar T.
template <typename T>
AttitudeModelT<T> attitude_default_model_t(const RobotModel& robot) {
  return attitude_model_from<T>(params::kAttitudeDefaults, robot);
}

/// The default model (float32) for the robot's IMU.
inline AttitudeModel attitude_default_model(const RobotModel& robot) {
  return attitude_default_model_t<float>(robot);
}

extern template AttitudeModelT<float> attitude_model_from<float>(const params::AttitudeParams&,
                                                                 const RobotModel&);
extern template AttitudeModelT<double> attitude_model_from<double>(const params::AttitudeParams&,
                                                                   const RobotModel&);

}  // namespace bluefoot::attitude
