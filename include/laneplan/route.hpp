// A plan's route as driven: every lane piece and every part off the lanes, in
// order, each with its length (docs/output.md, "route").
#pragma once

#include <vector>

#include "laneplan/coverage.hpp"
#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"

namespace laneplan {

/// What one step of a route is.
enum class RouteStepKind {
  kLane,         ///< along a lane piece (the part of it travelled)
  kStartAccess,  ///< off the lanes: the start's cut or grid path to its first lane
  kGap,          ///< off the lanes: a connection gap between two lanes
  kGoalAccess,   ///< off the lanes: the cut or grid path from the last lane to the goal
  kOffNetwork,   ///< off the lanes: a leg without lanes (one intersection, the fallback)
};

/// "lane", "start_access", "gap", "goal_access", "off_network".
const char* to_string(RouteStepKind kind);

struct RouteStep {
  RouteStepKind kind = RouteStepKind::kLane;
  LaneIndex lane = kNoLane;  ///< for kLane; kNoLane otherwise
  double length = 0.0;       ///< metres of the raw (unsmoothed) geometry
};

/// The steps of one leg, in order; parts of no length are left out. Consecutive
/// lane steps are the same piece or a successor; the lengths add up to the leg's
/// length (before smoothing). Empty for a failed leg.
std::vector<RouteStep> driven_route(const Map& map, const PlanLeg& leg);

/// Every leg's steps, one leg after the other; empty unless result.ok().
std::vector<RouteStep> driven_route(const Map& map, const PlanResult& result);

/// A lane tour's steps: every lane driven (whole) and the gap to the next, round
/// to the first; with a start, the leg to the tour's first lane, the tour up to
/// its last lane, and the leg back. The lengths add up to the tour's length.
/// Empty unless tour.ok().
std::vector<RouteStep> driven_route(const Map& map, const LaneTour& tour);

}  // namespace laneplan
