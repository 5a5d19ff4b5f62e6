// The motion brain's tunable constants: the `motion_brain` group of the parameter table
// (firmware/lib/params/schema/motion_brain.toml, docs/parameters.md), one field per parameter
// with its unit, range and source. The application takes a MotionBrainParams so that tests and
// scenarios can run it with other values.
#pragma once

#include "bluefoot/params/motion_brain_params.h"

namespace bluefoot::apps {

using params::MotionBrainParams;
inline constexpr const MotionBrainParams& kMotionBrainDefaults = params::kMotionBrainDefaults;

}  // namespace bluefoot::apps
