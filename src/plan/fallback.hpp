// The guaranteed result: a path on the whole-map grid (the static layer with the
// potential of Eq. 4) when the road network gives none.
#pragma once

#include <vector>

#include "laneplan/map.hpp"
#include "plan/query_limits.hpp"

namespace laneplan::detail {

struct FallbackPath {
  std::vector<Point2> polyline;  ///< smoothed, from a to b
  double cost = 0.0;             ///< weighted metres
};

/// False when a or b is off the grid or the inflated free space does not connect
/// them (a connected-components lookup: no search is run then). Under blocked
/// areas the search runs on the query's copy of the grid and decides.
bool fallback_path(const QueryLimits& q, Point2 a, Point2 b, FallbackPath& out);

}  // namespace laneplan::detail
