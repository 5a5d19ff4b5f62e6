// Foothold cost on the elevation map (thesis 6.3, "rough terrain foot-placement planning"): a
// foot-sized window is fitted with a plane; its slope, the roughness (RMS residual), the step
// height from the reference and the distance to the nearest edge or unseen region make the cost. A
// foot window more than a third unseen (never seen or unknown) is not valid: nothing is guessed.
#pragma once

#include <functional>

#include "terrain/elevation_map.h"

namespace bluefoot::upper {

struct FootholdModel {
  double foot_radius_m = 0.012;  ///< contact patch (window half size)
  double max_slope_rad = 0.35;   ///< 20 deg: beyond, the foot slips (friction ~0.4)
  double max_roughness_m = 0.006;
  double max_step_m = 0.06;        ///< the leg's reach above/below the reference
  double edge_threshold_m = 0.01;  ///< a height jump this large is an edge
  double edge_safe_m = 0.04;       ///< farther than this from an edge costs nothing
  double search_radius_m = 0.04;   ///< best_foothold: around the nominal point
  double w_slope = 1.0, w_roughness = 1.0, w_step = 0.5, w_edge = 2.0, w_shift = 0.5;
};

struct FootholdCost {
  bool valid = false;
  double cost = 0.0;      ///< 0 ideal; only meaningful when valid
  double height_m = 0.0;  ///< plane height at the foothold
  double slope_rad = 0.0;
  double roughness_m = 0.0;
  double step_m = 0.0;           ///< |height - reference|
  double edge_distance_m = 0.0;  ///< to the nearest edge or non-observed cell
};

/// The cost of placing a foot at world (x, y) when the reference height is `ref_height_m`.
FootholdCost foothold_cost(const ElevationMap& map, const FootholdModel& model, double x_m,
                           double y_m, double ref_height_m);

struct Foothold {
  bool found = false;
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  FootholdCost cost;
};

/// A ground plane z = h + a dx + b dy about the centre of map cell (i, j) (dx, dy in m from it),
/// fitted elsewhere (nav/foothold_surface.h: the MLS surface over a wider neighbourhood). The
/// cost then takes slope, step and edges against it and the roughness as the foot window's RMS
/// residual from it; `valid` false refuses the cell.
struct FootPlane {
  bool valid = false;
  double a = 0.0, b = 0.0, h_m = 0.0;
};
using FootPlaneSource = std::function<FootPlane(int i, int j)>;

/// The cheapest valid foothold within search_radius of the nominal (x, y), one cell apart, with
/// w_shift per metre of distance from the nominal point added. Each candidate's plane is the
/// least-squares fit of its foot window, or what `planes` gives when it is set.
Foothold best_foothold(const ElevationMap& map, const FootholdModel& model, double x_m, double y_m,
                       double ref_height_m, const FootPlaneSource* planes = nullptr);

}  // namespace bluefoot::upper
