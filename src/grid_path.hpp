// From a grid path to the polyline the robot drives: shortcut the cell-centre
// staircase without entering a lethal cell and without raising its cost.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "laneplan/potential_map.hpp"
#include "laneplan/types.hpp"

namespace laneplan::detail {

/// The polyline from `from` through the centres of `cells` (8-neighbours, all
/// passable, `from` in the first cell and `to` in the last) to `to`, shortened
/// greedily: from each kept point, the farthest later point (scanning forward,
/// stopping at the first that fails) such that the straight segment is passable on
/// `map`, `also_free(a, b)` holds (the static layer's check), and its cost
/// (segment_cost) is no more than that of the stretch it replaces. The result
/// starts at `from`, ends at `to`, and its cost never exceeds the staircase's.
std::vector<Point2> smooth_cells(const PotentialMap& map, const std::vector<std::int32_t>& cells,
                                 Point2 from, Point2 to, double weight,
                                 const std::function<bool(Point2, Point2)>& also_free);

/// segment_cost summed over a polyline (+inf if a piece is not passable).
double polyline_cost(const PotentialMap& map, const std::vector<Point2>& points, double weight);

}  // namespace laneplan::detail
