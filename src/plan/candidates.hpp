// Where a start or goal joins the road network: the candidates of Sec. III-B.
// A point in a passage or parking area maps onto lanes through straight cuts
// (candidates.cpp); a point inside an intersection through grid paths to the
// crossings of its boundary (intersection_access.cpp).
#pragma once

#include <optional>
#include <vector>

#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"
#include "plan/query_limits.hpp"

namespace laneplan::detail {

enum class End { kStart, kGoal };

/// Where an access (a cut or a grid path) meets the network: lane `lane` at
/// parameter t (0 its start, 1 its end).
struct Candidate {
  LaneIndex lane = kNoLane;
  double t = 0.0;
  Point2 match;
  double cut = 0.0;       ///< access cost the search counts: the cut's length, or the
                          ///< grid cost (0 in piecewise mode)
  double cost = 0.0;      ///< start: seed at end(lane); goal: tail from start(lane)
  int field = -1;         ///< crossing index of a grid access, -1 for a straight cut
  double grid = 0.0;      ///< grid access cost (weighted metres), when field >= 0
  bool straight = false;  ///< the grid access is the straight segment (line of sight),
                          ///< blended into the lane within `budget`
  double budget = 0.0;    ///< when straight: the grid path's cost, the blend's limit
  /// What a given heading adds to the cut, counted in `cut` and `cost` so that
  /// the candidates compete with it (and taken out of the plan's cost again):
  /// PlannerOptions::turn_weight times the turn in place onto the cut (start) or
  /// off it (goal); with min_turn_radius, the shortest forward curve between the
  /// point's pose and the lane's at the match, less the straight distance (for
  /// grid accesses too, in exact mode). 0 without a heading.
  double turn_cost = 0.0;
};

/// The access cost a candidate really has (the objective's share).
inline double access_cost(const Candidate& c) { return c.field >= 0 ? c.grid : c.cut; }

/// What a given heading at p adds to candidate c for the choice
/// (Candidate::turn_cost). With min_turn_radius: the shortest forward curve from
/// p's pose to the lane's at the match (or back), less the straight distance.
/// Else turn_weight times the turn in place onto the straight from p to the
/// match (the lane's direction where p is on it).
double heading_cost(const PlannerOptions& o, Point2 p, double heading, const Candidate& c,
                    double lane_heading, End end);

/// The candidates of a point p in a passage or parking area (Case 1 mapping):
/// the mapping rules on every lane of Psi (the closest lanes and their reverse
/// lanes), each cut obstacle-free; when none is, the same on the widen_lanes
/// nearest lanes; with cut_radius, also on every lane within it. Sorted by
/// (lane, t), one each.
/// `heading`: the robot's given heading at p, whose turn onto each cut costs
/// PlannerOptions::turn_weight a radian (Candidate::turn_cost).
std::vector<Candidate> map_point(const QueryLimits& q, const PlannerOptions& o, Point2 p, End end,
                                 std::optional<double> heading = std::nullopt);

/// Beyond the paper, for a point inside an intersection: the same rules on every
/// usable lane within PlannerOptions::on_lane_tolerance of p (straight cuts).
/// Sorted by (lane, t), one each.
std::vector<Candidate> on_lane_candidates(const QueryLimits& q, const PlannerOptions& o, Point2 p,
                                          End end, std::optional<double> heading = std::nullopt);

}  // namespace laneplan::detail
