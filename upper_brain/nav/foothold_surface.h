// Footholds on the reconstructed surface (thesis 6.2 "3D surface reconstruction" feeding 6.3): each
// candidate's ground plane comes from the PCL moving-least-squares fit at its cell
// (terrain/surface_patch.h, a 3 cm Gaussian-weighted neighbourhood of about 29 cells) instead of a
// least-squares plane over the 3 x 3 foot window; the roughness, step and edge terms are then taken
// against that plane (nav/foothold_cost.h). Why and by how much it is better: docs/upper_brain.md,
// "Footholds". Apart from bluefoot_upper_nav because libpcl_surface loads VTK.
#pragma once

#include "nav/foothold_cost.h"
#include "terrain/surface_patch.h"

namespace bluefoot::upper {

/// best_foothold with every candidate's plane from one batched MLS pass (fit_surfaces). A
/// candidate without a surface fit (too few observed cells around it) is not valid.
Foothold best_foothold_on_surface(const ElevationMap& map, const FootholdModel& model,
                                  const SurfaceConfig& surface, double x_m, double y_m,
                                  double ref_height_m);

/// The plane z = h + a dx + b dy about the cell centre (cx, cy) from an MLS fit there.
FootPlane foot_plane(const SurfaceFit& fit, double cx_m, double cy_m);

}  // namespace bluefoot::upper
