// From a grid path to the polyline the robot drives: shortcut the cell-centre
// staircase without entering a lethal cell and without raising its cost.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "grid/grid_search.hpp"
#include "laneplan/potential_map.hpp"
#include "laneplan/types.hpp"

namespace laneplan::detail {

/// The polyline from `from` through the centres of `cells` (16-neighbours, all
/// passable, `from` in the first cell and `to` in the last) to `to`, shortened
/// greedily: from each kept point, the farthest later point (scanning forward,
/// stopping at the first that fails) such that the straight segment is passable on
/// `map`, `also_free(a, b)` holds (the static layer's check), and its cost
/// (segment_cost) is no more than that of the stretch it replaces. The result
/// starts at `from`, ends at `to`, and its cost never exceeds the staircase's.
std::vector<Point2> smooth_cells(const PotentialMap& map, const std::vector<std::int32_t>& cells,
                                 Point2 from, Point2 to, double weight,
                                 const std::function<bool(Point2, Point2)>& also_free);
std::vector<Point2> smooth_cells(const TiledGrid& map, const std::vector<std::int32_t>& cells,
                                 Point2 from, Point2 to, double weight,
                                 const std::function<bool(Point2, Point2)>& also_free);

/// The polyline smooth_cells starts from: `from`, the cell centres, `to`.
std::vector<Point2> staircase(const PotentialMap& map, const std::vector<std::int32_t>& cells,
                              Point2 from, Point2 to);

/// Makes `poly` (ending at the joint C = poly.back()) arrive at C in direction
/// `dir` (a unit vector: the lane's heading there), so the path joins the lane
/// without a kink: the stretch of the last `L` metres before C is replaced by a
/// cubic Bezier curve from the point B at arc length L before C, leaving B along
/// the polyline and arriving at C along `dir`, sampled every `step` metres. L
/// starts at min(max_blend, half the polyline) and halves down to 4 * step until
/// the curve is passable on `map`, passes `also_free` and the whole polyline's
/// cost (polyline_cost) stays within `budget` (the staircase's cost: smoothing may
/// never make the path dearer than the grid path). Returns poly unchanged when no
/// L fits or the joint is already straight (within 1e-3 rad).
std::vector<Point2> blend_into(const PotentialMap& map, const std::vector<Point2>& poly, Point2 dir,
                               double weight, double budget,
                               const std::function<bool(Point2, Point2)>& also_free,
                               double max_blend = 2.0, double step = 0.05);

/// segment_cost summed over a polyline (+inf if a piece is not passable).
double polyline_cost(const PotentialMap& map, const std::vector<Point2>& points, double weight);

}  // namespace laneplan::detail
