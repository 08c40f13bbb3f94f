// Joining a point inside an intersection to the road network (Case 2 and the
// mixed cases): grid costs to the crossings of its boundary, read from the
// crossing fields (grid/grid_cache.hpp), the grid paths themselves, and the
// direct grid path between two points of one intersection.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "grid/grid_search.hpp"
#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"
#include "plan/candidates.hpp"
#include "plan/query_limits.hpp"

namespace laneplan::detail {

/// The intersection (index into Map::Impl::intersections) p lies in, or -1 for a
/// passage, a parking area, the margin between areas, or an intersection without
/// a potential map.
int intersection_index(const Map& map, Point2 p);

/// Where p joins intersection x's grid (QueryLimits::intersection_grid): its own
/// cell when passable, else the nearest passable cell centre within two cells
/// that p reaches by a free segment (p keeps robot_radius exactly in a cell kept
/// clear for a polygon's square); -1 when there is none.
std::int32_t access_cell(const QueryLimits& q, int x, Point2 p);

/// The exits (start) or entries (goal) of intersection `x` as candidates, each
/// with its grid cost from p's access cell plus the straight bits from p to that
/// cell's centre and from the crossing's cell centre to the crossing; with
/// PlannerOptions::line_of_sight, the straight segment's cost instead where the
/// crossing is in sight and that is cheaper. Empty when p has no access cell or
/// it reaches no crossing.
/// Under blocked areas that reach the intersection, the costs come from one
/// field of the access cell on the query's grid (QueryLimits::point_field) instead.
std::vector<Candidate> intersection_candidates(const QueryLimits& q, const PlannerOptions& o,
                                               Point2 p, int x, End end);

/// The smoothed grid path between p and candidate c of intersection `x`, in travel
/// order (p first for a start, the crossing first for a goal), joined to the lane
/// without a kink where the budget allows (grid/grid_path.hpp); for a straight
/// candidate, the segment itself (a cut, as in Case 1).
std::vector<Point2> access_polyline(const QueryLimits& q, Point2 p, int x, const Candidate& c,
                                    End end);

/// The direct path between two points of intersection `x`: the grid path, or with
/// `line_of_sight` the straight segment where it is in sight and not dearer.
struct DirectPath {
  double cost = std::numeric_limits<double>::infinity();  ///< weighted metres; inf: none
  std::vector<std::int32_t> cells;
  bool straight = false;  ///< the straight segment a -> b (cells unused)
};
DirectPath direct_path(const QueryLimits& q, int x, Point2 a, Point2 b, bool line_of_sight);
/// Its polyline from a to b: the segment, or the smoothed grid path.
std::vector<Point2> direct_polyline(const QueryLimits& q, int x, const DirectPath& path, Point2 a,
                                    Point2 b);

/// The check every smoothed grid piece must also pass: the static layer and the
/// query's blocked areas (QueryLimits::segment_free).
std::function<bool(Point2, Point2)> query_free(const QueryLimits& q);

/// The cost of the straight bit from p to the centre of `cell` of grid pm, weighed
/// as every segment is (segment_cost): with it a grid candidate costs what its
/// staircase costs, and the grid's cost of a short path no longer depends on
/// where in its cell p lies. A centre that access_cell() reached out of a lethal
/// cell costs its length.
double centre_offset(const PotentialMap& pm, std::int32_t cell, Point2 p, double weight);
double centre_offset(const TiledGrid& grid, std::int32_t cell, Point2 p, double weight);

}  // namespace laneplan::detail
