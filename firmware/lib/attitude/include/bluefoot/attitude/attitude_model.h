// The attitude filter's model: the tuning defaults (the parameter table's attitude group) and
// the accelerometers' mounting points (the robot model). Values, units and sources:
// docs/attitude.md.
#pragma once

#include "bluefoot/attitude/attitude_types.h"
#include "bluefoot/robot_model/robot_model.h"

namespace bluefoot::attitude {

/// The default model in scalar T with the mounting points of `robot`.
template <typename T>
AttitudeModelT<T> attitude_default_model_t(const RobotModel& robot);

/// The default model (float32) for the robot's IMU.
inline AttitudeModel attitude_default_model(const RobotModel& robot) {
  return attitude_default_model_t<float>(robot);
}

extern template AttitudeModelT<float> attitude_default_model_t<float>(const RobotModel&);
extern template AttitudeModelT<double> attitude_default_model_t<double>(const RobotModel&);

}  // namespace bluefoot::attitude
