// The summary of a navigation run (bluefoot_nav_sim --json): the run's figures, the goal metrics
// (nav_metrics.h), the upper brain's account (odroid_sil.h) and the motion brain's counters. Also
// made before the first step: a multi-process run's baseline (sim/app/multiprocess.h merges what
// each process changed).
#pragma once

#include <nlohmann/json.hpp>

#include "run/simulation.h"
#include "sil/nav_metrics.h"
#include "sil/odroid_sil.h"

namespace bluefoot::upper {

/// `walked_s`: the simulated time the upper brain ran (its CPU share's denominator).
nlohmann::ordered_json nav_summary_json(const sim::Scenario& sc, const sim::RunSummary& r,
                                        const NavFigures& nav, const OdroidSilStats& up,
                                        sim::Simulation& s, double walked_s);

}  // namespace bluefoot::upper
