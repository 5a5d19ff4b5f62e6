// The motion brain's tunable constants: the `motion_brain` group of the parameter table
// (firmware/lib/params/schema/motion_brain.toml, docs/parameters.md), one field per parameter
// with its unit, range and source. The application takes the whole ParamSet (its own group and the
// CPG's) so that tests and scenarios can run it with other values.
#pragma once

#include "bluefoot/params/all_params.h"

namespace bluefoot::apps {

using params::MotionBrainParams;
/// The whole table: the application reads its own group and the CPG's.
using params::ParamSet;
inline constexpr const ParamSet& kMotionBrainDefaults = params::kParamDefaults;

}  // namespace bluefoot::apps
