// The ZMP model from the parameter table (firmware/lib/params/schema/zmp.toml, docs/gait.md).
// No tuning constant is written here.
#include "bluefoot/zmp/zmp_model.h"

namespace bluefoot {
namespace zmp {

ZmpModel zmp_model_from(const params::ZmpParams& p) {
  ZmpModel m{};
  m.gain_per_s2 = p.gain_per_s2;
  m.damping_per_s = p.damping_per_s;
  m.max_offset_m = p.max_offset_m;
  m.reach_min_m = p.reach_min_m;
  m.reach_max_m = p.reach_max_m;
  m.reach_sharpness_per_m = p.reach_sharpness_per_m;
  m.reach_gain_mps2 = p.reach_gain_mps2;
  m.support_threshold = p.support_threshold;
  m.support_lead_cycles = p.support_lead_cycles;
  return m;
}

ZmpModel zmp_default_model() {
  return zmp_model_from(params::kZmpDefaults);
}

}  // namespace zmp
}  // namespace bluefoot
