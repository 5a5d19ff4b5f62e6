// Default ZMP model. The values and their sources are in docs/gait.md (parameter table); they
// move to firmware/lib/params/schema/zmp.toml when the parameter table lands.
#include "bluefoot/zmp/zmp_model.h"

namespace bluefoot {
namespace zmp {

ZmpModel zmp_default_model() {
  ZmpModel m{};
  m.gain_per_s2 = 25.0f;    // omega_n = 5 rad/s
  m.damping_per_s = 10.0f;  // 2 omega_n: critically damped
  m.max_offset_m = 0.04f;
  m.reach_min_m = 0.085f;
  m.reach_max_m = 0.170f;
  m.reach_sharpness_per_m = 200.0f;
  m.reach_gain_mps2 = 1.0f;
  m.support_threshold = 0.5f;
  return m;
}

}  // namespace zmp
}  // namespace bluefoot
