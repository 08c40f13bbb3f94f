// Planner: global paths on a Map.
//
// laneplan implements, and departs from where docs/design.md says, the paper
//   Yong Li and Hui Cheng, "Unidirectional-Road-Network-Based Global Path Planning
//   for Cleaning Robots in Semi-Structured Environments".
// Every "Eq.", "Alg.", "Sec.", "Fig." and "Case" in this code refers to that paper:
// Case 1 = start and goal in passages or parking areas (Sec. III-B 1, 2), Case 2 =
// both in intersections (Sec. III-B 3, Alg. 3), Eq. (2) = lane connection, Alg. 1 =
// reverse lanes, Eq. (4) = the potential of the semantic layer.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "laneplan/map.hpp"
#include "laneplan/map_data.hpp"
#include "laneplan/types.hpp"

namespace laneplan {

/// How the lane graph is searched. All four are exact and give the same cost.
enum class SearchMode {
  kHierarchy,       ///< the multi-source search on the map's contraction hierarchy
                    ///< (default); a query that closes lanes or blocks areas runs
                    ///< kMultiSource instead, since the hierarchy knows only the map
  kMultiSource,     ///< one search seeded with every start cut cost; A* with the
                    ///< straight-line distance to the goal, exact
  kBranchAndBound,  ///< the paper's pair loop, with the exact bound
  kBruteForce,      ///< every start/goal pair, full search, no bound (tests)
};

/// "hierarchy", "multi_source", "branch_and_bound", "brute_force".
const char* to_string(SearchMode mode);

/// How a start or goal inside an intersection is joined to the road network.
enum class IntersectionMode {
  kExact,      ///< grid costs to every exit / from every entry seed the graph search:
               ///< the hybrid total is minimal over all exit/entry pairs (default)
  kPiecewise,  ///< the paper's Alg. 3: exit and entry chosen by graph length alone,
               ///< then the grid paths to them (for comparison; never cheaper)
};

/// Which lanes of Psi (the closest lanes and their reverse lanes) map a start or
/// goal by all three rules of Sec. III-B (foot; the lane's start (end) if before
/// (past) it; the successors' starts (predecessors' ends) past (before) it).
enum class ReverseMapping {
  kPaperRules,      ///< every lane of Psi, reverse lanes included (default)
  kProjectionOnly,  ///< a reverse lane maps only where the point projects onto it:
                    ///< shorter cuts, but a start just before the opposite lane
                    ///< may be left with only the wrong way out (detours)
};

struct PlannerOptions {
  /// Search mode. DEFAULT: kHierarchy
  SearchMode mode = SearchMode::kHierarchy;
  /// Distance between output path points (finer than a millimetre would be
  /// millions of points a leg). Unit: metres. Range: [0.001, 100]. DEFAULT: 0.1
  double spacing = 0.1;
  /// Lanes within this distance of the closest one count as tied. Unit: metres.
  /// DEFAULT: 1e-5 (the geometry tolerance, docs/design.md §3.15)
  double tie_tolerance = 1e-5;
  /// When no cut from the closest lanes is obstacle-free, try this many nearest
  /// lanes (and their reverse lanes). Range: [1, 1000]. DEFAULT: 4
  int widen_lanes = 4;
  /// How the reverse lanes of Psi map a point. DEFAULT: kPaperRules
  ReverseMapping reverse_mapping = ReverseMapping::kPaperRules;
  /// Beyond the paper: a start or goal in a passage or parking area also maps,
  /// by the same three rules, onto every lane within this distance (of its
  /// segment) whose straight cut is obstacle-free, on top of the candidates the
  /// rules (and their widening) give: a radius never removes one. 0 turns it off.
  /// Unit: metres. Range: [0, 100]. DEFAULT: 0
  double cut_radius = 0.0;
  /// Beyond the paper: a start or goal inside an intersection that lies within
  /// this distance of a usable lane also joins that lane (by the three mapping
  /// rules, through a straight obstacle-free cut costing its metres), besides the
  /// grid paths to the intersection's crossings. A robot standing on a lane, such
  /// as a route-graph node at a junction, then follows the lane instead of paying
  /// the grid's discretisation (up to a diagonal cell at each end). 0: the paper's
  /// Case 2 alone. Unit: metres. Range: [0, 1]. DEFAULT: 0.05
  double on_lane_tolerance = 0.05;
  /// Start or goal inside an intersection. DEFAULT: kExact
  IntersectionMode intersection_mode = IntersectionMode::kExact;
  /// Beyond the paper: inside an intersection, a crossing of its boundary (or, in
  /// one intersection, the other end) in line of sight of the point (the straight
  /// segment passable on the potential map and obstacle-free) is also reached by
  /// that segment, costing its integral of (1 + w p/p0), where that is below the
  /// 8-connected grid path's cost. The grid's cost depends on the map's
  /// orientation (up to 8 % over the segment); the segment's does not
  /// (docs/design.md §3.8). false: the grid paths alone, as the paper.
  /// DEFAULT: true
  bool line_of_sight = true;
  /// When the road network gives no path (disconnected, closed lanes, a point
  /// that cannot be joined to a lane) but start and goal are connected in the
  /// inflated free space, plan on the whole-map grid and report kFallback.
  /// DEFAULT: true
  bool fallback = true;

  // --- reference line (docs/planning.md, "Smoothing") ---------------------------
  /// Smooth the output points into a reference line for a local planner: a sparse
  /// least-squares problem (second differences plus a pull towards the raw path,
  /// the ends of every leg fixed) under hard limits: every point and segment
  /// obstacle-free (static layer and the query's blocked areas), at most
  /// smooth_max_offset from the raw path, the heading along a lane within
  /// smooth_max_heading of the lane's. Off: the exact geometry. cost stays the
  /// raw path's; length is the output's. DEFAULT: false
  bool smooth = false;
  /// Largest distance of a smoothed point from the raw path. Unit: metres.
  /// Range: [0, 10]. DEFAULT: 0.3
  double smooth_max_offset = 0.3;
  /// Largest difference between the heading of a smoothed point on a lane and
  /// the lane's heading. Unit: radians. Range: [0, pi/2]. DEFAULT: 0.5236 (30 degrees)
  double smooth_max_heading = 0.5235987755982988;
  /// Weight of the pull towards the raw path against the second differences, per
  /// point: smaller is smoother (the turn spreads over about pull^-1/4 points).
  /// Tuned for spacing 0.1 on random demo-garage queries (docs/planning.md,
  /// "Smoothing"). Range: (0, 1e6]. DEFAULT: 0.001
  double smooth_pull = 0.001;

  // --- drivable line (docs/planning.md, "Drivable reference line") -----------
  /// The tightest turn the robot can drive forward. When > 0 the output is
  /// rebuilt as a drivable line: arcs of at least this radius and straight
  /// pieces (Dubins curves) through poses along the planned path, each curve
  /// obstacle-free (static layer inflated by robot_radius, the query's blocked
  /// areas) and inside the passable areas; the discrete curvature of the output
  /// stays within 1/min_turn_radius (+1 %). The start and goal headings of the
  /// request are met, via-points are passed through with a heading of the
  /// planner's choice. Where no such curve is free the raw corner (or a turn in
  /// place) is kept and PlanResult::warnings says where. Replaces `smooth`.
  /// 0: the raw geometry, turns in place at a given start and goal heading.
  /// Unit: metres. Range: [0, 100]. DEFAULT: 0
  double min_turn_radius = 0.0;
  /// Beyond the paper's f_theta: metres of cost per radian of turn in place at a
  /// start or goal whose heading is given, counted in the choice of the straight
  /// cut (min_turn_radius 0). 0: the paper's Eq. (1) without the angle term.
  /// Unit: metres per radian. Range: [0, 100]. DEFAULT: 0
  double turn_weight = 0.0;

  /// Fill PlanResult::metrics (compute_metrics of the path, laneplan/metrics.hpp).
  /// Off by default: it asks for the closest lanes of every output point, which
  /// on a Case 1 path costs about a thousand times the plan itself; the writers of
  /// laneplan/plan_output.hpp compute them when a result has none. DEFAULT: false
  bool metrics = false;
};

enum class PlanStatus {
  kOk,
  kStartOutsideMap,
  kGoalOutsideMap,
  kStartInObstacle,
  kGoalInObstacle,
  kStartNotMappable,  ///< no obstacle-free cut from the start to a usable lane
  kGoalNotMappable,
  kNoPath,          ///< start and goal are not connected on the road network (nor, with
                    ///< PlannerOptions::fallback, in the inflated free space)
  kViaOutsideMap,   ///< a via-point is off the map or not a finite point
  kViaInObstacle,   ///< a via-point is in an obstacle, within robot_radius of one,
                    ///< or in a blocked area of the request
  kViaNotMappable,  ///< no obstacle-free cut between a via-point and a usable lane
};

/// "ok", "start_outside_map", ..., "no_path".
const char* to_string(PlanStatus status);

/// Where start and goal lie, as the planner classified the query.
enum class PlanCase {
  kCase1,  ///< both in passages or parking areas
  kCase2,  ///< both in intersections (different ones)
  kPassageToIntersection,
  kIntersectionToPassage,
  kSameIntersection,
  kFallback,  ///< planned on the whole-map grid, not the road network
};

/// "paper_rules", "projection_only".
const char* to_string(ReverseMapping mapping);

/// "exact", "piecewise".
const char* to_string(IntersectionMode mode);

/// "case1", "case2", "passage_to_intersection", ... "fallback".
const char* to_string(PlanCase plan_case);

/// What one query asks for (Planner::plan(const PlanRequest&)). Closures and
/// blocked areas hold for this query only: the Map is not changed.
struct PlanRequest {
  Pose2 start;
  Pose2 goal;
  /// start.theta (goal.theta) is the robot's heading there, to be met: by a turn
  /// in place (PlanResult::turn_in_place) or, with min_turn_radius, by the curve.
  /// false: the heading is free (the path's own direction). A heading that is
  /// not finite is a UsageError.
  bool start_heading = false;
  bool goal_heading = false;
  /// Points the path passes through, in order. Each leg (start -> via[0] -> ...
  /// -> goal) is planned exactly as a plan of its own would be.
  std::vector<Pose2> via;
  /// Lane feature ids (properties.id, or "#<index>" for a feature without one)
  /// not travelled in this query. An unknown id is a UsageError.
  std::vector<std::string> closed_lanes;
  /// Areas blocked in this query (a parked car, a wet floor), metres, each a
  /// simple polygon of 3 or more vertices (not repeating the first). Inflated by
  /// the map's robot_radius: a lane or cut that comes within it is not used, and
  /// grid cells whose centre comes within robot_radius + half a cell diagonal are
  /// lethal (intersections and the fallback). A polygon that is not simple, has
  /// fewer than 3 vertices or a coordinate that is not finite is a UsageError.
  std::vector<Ring> blocked;
};

/// One output point: position, heading of travel, and the lane it runs along.
struct PathPoint {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;        ///< radians, direction of travel
  LaneIndex lane = kNoLane;  ///< kNoLane on a cut or a connection gap
};

using Path = std::vector<PathPoint>;

struct PlanTiming {
  double total_us = 0.0;    ///< the whole plan() call, metrics included
  double mapping_us = 0.0;  ///< classify + map start/goal onto lanes
  double search_us = 0.0;   ///< graph search
  double path_us = 0.0;     ///< building the output points
};

/// One time over repeated runs, microseconds.
struct TimeSummary {
  double median = 0.0;  ///< of an even number of runs, the mean of the middle two
  double min = 0.0;
  double max = 0.0;
};

/// The times of repeated plans of one query (laneplan plan --repeat), per phase
/// of PlanTiming.
struct RunTimes {
  int runs = 0;
  TimeSummary total;
  TimeSummary mapping;
  TimeSummary search;
  TimeSummary path;
};

/// The summary of the runs' timings; all zero for none.
RunTimes summarize(const std::vector<PlanTiming>& timings);

/// Path metrics of Sec. IV (docs/design.md §3.12, laneplan/metrics.hpp).
struct PathMetrics {
  double length = 0.0;  ///< l: sum of segment lengths, metres
  /// Mean distance of the points to their closest lane, metres; NaN (not
  /// defined) when the map has no lane.
  double d_e = 0.0;
  /// Mean |heading - closest lane heading| in [0, pi], radians; NaN when the map
  /// has no lane.
  double theta_e = 0.0;
  std::size_t points = 0;
};

/// Discrete curvature of a path: at every interior point with both neighbouring
/// segments longer than 1e-9 m, the turning angle divided by the mean length of
/// those segments. Unit: 1/metre. Both 0 for a path of fewer than 3 points.
struct PathCurvature {
  double max = 0.0;
  double rms = 0.0;
};

/// Something the plan could not do as asked (a curve of min_turn_radius that
/// does not fit), and where: the plan is returned all the same.
struct PlanWarning {
  Point2 where;         ///< map frame, metres
  std::string message;  ///< what and why, naming the point (start, via k, goal)
};

/// Turns in place the robot makes, radians, counter-clockwise positive, in
/// (-pi, pi]: at the start from its heading to the path's first direction, at
/// the goal from the path's last direction to the goal heading. 0 where the
/// heading is free or a curve meets it.
struct TurnInPlace {
  double start = 0.0;
  double goal = 0.0;
};

/// One leg of a planned route: start -> via[0], via[k-1] -> via[k], ... -> goal.
struct PlanLeg {
  PlanStatus status = PlanStatus::kNoPath;
  std::string message;  ///< why, for a status other than kOk
  PlanCase plan_case = PlanCase::kCase1;
  double length = 0.0;  ///< metres, of the leg's output points
  double cost = 0.0;    ///< as PlanResult::cost
  /// The leg's points are path[first_point .. last_point] (the joint point is
  /// shared with the next leg).
  std::size_t first_point = 0;
  std::size_t last_point = 0;
  std::vector<Point2> start_cut;  ///< as PlanResult::start_cut, for this leg
  std::vector<Point2> goal_cut;
  std::vector<LaneIndex> lanes;  ///< the lanes travelled in this leg, in order
};

struct PlanResult {
  PlanStatus status = PlanStatus::kNoPath;
  std::string message;  ///< why, for a status other than kOk
  Path path;            ///< empty unless kOk
  double length = 0.0;  ///< metres, of the planned geometry
  /// What the planner minimised: metres along lanes and straight cuts plus the
  /// weighted grid cost (metres x (1 + w p/p0)) inside intersections or on the
  /// fallback grid.
  double cost = 0.0;
  PlanCase plan_case = PlanCase::kCase1;
  PlanTiming timing;
  /// Start cut (p_s -> match) and goal cut (match -> p_g); empty on failure. From a
  /// point inside an intersection the "cut" is the grid polyline to the exit (from
  /// the entry).
  std::vector<Point2> start_cut;
  std::vector<Point2> goal_cut;
  /// The lanes travelled, in order (every leg's, one after the other).
  std::vector<LaneIndex> lanes;
  /// One entry per leg (one for a plan without via-points). On failure, the legs
  /// planned so far and the failing one last.
  std::vector<PlanLeg> legs;
  /// Of the output path, smoothed or not.
  PathCurvature curvature;
  TurnInPlace turn_in_place;
  /// Empty unless min_turn_radius could not be met everywhere (PlanWarning).
  std::vector<PlanWarning> warnings;
  /// With PlannerOptions::metrics: compute_metrics(map, path) on the Planner's
  /// Map (laneplan/metrics.hpp), of the empty path on failure. Else none.
  std::optional<PathMetrics> metrics;

  bool ok() const { return status == PlanStatus::kOk; }
};

class Planner {
 public:
  /// Throws UsageError for a null map or options out of range.
  explicit Planner(std::shared_ptr<const Map> map, PlannerOptions options = {});

  /// Plans from start to goal (their headings are not constrained).
  /// Never throws for a query: failures are statuses.
  PlanResult plan(const Pose2& start, const Pose2& goal) const;
  /// Plans a request: via-points, closures and blocked areas. The total cost and
  /// length are the legs' sums. Throws UsageError for an unknown lane id or a
  /// blocked polygon that is not a simple polygon of finite points; every other
  /// failure is a status, naming the point (start, via k, goal).
  PlanResult plan(const PlanRequest& request) const;

  const PlannerOptions& options() const { return options_; }
  const Map& map() const { return *map_; }

 private:
  std::shared_ptr<const Map> map_;
  /// What the stages plan on: map_ itself, or its local frame far from the origin.
  std::shared_ptr<const Map> local_;
  PlannerOptions options_;
};

/// Throws UsageError naming the first option out of range, its value and its
/// range, as planner_option_specs() gives them (laneplan/planner_options.hpp).
void validate(const PlannerOptions& options);

/// Builds now what queries otherwise build on first use: the cost field of every
/// boundary crossing of the map's intersections (Case 2) and the whole-map
/// fallback grid. For a robot that wants every query, the first included, at its
/// steady-state latency. Safe to call from many threads, and more than once.
void prepare_grids(const Map& map);

/// Throws UsageError naming the first blocked polygon (by index) that has fewer
/// than 3 vertices, a coordinate that is not finite, a repeated vertex, a zero
/// area or crossing edges, or more than 1000 vertices; or when the polygons have
/// more than 10000 vertices in all.
void validate_blocked(const std::vector<Ring>& blocked);

}  // namespace laneplan
