// Boustrophedon coverage of one semantic area (docs: the `cover` command).
// The free region of the area (its polygon minus the static layer's lethal cells,
// shrunk a few mm) is cut into boustrophedon cells by a CGAL vertical
// decomposition in a frame where the swath direction is vertical; each cell is
// swept with swaths at most `width` apart, the first and last on the cell's ends,
// joined along the cell boundary; cells are chained by free moves.
// Internal: CGAL stays in area_sweep.cpp.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "laneplan/map.hpp"

namespace laneplan::detail {

struct SweepParams {
  /// Swath spacing W (the cleaning width). Unit: metres. Range: (0, 100]. DEFAULT: 0.7
  double width = 0.7;
  /// Swath direction, radians; nullopt: auto, per area the direction with the fewest turns
  /// (ties: the shorter path). DEFAULT: auto
  std::optional<double> angle;
};

struct AreaSweep {
  std::size_t area = 0;                     ///< index into MapData::areas
  double angle = 0.0;                       ///< the swath direction used, radians in [0, pi)
  std::vector<Ring> free;                   ///< outer rings of the free region (for drawing)
  std::vector<Ring> cells;                  ///< the boustrophedon cells, in the order swept
  std::vector<std::vector<Point2>> swaths;  ///< every swath, in driving order
  std::vector<Point2> path;  ///< the sweep: swaths joined in order, first point = where it starts
  /// Direction reversals at swath ends (and cell changes): swaths - 1, plus 2 per spur.
  int turns = 0;
  double length = 0.0;  ///< metres, of path
  /// Per swath: the index into `cells` of the cell it sweeps (swaths of one cell
  /// are consecutive and parallel, at most width apart).
  std::vector<std::size_t> swath_cell;
  /// Spurs: where the boundary runs steeply to the swaths between two swaths on
  /// the side the path does not step along, the path follows it there and back
  /// (else the band beside it, up to W/2 x slope wide, stays uncovered).
  int spurs = 0;
  /// Cells left out because no free move reaches them from the rest (0 normally).
  std::size_t unreachable_cells = 0;
  /// Path pieces the final check had to repair (0 normally; see sweep_area).
  std::size_t repairs = 0;
};

/// The sweep of area `area_index` of the map with swaths `params.width` apart.
/// Throws UsageError (laneplan/error.hpp) with a message naming the area (its id, or
/// "#<feature_index>") for: an index out of range, an obstacle area, width not in (0, 100]
/// or not finite, an area with no free space (e.g. all obstacle), a width larger than the
/// area (no swath fits: say so with both numbers).
/// Guarantee: every point p of `path` has map.static_cell(p) == kFree and every
/// segment ab has map.segment_free(a, b); pieces that fail the final check are
/// replaced by grid moves or dropped (counted in `repairs`).
AreaSweep sweep_area(const Map& map, std::size_t area_index, const SweepParams& params);

struct CoverageFigures {
  std::size_t cells = 0;  ///< static-layer cells whose centre lies in the area and is not kObstacle
  std::size_t covered = 0;  ///< of those, the ones within width/2 of the path
  double ratio = 0.0;       ///< covered / cells (1 when cells == 0)
  /// (path length x width) / (covered cells x cell area) - 1: the share of the
  /// swept strip spent twice or outside the counted cells (turn overlaps, the
  /// strip half outside at the area's edges, transits). About 0 for one
  /// straight swath over free space; can be below 0 when the path clips
  /// corners (a strip's end caps also cover cells); +inf when nothing is covered.
  double overlap = 0.0;
  std::vector<Point2>
      uncovered;  ///< centres of the cells not covered (for "what is not covered and why")
};

/// Coverage of area `area_index` by `path` (a polyline) with cleaning width `width`.
/// Throws UsageError for an index out of range or a width not finite or <= 0.
CoverageFigures measure_coverage(const Map& map, std::size_t area_index,
                                 const std::vector<Point2>& path, double width);

}  // namespace laneplan::detail
