// The RobotModel as JSON (host tools only).
#pragma once

#include <string>

#include "bluefoot/robot_model/robot_model.h"

namespace bluefoot::cli {

/// Every field of `model`, named as in robot_model.h.
std::string model_json(const RobotModel& model);

}  // namespace bluefoot::cli
