// One nav_random run for the navigation SIL tests: the real motion brain trots, the ODROID runs
// UpperNode on the simulated links (URG SCIP bytes, EXI to the RM48), the run stops at the goal.
#pragma once

#include <cstddef>
#include <cstdint>

#include "sil/nav_metrics.h"
#include "sil/odroid_sil.h"

namespace bluefoot::upper {

struct NavRun {
  NavFigures nav;
  OdroidSilStats up;
  int falls = 0;
  size_t boxes = 0;
};

/// nav_random.yaml (from `scenario_dir`) with this seed; `duration_s` > 0 overrides the
/// scenario's duration.
NavRun run_nav(const char* scenario_dir, uint64_t seed, double duration_s = 0.0);

}  // namespace bluefoot::upper
