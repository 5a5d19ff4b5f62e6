// The ZMP controller's model from the parameter defaults.
#pragma once

#include "bluefoot/params/zmp_params.h"
#include "bluefoot/zmp/zmp_types.h"

namespace bluefoot {
namespace zmp {

/// The model from the parameters `p` (group "zmp" of the parameter table).
ZmpModel zmp_model_from(const params::ZmpParams& p);

/// zmp_model_from(params::kZmpDefaults).
ZmpModel zmp_default_model();

/// The same model in another scalar (host tests run the algorithm in double against float).
template <typename T>
ZmpModelT<T> zmp_model_cast(const ZmpModel& m) {
  ZmpModelT<T> r;
  r.gain_per_s2 = static_cast<T>(m.gain_per_s2);
  r.damping_per_s = static_cast<T>(m.damping_per_s);
  r.max_offset_m = static_cast<T>(m.max_offset_m);
  r.reach_min_m = static_cast<T>(m.reach_min_m);
  r.reach_max_m = static_cast<T>(m.reach_max_m);
  r.reach_sharpness_per_m = static_cast<T>(m.reach_sharpness_per_m);
  r.reach_gain_mps2 = static_cast<T>(m.reach_gain_mps2);
  r.support_threshold = static_cast<T>(m.support_threshold);
  r.support_lead_cycles = static_cast<T>(m.support_lead_cycles);
  return r;
}

}  // namespace zmp
}  // namespace bluefoot
