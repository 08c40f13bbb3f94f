// plan_lane_tour: the lane graph as a plain arc list for the postman solver,
// the tour turned into output points, and the splice that joins a start to it.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "core/geometry.hpp"
#include "core/tolerance.hpp"
#include "cover/postman.hpp"
#include "cover/result_frame.hpp"
#include "laneplan/coverage.hpp"
#include "map/lane_graph.hpp"
#include "map/map_impl.hpp"
#include "plan/assembly.hpp"

namespace laneplan {

const char* to_string(TourLanes lanes) { return lanes == TourLanes::kAll ? "all" : "passages"; }

namespace {

using detail::distance;

/// The lane graph's edges with what each stands for.
struct TourGraph {
  std::size_t vertices = 0;
  std::vector<detail::Arc> arcs;
  std::vector<LaneIndex> lane;  ///< lane arc: its lane; gap arc: the lane it enters
  std::vector<char> is_gap;
  std::vector<std::size_t> arc_of_lane;  ///< per lane: its lane arc, SIZE_MAX if unusable
};

TourGraph tour_graph(const Map& map) {
  const detail::LaneGraph& g = detail::impl_of(map).network->graph();
  TourGraph t;
  t.vertices = boost::num_vertices(g);
  t.arc_of_lane.assign(map.lane_count(), SIZE_MAX);
  for (auto [e, end] = boost::edges(g); e != end; ++e) {
    const detail::LaneEdge& le = g[*e];
    const auto u = boost::source(*e, g), v = boost::target(*e, g);
    const bool gap = le.kind == detail::EdgeKind::kGap;
    const LaneIndex lane = detail::lane_of(gap ? v : u);
    if (!gap) t.arc_of_lane[static_cast<std::size_t>(lane)] = t.arcs.size();
    t.arcs.push_back({u, v, le.weight});
    t.lane.push_back(lane);
    t.is_gap.push_back(gap ? 1 : 0);
  }
  return t;
}

bool in_intersection(const Map& map, Point2 p) {
  for (const AreaRef& a : map.locate_all(p))
    if (a.kind == AreaKind::kIntersection) return true;
  return false;
}

/// The lane's midpoint in an intersection, boundary and the geometry tolerance
/// included (docs/design.md §3.15): a lane drawn along an intersection's edge
/// stays on the same side of the test however the map is turned. The midpoint is
/// also probed kLengthTolerance along and across the lane.
bool midpoint_in_intersection(const Map& map, const Lane& l) {
  const Point2 m = detail::lerp(l.start, l.end, 0.5);
  const double ux = std::cos(l.heading) * detail::kLengthTolerance;
  const double uy = std::sin(l.heading) * detail::kLengthTolerance;
  for (const Point2 p : {m, Point2{m.x + ux, m.y + uy}, Point2{m.x - ux, m.y - uy},
                         Point2{m.x - uy, m.y + ux}, Point2{m.x + uy, m.y - ux}})
    if (in_intersection(map, p)) return true;
  return false;
}

std::vector<std::size_t> required_arcs(const Map& map, const TourGraph& t, TourLanes which) {
  std::vector<std::size_t> out;
  for (const Lane& l : map.lanes()) {
    const std::size_t arc = t.arc_of_lane[static_cast<std::size_t>(l.index)];
    if (!l.usable() || arc == SIZE_MAX) continue;
    if (which == TourLanes::kPassages && midpoint_in_intersection(map, l)) continue;
    out.push_back(arc);
  }
  return out;
}

/// The walk from position `first` round to just before it, as path pieces.
void walk_pieces(const Map& map, const TourGraph& t, const std::vector<std::size_t>& walk,
                 std::size_t first, std::vector<detail::Piece>& pieces,
                 std::vector<LaneIndex>& lanes) {
  for (std::size_t n = 0; n < walk.size(); ++n) {
    const std::size_t k = walk[(first + n) % walk.size()];
    const Lane& l = map.lane(t.lane[k]);
    if (t.is_gap[k]) {
      pieces.push_back({map.lane(detail::lane_of(t.arcs[k].from)).end, l.start, l.index});
    } else {
      pieces.push_back({l.start, l.end, l.index});
      lanes.push_back(l.index);
    }
  }
}

/// Appends b's points to a, the joint point once.
void append_path(Path& a, const Path& b) {
  if (b.empty()) return;
  const bool joint = !a.empty() && a.back().x == b.front().x && a.back().y == b.front().y;
  a.insert(a.end(), b.begin() + (joint ? 1 : 0), b.end());
}

struct Splice {
  double cost = std::numeric_limits<double>::infinity();
  std::size_t position = 0;  ///< the gap arc of the walk replaced by the legs
  PlanResult out, back;
};

/// The cheapest gap of the walk to leave for the start and come back, exact:
/// gaps are tried in the order of a lower bound (straight-line distance at the
/// network's least cost per metre) until the bound passes the best.
Splice best_splice(const Planner& planner, const TourGraph& t, const std::vector<std::size_t>& walk,
                   Pose2 start) {
  const Map& map = planner.map();
  const double per_metre = detail::impl_of(map).network->min_cost_per_metre();
  const Point2 p{start.x, start.y};
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t i = 0; i < walk.size(); ++i) {
    const std::size_t k = walk[i];
    if (!t.is_gap[k]) continue;
    const Point2 in = map.lane(t.lane[k]).start;
    const Point2 from = map.lane(detail::lane_of(t.arcs[k].from)).end;
    order.emplace_back(per_metre * (distance(p, in) + distance(from, p)) - t.arcs[k].weight, i);
  }
  std::sort(order.begin(), order.end());
  std::map<LaneIndex, PlanResult> outs, backs;
  Splice best;
  for (const auto& [bound, i] : order) {
    if (bound >= best.cost) break;
    const std::size_t k = walk[i];
    const LaneIndex in = t.lane[k], from = detail::lane_of(t.arcs[k].from);
    auto o = outs.find(in);
    if (o == outs.end()) {
      const Point2 q = map.lane(in).start;
      o = outs.emplace(in, planner.plan(start, Pose2{q.x, q.y, map.lane(in).heading})).first;
    }
    if (!o->second.ok()) {
      if (best.out.status == PlanStatus::kNoPath) best.out = o->second;
      continue;
    }
    auto b = backs.find(from);
    if (b == backs.end()) {
      const Point2 q = map.lane(from).end;
      b = backs.emplace(from, planner.plan(Pose2{q.x, q.y, map.lane(from).heading}, start)).first;
    }
    if (!b->second.ok()) continue;
    const double cost = o->second.cost + b->second.cost - t.arcs[k].weight;
    if (cost < best.cost) best = {cost, i, o->second, b->second};
  }
  return best;
}

void fill_figures(const Map& map, const TourGraph& t, const std::vector<std::size_t>& required,
                  LaneTour& out) {
  std::vector<char> seen(map.lane_count(), 0);
  std::vector<char> needed(map.lane_count(), 0);
  for (std::size_t k : required) needed[static_cast<std::size_t>(t.lane[k])] = 1;
  for (LaneIndex i : out.lanes) {
    const auto u = static_cast<std::size_t>(i);
    if (!needed[u] || seen[u]) continue;
    seen[u] = 1;
    ++out.required;
    out.required_length += map.lane(i).length;
  }
  out.length = detail::path_length(out.path);
  out.deadhead = std::max(0.0, out.length - out.required_length);
}

}  // namespace

LaneTour plan_lane_tour(const Planner& planner, const LaneTourOptions& options) {
  if (auto far = detail::in_local_frame(planner, options, &plan_lane_tour)) return *far;
  const Map& map = planner.map();
  const TourGraph t = tour_graph(map);
  const std::vector<std::size_t> required = required_arcs(map, t, options.lanes);
  const detail::PostmanTour solved = detail::solve_postman(t.vertices, t.arcs, required);
  LaneTour out;
  for (std::size_t k : solved.unreachable) out.unreachable.push_back(t.lane[k]);
  std::sort(out.unreachable.begin(), out.unreachable.end());
  if (solved.walk.empty()) {
    out.message = required.empty() ? "the map has no usable lane to drive"
                                   : "no required lane lies on a closed route";
    return out;
  }
  out.bound = solved.bound;
  out.balance_bound = solved.balance_bound;
  out.tour_cost = out.cost = solved.cost;
  out.gap = std::max(0.0, solved.cost - solved.bound);
  out.parts = solved.parts;
  std::size_t first = 0;
  if (options.start) {
    Splice s = best_splice(planner, t, solved.walk, *options.start);
    if (!std::isfinite(s.cost)) {
      out.status = s.out.status == PlanStatus::kOk ? PlanStatus::kNoPath : s.out.status;
      out.message =
          s.out.message.empty() ? "the start cannot reach the tour and come back" : s.out.message;
      return out;
    }
    first = (s.position + 1) % solved.walk.size();
    out.cost = s.cost + solved.cost;
    out.leg_out = std::move(s.out);
    out.leg_back = std::move(s.back);
  }
  std::vector<detail::Piece> pieces;
  std::vector<LaneIndex> tour_lanes;
  // With a start the gap at `first - 1` is replaced by the legs.
  walk_pieces(map, t, solved.walk, first, pieces, tour_lanes);
  if (options.start) pieces.pop_back();
  Path tour_path;
  detail::densify(pieces, planner.options().spacing, map.lane(tour_lanes.front()).heading,
                  tour_path);
  if (out.leg_out) {
    out.path = out.leg_out->path;
    out.lanes = out.leg_out->lanes;
  }
  append_path(out.path, tour_path);
  out.lanes.insert(out.lanes.end(), tour_lanes.begin(), tour_lanes.end());
  if (out.leg_back) {
    append_path(out.path, out.leg_back->path);
    out.lanes.insert(out.lanes.end(), out.leg_back->lanes.begin(), out.leg_back->lanes.end());
  }
  fill_figures(map, t, required, out);
  out.status = PlanStatus::kOk;
  return out;
}

}  // namespace laneplan
