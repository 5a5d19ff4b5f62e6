#include "run/line_faults.h"

#include <cmath>

namespace bluefoot::sim {

namespace {
int64_t ns(double s) {
  return static_cast<int64_t>(std::llround(s * 1e9));
}
}  // namespace

void apply_link_faults(const FaultsConfig& faults, const char* fault_name, LineConfig& config) {
  const LinkFaults* f = faults.link(fault_name);
  if (f == nullptr) {
    return;
  }
  config.faults.bit_error_rate = f->bit_error_rate;
  config.faults.drop_probability = f->drop_rate;
  for (size_t i = 0; i < f->cut_s.size(); ++i) {
    const int64_t a = ns(f->cut_s[i].first);
    const int64_t b = ns(f->cut_s[i].second);
    if (i == 0) {
      config.faults.cut_start_ns = a;
      config.faults.cut_end_ns = b;
    } else {
      config.faults.more_cuts_ns.emplace_back(a, b);
    }
  }
}

}  // namespace bluefoot::sim
