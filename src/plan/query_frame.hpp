// Queries and their results moved between the map frame and its local frame
// (map/local_frame.hpp): a request goes in by -offset, its result comes out by
// +offset. Costs, lengths, headings and lane indices do not move.
#pragma once

#include "laneplan/planner.hpp"
#include "map/local_frame.hpp"

namespace laneplan::detail {

/// Every path point moved by `by` (headings do not change); a Ring moves by
/// map/local_frame.hpp's move().
void move(Path& path, Point2 by);

/// Start, goal, via-points and blocked polygons.
PlanRequest moved(PlanRequest request, Point2 by);

/// The path, the cuts and every leg's cuts.
void move(PlanResult& result, Point2 by);

}  // namespace laneplan::detail
