// Assembly of a planned path: the pieces (access, lanes, connection gaps) in
// travel order, densified into output points.
#pragma once

#include <vector>

#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"
#include "plan/candidates.hpp"
#include "plan/lane_search.hpp"

namespace laneplan::detail {

/// A straight piece of the path and the lane it runs along (kNoLane off the
/// network; a connection gap carries the lane it enters).
struct Piece {
  Point2 a, b;
  LaneIndex lane;
};

/// Appends the polyline as pieces off the network.
void append_polyline(const std::vector<Point2>& poly, std::vector<Piece>& pieces);

/// The network part of a route: from cs.match along the lanes and gaps (read from
/// the lane graph's edge kinds) to cg.match. Appends to pieces and, in order, to
/// the lanes travelled.
void append_route(const Map& map, const Route& route, const Candidate& cs, const Candidate& cg,
                  std::vector<Piece>& pieces, std::vector<LaneIndex>& lanes);

/// Points every `spacing` metres along the pieces, each with its heading of travel
/// and lane; the last point is the end of the last piece. No piece of length > 0:
/// one point with start_theta.
void densify(const std::vector<Piece>& pieces, double spacing, double start_theta, Path& out);

/// Summed length of the pieces, metres.
double length_of(const std::vector<Piece>& pieces);

/// Length of the polyline through the path's points, metres.
double path_length(const Path& path);

}  // namespace laneplan::detail
