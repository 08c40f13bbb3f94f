// Planner::plan in stages (docs/planning.md): check and classify start and goal,
// their candidates (plan/candidates.cpp, plan/intersection_access.cpp), the search
// (plan/lane_search.cpp, and the direct grid path inside one intersection), the
// failure and fallback (plan/fallback.cpp), the assembly of the pieces and the
// densified output (plan/assembly.cpp).
#include "laneplan/planner.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/geometry.hpp"
#include "laneplan/error.hpp"
#include "laneplan/metrics.hpp"
#include "map/map_impl.hpp"
#include "plan/assembly.hpp"
#include "plan/candidates.hpp"
#include "plan/drivable.hpp"
#include "plan/fallback.hpp"
#include "plan/intersection_access.hpp"
#include "plan/lane_search.hpp"
#include "plan/query_frame.hpp"
#include "plan/query_limits.hpp"
#include "plan/smoothing.hpp"

namespace laneplan {

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk:
      return "ok";
    case PlanStatus::kStartOutsideMap:
      return "start_outside_map";
    case PlanStatus::kGoalOutsideMap:
      return "goal_outside_map";
    case PlanStatus::kStartInObstacle:
      return "start_in_obstacle";
    case PlanStatus::kGoalInObstacle:
      return "goal_in_obstacle";
    case PlanStatus::kStartNotMappable:
      return "start_not_mappable";
    case PlanStatus::kGoalNotMappable:
      return "goal_not_mappable";
    case PlanStatus::kNoPath:
      return "no_path";
    case PlanStatus::kViaOutsideMap:
      return "via_outside_map";
    case PlanStatus::kViaInObstacle:
      return "via_in_obstacle";
    case PlanStatus::kViaNotMappable:
      return "via_not_mappable";
  }
  return "unknown";
}

const char* to_string(PlanCase plan_case) {
  switch (plan_case) {
    case PlanCase::kCase1:
      return "case1";
    case PlanCase::kCase2:
      return "case2";
    case PlanCase::kPassageToIntersection:
      return "passage_to_intersection";
    case PlanCase::kIntersectionToPassage:
      return "intersection_to_passage";
    case PlanCase::kSameIntersection:
      return "same_intersection";
    case PlanCase::kFallback:
      return "fallback";
  }
  return "unknown";
}

const char* to_string(SearchMode mode) {
  switch (mode) {
    case SearchMode::kHierarchy:
      return "hierarchy";
    case SearchMode::kMultiSource:
      return "multi_source";
    case SearchMode::kBranchAndBound:
      return "branch_and_bound";
    case SearchMode::kBruteForce:
      return "brute_force";
  }
  return "unknown";
}

const char* to_string(ReverseMapping mapping) {
  return mapping == ReverseMapping::kPaperRules ? "paper_rules" : "projection_only";
}

const char* to_string(IntersectionMode mode) {
  return mode == IntersectionMode::kExact ? "exact" : "piecewise";
}

// validate(PlannerOptions) is in plan/planner_options.cpp, on the spec table.

Planner::Planner(std::shared_ptr<const Map> map, PlannerOptions options)
    : map_(std::move(map)), options_(options) {
  if (!map_) throw UsageError("Planner needs a map (got a null pointer)");
  validate(options_);
  local_ = detail::MapAccess::local_frame(*map_);
  if (!local_) local_ = map_;
}

namespace {

using detail::Candidate;
using detail::End;
using detail::Piece;
using detail::Route;
using Clock = std::chrono::steady_clock;

using detail::kInf;

double us_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

PlanResult fail(PlanResult r, PlanStatus s, std::string message, Clock::time_point t0) {
  r.status = s;
  r.message = std::move(message);
  r.path.clear();
  r.timing.total_us = us_since(t0);
  return r;
}

/// A point of the query as the caller wrote it: in the map frame.
std::string fmt_point(const Map& map, const char* what, const Pose2& p) {
  const Point2 m = detail::to_map_frame(map, {p.x, p.y});
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s (%.3f, %.3f)", what, m.x, m.y);
  return buf;
}

/// Which point of a request: the start, via-point k, or the goal.
struct Which {
  enum Kind { kStart, kVia, kGoal } kind;
  std::size_t via = 0;

  std::string name() const {
    return kind == kStart ? "start" : (kind == kGoal ? "goal" : "via " + std::to_string(via));
  }
  PlanStatus outside() const {
    return kind == kStart
               ? PlanStatus::kStartOutsideMap
               : (kind == kGoal ? PlanStatus::kGoalOutsideMap : PlanStatus::kViaOutsideMap);
  }
  PlanStatus in_obstacle() const {
    return kind == kStart
               ? PlanStatus::kStartInObstacle
               : (kind == kGoal ? PlanStatus::kGoalInObstacle : PlanStatus::kViaInObstacle);
  }
};

/// Checks one point of a request; returns a failure status or kOk.
PlanStatus check_point(const detail::QueryLimits& q, const Pose2& p, const Which& which,
                       std::string& message) {
  const Map& map = q.map();
  const std::string what = which.name();
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
    message = what + " is not a finite point";
    return which.outside();
  }
  if (!map.in_map({p.x, p.y})) {
    message = fmt_point(map, what.c_str(), p) + " is outside the map";
    return which.outside();
  }
  const StaticCell cell = map.static_cell({p.x, p.y});
  if (cell != StaticCell::kFree) {
    message = fmt_point(map, what.c_str(), p) + (cell == StaticCell::kObstacle
                                                     ? " is in an obstacle"
                                                     : " is within robot_radius of an obstacle");
    return which.in_obstacle();
  }
  const int block = q.blocked_at({p.x, p.y});
  if (block >= 0) {
    message = fmt_point(map, what.c_str(), p) + " is within robot_radius of blocked polygon " +
              std::to_string(block);
    return which.in_obstacle();
  }
  return PlanStatus::kOk;
}

/// Start and goal as the stages see them: points and their intersections (-1: none).
struct Ends {
  Point2 ps, pg;
  int xs = -1, xg = -1;
};

PlanCase classify(const Ends& e) {
  if (e.xs >= 0 && e.xg >= 0) return e.xs == e.xg ? PlanCase::kSameIntersection : PlanCase::kCase2;
  if (e.xs >= 0) return PlanCase::kIntersectionToPassage;
  if (e.xg >= 0) return PlanCase::kPassageToIntersection;
  return PlanCase::kCase1;
}

std::vector<Candidate> candidates_of(const detail::QueryLimits& q, const PlannerOptions& o,
                                     Point2 p, int x, End end, std::optional<double> heading) {
  if (x < 0) return detail::map_point(q, o, p, end, heading);
  std::vector<Candidate> out = detail::intersection_candidates(q, o, p, x, end);
  // With a radius, the grid accesses compete by the curve onto their lane too
  // (exact mode: the piecewise one chooses by graph length alone).
  if (heading && o.min_turn_radius > 0 && o.intersection_mode == IntersectionMode::kExact) {
    for (Candidate& c : out) {
      c.turn_cost = detail::heading_cost(o, p, *heading, c, q.map().lane(c.lane).heading, end);
      c.cut += c.turn_cost;
      c.cost += c.turn_cost;
    }
  }
  if (o.on_lane_tolerance > 0) {
    const std::vector<Candidate> on_lane = detail::on_lane_candidates(q, o, p, end, heading);
    out.insert(out.end(), on_lane.begin(), on_lane.end());
  }
  return out;
}

/// What the search stage found: a route on the network and, in one intersection,
/// the direct grid path; the direct path wins when the route is not found.
struct Found {
  Route route;
  detail::DirectPath direct;
};

Found search_stage(const detail::QueryLimits& q, const PlannerOptions& o, const Ends& e,
                   const std::vector<Candidate>& S, const std::vector<Candidate>& G) {
  Found f;
  const bool exact = o.intersection_mode == IntersectionMode::kExact;
  if (e.xs >= 0 && e.xs == e.xg)
    f.direct = detail::direct_path(q, e.xs, e.ps, e.pg, o.line_of_sight);
  if (S.empty() || G.empty()) return f;
  f.route = detail::search_lanes(q, o, S, G, e.pg, exact ? f.direct.cost : kInf, exact);
  // Piecewise: the route was chosen by graph length; its real total decides
  // against the direct path.
  if (f.route.found && !exact && f.direct.cost < kInf) {
    const Route& r = f.route;
    const double total = r.cost - S[r.start].cut - G[r.goal].cut + detail::access_cost(S[r.start]) +
                         detail::access_cost(G[r.goal]);
    if (f.direct.cost <= total) f.route = Route{};
  }
  return f;
}

/// Why the network gave no route, as a status and a message.
PlanStatus why_no_route(const Map& map, const Ends& e, const Which& from, const Which& to,
                        const Pose2& start, const Pose2& goal, const std::vector<Candidate>& S,
                        const std::vector<Candidate>& G, std::string& what) {
  if (S.empty()) {
    what = fmt_point(map, from.name().c_str(), start) +
           (e.xs >= 0 ? ": no exit of its intersection is reachable on the grid"
                      : ": no obstacle-free cut to a usable lane");
    return from.kind == Which::kVia ? PlanStatus::kViaNotMappable : PlanStatus::kStartNotMappable;
  }
  if (G.empty()) {
    what = fmt_point(map, to.name().c_str(), goal) +
           (e.xg >= 0 ? ": no entry of its intersection reaches it on the grid"
                      : ": no obstacle-free cut from a usable lane");
    return to.kind == Which::kVia ? PlanStatus::kViaNotMappable : PlanStatus::kGoalNotMappable;
  }
  what = to.name() + " is not reachable from " + from.name() + " on the road network";
  return PlanStatus::kNoPath;
}

/// The pieces of a found route: start access, lanes and gaps, goal access.
void assemble_route(const detail::QueryLimits& q, const Ends& e, const std::vector<Candidate>& S,
                    const std::vector<Candidate>& G, const Route& route, PlanResult& r,
                    std::vector<Piece>& pieces) {
  const Map& map = q.map();
  const Candidate& cs = S[route.start];
  const Candidate& cg = G[route.goal];
  // The turns in place the cuts counted are added again for the path as built
  // (turn_in_place below), with any a grid access makes.
  r.cost = route.cost - cs.cut - cg.cut + detail::access_cost(cs) + detail::access_cost(cg) -
           (cs.field >= 0 ? 0.0 : cs.turn_cost) - (cg.field >= 0 ? 0.0 : cg.turn_cost);
  r.start_cut = cs.field >= 0 ? detail::access_polyline(q, e.ps, e.xs, cs, End::kStart)
                              : std::vector<Point2>{e.ps, cs.match};
  r.goal_cut = cg.field >= 0 ? detail::access_polyline(q, e.pg, e.xg, cg, End::kGoal)
                             : std::vector<Point2>{cg.match, e.pg};
  detail::append_polyline(r.start_cut, pieces);
  detail::append_route(map, route, cs, cg, pieces, r.lanes);
  detail::append_polyline(r.goal_cut, pieces);
}

/// One leg, from a checked point to a checked point: the stages of
/// docs/planning.md on the query's limits.
/// `hs`, `hg`: the start's and goal's given headings (the request's ends only).
PlanResult plan_leg(const detail::QueryLimits& q, const PlannerOptions& o, const Pose2& start,
                    const Pose2& goal, const Which& from, const Which& to, std::optional<double> hs,
                    std::optional<double> hg) {
  const detail::LegJoints joints{from.kind == Which::kVia, to.kind == Which::kVia};
  const auto t0 = Clock::now();
  PlanResult r;
  const Map& map = q.map();
  Ends e{{start.x, start.y}, {goal.x, goal.y}};
  e.xs = detail::intersection_index(map, e.ps);
  e.xg = detail::intersection_index(map, e.pg);
  r.plan_case = classify(e);
  if (e.ps == e.pg) {
    r.status = PlanStatus::kOk;
    r.path.push_back({e.ps.x, e.ps.y, start.theta, kNoLane});
    r.timing.total_us = us_since(t0);
    return r;
  }
  const std::vector<Candidate> S = candidates_of(q, o, e.ps, e.xs, End::kStart, hs);
  const std::vector<Candidate> G = candidates_of(q, o, e.pg, e.xg, End::kGoal, hg);
  r.timing.mapping_us = us_since(t0);

  auto t1 = Clock::now();
  const Found found = search_stage(q, o, e, S, G);
  r.timing.search_us = us_since(t1);

  auto t2 = Clock::now();
  std::vector<Piece> pieces;
  if (found.route.found) {
    assemble_route(q, e, S, G, found.route, r, pieces);
  } else if (found.direct.cost < kInf) {
    r.start_cut = detail::direct_polyline(q, e.xs, found.direct, e.ps, e.pg);
    detail::append_polyline(r.start_cut, pieces);
    r.cost = found.direct.cost;
  } else {
    std::string what;
    const PlanStatus why = why_no_route(q.map(), e, from, to, start, goal, S, G, what);
    if (!o.fallback) return fail(std::move(r), why, what, t0);
    // Guaranteed result: the whole-map grid, if the free space connects them.
    detail::FallbackPath fb;
    const bool connected = detail::fallback_path(q, e.ps, e.pg, fb);
    r.timing.search_us = us_since(t1);
    if (!connected)
      return fail(std::move(r), why,
                  what + "; " + from.name() + " and " + to.name() +
                      " are not connected in the inflated free space",
                  t0);
    t2 = Clock::now();
    detail::append_polyline(fb.polyline, pieces);
    r.plan_case = PlanCase::kFallback;
    r.cost = fb.cost;
    r.message = what + "; planned on the whole-map grid";
  }
  detail::densify(pieces, o.spacing, start.theta, r.path);
  r.length = detail::length_of(pieces);
  if (o.smooth && !(o.min_turn_radius > 0)) {  // the drivable line replaces it
    r.path = detail::smooth_leg(map, r.path, o, detail::query_free(q), joints);
    r.length = detail::path_length(r.path);
  }
  r.status = PlanStatus::kOk;
  r.timing.path_us = us_since(t2);
  r.timing.total_us = us_since(t0);
  return r;
}

/// The leg's summary; its cuts and lanes are moved out of r.
PlanLeg leg_of(PlanResult& r) {
  PlanLeg leg;
  leg.status = r.status;
  leg.message = r.message;
  leg.plan_case = r.plan_case;
  leg.length = r.length;
  leg.cost = r.cost;
  leg.start_cut = std::move(r.start_cut);
  leg.goal_cut = std::move(r.goal_cut);
  leg.lanes = std::move(r.lanes);
  return leg;
}

/// Appends one planned leg to the whole: its points (the joint point once),
/// sums and lists.
void append_leg(PlanResult& leg_result, PlanResult& r) {
  PlanLeg leg = leg_of(leg_result);
  const Path& pts = leg_result.path;
  const std::size_t skip = r.path.empty() ? 0 : 1;
  leg.first_point = r.path.empty() ? 0 : r.path.size() - 1;
  if (r.path.empty()) {
    r.path = std::move(leg_result.path);  // the first leg: no copy
  } else {
    r.path.insert(r.path.end(),
                  pts.begin() + static_cast<std::ptrdiff_t>(std::min(skip, pts.size())), pts.end());
  }
  leg.last_point = r.path.empty() ? 0 : r.path.size() - 1;
  r.length += leg.length;
  r.cost += leg.cost;
  r.lanes.insert(r.lanes.end(), leg.lanes.begin(), leg.lanes.end());
  if (leg.plan_case == PlanCase::kFallback) {
    r.plan_case = PlanCase::kFallback;
    r.message += (r.message.empty() ? "" : "; ") + leg.message;
  }
  r.timing.mapping_us += leg_result.timing.mapping_us;
  r.timing.search_us += leg_result.timing.search_us;
  r.timing.path_us += leg_result.timing.path_us;
  r.legs.push_back(std::move(leg));
}

/// The direction the path leaves its first point in (from the end: arrives at
/// its last), or `none` when it has no segment.
double first_direction(const Path& path, bool from_end, double none) {
  const std::size_t n = path.size();
  for (std::size_t m = 1; m < n; ++m) {
    const PathPoint& a = from_end ? path[n - 1 - m] : path[0];
    const PathPoint& b = from_end ? path[n - 1] : path[m];
    const double dx = b.x - a.x, dy = b.y - a.y;
    if (std::hypot(dx, dy) > 1e-9) return std::atan2(dy, dx);
  }
  return none;
}

/// min_turn_radius 0: the given headings met by turns in place, each a point of
/// its own at the start (goal) with that heading.
void turn_in_place(const PlannerOptions& o, const PlanRequest& req, PlanResult& r) {
  if (req.start_heading && !r.path.empty()) {
    const double out = first_direction(r.path, false, req.start.theta);
    r.turn_in_place.start = detail::signed_turn(req.start.theta, out);
    PathPoint p = r.path.front();
    p.theta = req.start.theta;
    r.path.insert(r.path.begin(), p);
    r.path[1].theta = out;
    for (PlanLeg& leg : r.legs) {
      if (&leg != &r.legs.front()) ++leg.first_point;
      ++leg.last_point;
    }
  }
  if (req.goal_heading && !r.path.empty()) {
    // A path of one point (start == goal): the turn from the start's heading,
    // or none when that is free.
    const double in =
        first_direction(r.path, true, req.start_heading ? req.start.theta : req.goal.theta);
    r.turn_in_place.goal = detail::signed_turn(in, req.goal.theta);
    PathPoint p = r.path.back();
    p.theta = req.goal.theta;
    r.path.push_back(p);
    if (!r.legs.empty()) ++r.legs.back().last_point;
  }
  if (r.legs.empty() || !(o.turn_weight > 0)) return;
  r.legs.front().cost += o.turn_weight * std::abs(r.turn_in_place.start);
  r.legs.back().cost += o.turn_weight * std::abs(r.turn_in_place.goal);
  r.cost += o.turn_weight * (std::abs(r.turn_in_place.start) + std::abs(r.turn_in_place.goal));
}

/// Puts via-point v exactly on path[at], found within 1e-9 m of it (the line
/// merges points that close). The start, the goal and the previous via-point
/// (`held`, or none) stay where they are: next to them v becomes a point of its
/// own (a segment under 1e-9 m, which has no direction and no curvature).
void place_joint(Path& path, std::size_t& at, Point2 v, std::optional<std::size_t> held) {
  if (path[at].x == v.x && path[at].y == v.y) return;
  const std::size_t last = path.size() - 1;
  if (at == 0 || at == last || (held && *held == at)) {
    PathPoint p = path[at];
    p.x = v.x;
    p.y = v.y;
    at = at == last ? last : at + 1;
    path.insert(path.begin() + static_cast<std::ptrdiff_t>(at), p);
    return;
  }
  path[at].x = v.x;
  path[at].y = v.y;
}

/// min_turn_radius > 0: the path rebuilt as a drivable line; each leg's cost
/// grows by what its length grew (never below the raw plan's).
void drive(const detail::QueryLimits& q, const PlannerOptions& o, const PlanRequest& req,
           PlanResult& r) {
  std::vector<std::size_t> joints;
  for (std::size_t k = 0; k + 1 < r.legs.size(); ++k) joints.push_back(r.legs[k].last_point);
  detail::DrivableQuery dq;
  dq.radius = o.min_turn_radius;
  dq.spacing = o.spacing;
  dq.max_offset = o.smooth_max_offset;
  dq.start = req.start;
  dq.goal = req.goal;
  dq.start_heading = req.start_heading;
  dq.goal_heading = req.goal_heading;
  dq.free = detail::query_free(q);
  const Map& map = q.map();
  dq.passable = [&map](Point2 p) { return map.locate(p).has_value(); };
  std::vector<Point2> vias;
  vias.reserve(joints.size());
  for (const std::size_t j : joints) vias.push_back({r.path[j].x, r.path[j].y});
  detail::DrivableLine line = detail::drivable_line(r.path, joints, dq);
  // Each via-point is an output point: the legs end at its first one after the
  // last leg's end (a via-point on the start or goal included).
  line.joints.clear();
  std::size_t from = 0;
  for (const Point2 v : vias) {
    std::size_t at = from;
    while (at + 1 < line.path.size() &&
           std::hypot(line.path[at].x - v.x, line.path[at].y - v.y) > 1e-9)
      ++at;
    place_joint(line.path, at, v,
                line.joints.empty() ? std::nullopt : std::optional<std::size_t>(from));
    line.joints.push_back(at);
    from = at;
  }
  r.path = std::move(line.path);
  r.warnings = std::move(line.warnings);
  r.turn_in_place = line.turn_in_place;
  r.length = r.cost = 0;
  for (std::size_t k = 0; k < r.legs.size(); ++k) {
    PlanLeg& leg = r.legs[k];
    leg.first_point = k == 0 ? 0 : line.joints[k - 1];
    leg.last_point = k + 1 < r.legs.size() ? line.joints[k] : r.path.size() - 1;
    const Path part(r.path.begin() + static_cast<std::ptrdiff_t>(leg.first_point),
                    r.path.begin() + static_cast<std::ptrdiff_t>(leg.last_point) + 1);
    const double length = detail::path_length(part);
    leg.cost += std::max(0.0, length - leg.length);
    leg.length = length;
    r.length += leg.length;
    r.cost += leg.cost;
  }
}

}  // namespace

PlanResult Planner::plan(const Pose2& start, const Pose2& goal) const {
  PlanRequest request;
  request.start = start;
  request.goal = goal;
  return plan(request);
}

namespace {

/// Plans in the map's own frame: the map and the request near the origin.
PlanResult plan_in_frame(const Map& map, const PlannerOptions& options,
                         const PlanRequest& request) {
  const auto t0 = Clock::now();
  const detail::QueryLimits q(map, request.closed_lanes, request.blocked);
  std::vector<Pose2> points{request.start};
  std::vector<Which> which{{Which::kStart}};
  for (std::size_t k = 0; k < request.via.size(); ++k) {
    points.push_back(request.via[k]);
    which.push_back({Which::kVia, k});
  }
  points.push_back(request.goal);
  which.push_back({Which::kGoal});
  PlanResult r;
  std::string message;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const PlanStatus s = check_point(q, points[k], which[k], message);
    if (s != PlanStatus::kOk) return fail(std::move(r), s, message, t0);
  }
  const bool single = points.size() == 2;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    // A given heading weighs in the cuts' choice: the turns in place by
    // turn_weight, or with a radius the curve onto the lane.
    const bool weigh = options.turn_weight > 0 || options.min_turn_radius > 0;
    const std::optional<double> hs = weigh && k == 0 && request.start_heading
                                         ? std::optional<double>(request.start.theta)
                                         : std::nullopt;
    const std::optional<double> hg = weigh && k + 2 == points.size() && request.goal_heading
                                         ? std::optional<double>(request.goal.theta)
                                         : std::nullopt;
    PlanResult leg = plan_leg(q, options, points[k], points[k + 1], which[k], which[k + 1], hs, hg);
    if (k == 0) r.plan_case = leg.plan_case;
    if (!leg.ok()) {
      if (!single) leg.message = "leg " + std::to_string(k) + ": " + leg.message;
      r.legs.push_back(leg_of(leg));
      r.length = r.cost = 0;
      r.lanes.clear();
      r.start_cut.clear();
      r.goal_cut.clear();
      return fail(std::move(r), leg.status, leg.message, t0);
    }
    if (single) {
      r.start_cut = leg.start_cut;
      r.goal_cut = leg.goal_cut;
    } else {
      if (k == 0) r.start_cut = leg.start_cut;
      if (k + 2 == points.size()) r.goal_cut = leg.goal_cut;
    }
    append_leg(leg, r);
  }
  if (options.min_turn_radius > 0) {
    drive(q, options, request, r);
  } else {
    turn_in_place(options, request, r);
  }
  r.curvature = detail::curvature_of(r.path);
  r.status = PlanStatus::kOk;
  r.timing.total_us = us_since(t0);
  return r;
}

}  // namespace

PlanResult Planner::plan(const PlanRequest& request) const {
  const auto t0 = Clock::now();
  validate_blocked(request.blocked);
  if (request.start_heading && !std::isfinite(request.start.theta))
    throw UsageError("start heading (start.theta) is not finite");
  if (request.goal_heading && !std::isfinite(request.goal.theta))
    throw UsageError("goal heading (goal.theta) is not finite");
  PlanResult r;
  if (local_ == map_) {
    r = plan_in_frame(*map_, options_, request);
  } else {
    const Point2 offset = detail::impl_of(*map_).offset;
    r = plan_in_frame(*local_, options_, detail::moved(request, {-offset.x, -offset.y}));
    detail::move(r, offset);
  }
  // On the map as the caller gave it, so the figures are those of the path returned.
  if (options_.metrics) r.metrics = compute_metrics(*map_, r.path);
  r.timing.total_us = us_since(t0);  // the whole call, the metrics included
  return r;
}

}  // namespace laneplan
