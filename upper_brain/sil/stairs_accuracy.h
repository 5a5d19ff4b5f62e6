// How well a map shows a flight of straight stairs (issue 12: "step heights within 5 mm and edges
// within one cell"): the step levels from the planes PCL segments in it, and each edge where the
// mapped height crosses the middle of its riser along lines parallel to x. Plain data out, no
// simulator and no PCL types in this header (it is included beside the simulator's, which carry
// the firmware's EIGEN_NO_MALLOC).
#pragma once

#include <vector>

namespace bluefoot::upper {

class ElevationMap;
class OdroidSil;

/// Stairs rising along +x of the map's frame: step k (0-based) starts at first_edge_x_m + k run
/// and is (k + 1) rise above the ground at 0.
struct StairsGeometry {
  double first_edge_x_m = 0.3;
  double rise_m = 0.02;
  double run_m = 0.15;
  int steps = 3;
  /// Lines along x on which the edges are looked for (map frame y).
  std::vector<double> lines_y_m = {0.0};
};

struct StairsAccuracy {
  std::vector<double> plane_heights_m;  ///< every plane found, low to high
  std::vector<double> level_error_m;    ///< per level 0..steps: nearest plane's |height - truth|
  /// Per edge and line: the mapped edge minus the true one [m] (NaN: no crossing found).
  std::vector<std::vector<double>> edge_error_m;
  double worst_level_error_m = 0.0;
  double worst_edge_error_m = 0.0;  ///< over the crossings found
  int edges_found = 0, edges_missing = 0;
};

StairsAccuracy stairs_accuracy(const ElevationMap& map, const StairsGeometry& g);
/// The same on the map of the upper brain running in `sil`.
StairsAccuracy stairs_accuracy(const OdroidSil& sil, const StairsGeometry& g);

}  // namespace bluefoot::upper
