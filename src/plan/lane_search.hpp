// The search over the lane graph (docs/planning.md, "Search"): every start
// candidate seeds it with its access cost, every goal candidate ends it with its
// tail, so the result is the exact optimum over all of them.
#pragma once

#include <limits>
#include <vector>

#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"
#include "map/road_network.hpp"
#include "plan/candidates.hpp"
#include "plan/query_limits.hpp"

namespace laneplan::detail {

struct Route {
  bool found = false;
  double cost = std::numeric_limits<double>::infinity();
  int start = -1, goal = -1;          ///< candidate indices
  std::vector<GraphVertex> vertices;  ///< end(start lane) ... start(goal lane); empty if direct
};

/// The cheapest route from a start candidate to a goal candidate, by o.mode.
/// `bound`: a total already available (the direct grid path in one intersection);
/// only routes below it are returned. `astar`: the straight-line heuristic is
/// admissible only when every tail is at least its straight distance to the goal,
/// which piecewise tails (graph length alone) are not. Lanes and gaps the query
/// closes or blocks (q) are not travelled.
Route search_lanes(const QueryLimits& q, const PlannerOptions& o, const std::vector<Candidate>& S,
                   const std::vector<Candidate>& G, Point2 goal, double bound, bool astar);

}  // namespace laneplan::detail
