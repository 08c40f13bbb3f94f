// Joining a point inside an intersection to the road network (Case 2 and the
// mixed cases): grid costs to the crossings of its boundary, read from the
// crossing fields (grid/grid_cache.hpp), the grid paths themselves, and the
// direct grid path between two points of one intersection.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"
#include "plan/candidates.hpp"

namespace laneplan::detail {

/// The intersection (index into Map::Impl::intersections) p lies in, or -1 for a
/// passage, a parking area, the margin between areas, or an intersection without
/// a potential map.
int intersection_index(const Map& map, Point2 p);

/// The exits (start) or entries (goal) of intersection `x` as candidates, each
/// with its grid cost from p's cell plus the straight bits from p to its cell
/// centre and from the crossing's cell centre to the crossing. Empty when p's cell
/// is lethal or reaches no crossing.
std::vector<Candidate> intersection_candidates(const Map& map, const PlannerOptions& o, Point2 p,
                                               int x, End end);

/// The smoothed grid path between p and candidate c of intersection `x`, in travel
/// order (p first for a start, the crossing first for a goal), joined to the lane
/// without a kink where the budget allows (grid/grid_path.hpp).
std::vector<Point2> access_polyline(const Map& map, Point2 p, int x, const Candidate& c, End end);

/// The direct grid path between two points of intersection `x`.
struct DirectPath {
  double cost = std::numeric_limits<double>::infinity();  ///< weighted metres; inf: none
  std::vector<std::int32_t> cells;
};
DirectPath direct_path(const Map& map, int x, Point2 a, Point2 b);
/// Its smoothed polyline from a to b.
std::vector<Point2> direct_polyline(const Map& map, int x, const DirectPath& path, Point2 a,
                                    Point2 b);

/// The static layer's check every smoothed grid piece must also pass.
std::function<bool(Point2, Point2)> static_free(const Map& map);

/// Distance from p to the centre of `cell` of grid pm.
double centre_offset(const PotentialMap& pm, std::int32_t cell, Point2 p);

}  // namespace laneplan::detail
