// Planning (paper Sec. III-B, Alg. 2 and 3) with the exact searches of DESIGN.md
// §3. A start in a passage or parking area is joined to the network at (lane, t)
// through a straight cut; a start inside an intersection through a grid path to
// one of its exits (the cost read from the exit's stored field). The goal is left
// the same way, through a cut or from an entry. One graph search runs from the
// end nodes of the start lanes to the start nodes of the goal lanes, seeded with
// the access costs, so the total is minimal over every combination. Same
// intersection: the direct grid path competes too. When the network gives
// nothing, the whole-map grid does (fallback).
#include "laneplan/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/property_map/function_property_map.hpp>

#include "grid_path.hpp"
#include "grid_search.hpp"
#include "laneplan/error.hpp"
#include "map_impl.hpp"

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

void validate(const PlannerOptions& o) {
  if (!(o.spacing > 0 && o.spacing <= 100))
    throw UsageError("planner option spacing = " + std::to_string(o.spacing) +
                     " is out of range (0, 100] m");
  if (!(o.tie_tolerance >= 0 && o.tie_tolerance <= 1))
    throw UsageError("planner option tie_tolerance = " + std::to_string(o.tie_tolerance) +
                     " is out of range [0, 1] m");
  if (!(o.cut_radius >= 0 && o.cut_radius <= 100))
    throw UsageError("planner option cut_radius = " + std::to_string(o.cut_radius) +
                     " is out of range [0, 100] m");
  if (o.widen_lanes < 1 || o.widen_lanes > 1000)
    throw UsageError("planner option widen_lanes = " + std::to_string(o.widen_lanes) +
                     " is out of range [1, 1000]");
}

Planner::Planner(std::shared_ptr<const Map> map, PlannerOptions options)
    : map_(std::move(map)), options_(options) {
  if (!map_) throw UsageError("Planner needs a map (got a null pointer)");
  validate(options_);
}

namespace {

using detail::end_vertex;
using detail::GraphVertex;
using detail::LaneGraph;
using detail::start_vertex;
using Clock = std::chrono::steady_clock;

constexpr double kInf = std::numeric_limits<double>::infinity();

double dist(Point2 a, Point2 b) { return std::hypot(a.x - b.x, a.y - b.y); }
double us_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

Point2 at(const Lane& l, double t) {
  if (t <= 0) return l.start;
  if (t >= 1) return l.end;
  return {l.start.x + t * (l.end.x - l.start.x), l.start.y + t * (l.end.y - l.start.y)};
}

/// Where a cut meets the network: lane `lane` at parameter t (0 start, 1 end).
struct Candidate {
  LaneIndex lane = kNoLane;
  double t = 0.0;
  Point2 match;
  double cut = 0.0;   ///< access cost the search counts: the cut's length, or the
                      ///< grid cost (0 in piecewise mode)
  double cost = 0.0;  ///< start: seed at end(lane); goal: tail from start(lane)
  int field = -1;     ///< crossing index of a grid access, -1 for a straight cut
  double grid = 0.0;  ///< grid access cost (weighted metres), when field >= 0
};

enum class End { kStart, kGoal };

/// A member of Psi: a closest lane, or a reverse lane of one.
struct PsiLane {
  LaneIndex lane;
  bool reverse_only;  ///< only a reverse lane of the closest ones
};

/// Sorts Psi by lane and keeps one entry per lane; a lane that is both closest
/// and reverse counts as closest.
void unique_psi(std::vector<PsiLane>& psi) {
  std::sort(psi.begin(), psi.end(), [](const PsiLane& a, const PsiLane& b) {
    return a.lane != b.lane ? a.lane < b.lane : a.reverse_only < b.reverse_only;
  });
  psi.erase(std::unique(psi.begin(), psi.end(),
                        [](const PsiLane& a, const PsiLane& b) { return a.lane == b.lane; }),
            psi.end());
}

/// Psi: the given lanes (the closest ones, all tied) and their reverse lanes.
std::vector<PsiLane> psi_of(const Map& map, const std::vector<LaneDistance>& near) {
  std::vector<PsiLane> psi;
  for (const LaneDistance& d : near) {
    psi.push_back({d.lane, false});
    for (LaneIndex r : map.reverse_lanes(d.lane)) psi.push_back({r, true});
  }
  unique_psi(psi);
  return psi;
}

/// The mapping rules of Sec. III-B 1) and 2) for lane k of Psi, with the goal's
/// "before the start" rule taken as the predecessors' end nodes (docs/design.md).
/// Under ReverseMapping::kProjectionOnly a reverse lane gives a candidate only
/// where p projects onto it. Every cut is obstacle-checked; its length is part of
/// the cost, so a long cut is taken only when it shortens the whole path.
void add_candidates(const Map& map, const PlannerOptions& o, Point2 p, const PsiLane& k_in, End end,
                    std::vector<Candidate>& out) {
  const LaneIndex k = k_in.lane;
  const Lane& lane = map.lane(k);
  const double dx = lane.end.x - lane.start.x, dy = lane.end.y - lane.start.y;
  const double len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? ((p.x - lane.start.x) * dx + (p.y - lane.start.y) * dy) / len2 : 0;
  if (k_in.reverse_only && o.reverse_mapping == ReverseMapping::kProjectionOnly && (t < 0 || t > 1))
    return;
  auto add = [&](LaneIndex i, double ti) {
    const Lane& l = map.lane(i);
    if (!l.usable()) return;
    Candidate c;
    c.lane = i;
    c.t = ti;
    c.match = at(l, ti);
    c.cut = dist(p, c.match);
    const bool clear =
        end == End::kStart ? map.segment_free(p, c.match) : map.segment_free(c.match, p);
    if (!clear) return;
    c.cost = end == End::kStart ? c.cut + (1 - ti) * l.length : ti * l.length + c.cut;
    out.push_back(c);
  };
  if (t > 0 && t < 1) {
    add(k, t);
  } else if (end == End::kStart) {
    if (t <= 0) {
      add(k, 0);
    } else {
      for (LaneIndex u : map.successors(k)) add(u, 0);
    }
  } else {
    if (t >= 1) {
      add(k, 1);
    } else {
      for (LaneIndex v : map.predecessors(k)) add(v, 1);
    }
  }
}

/// Psi of p: the closest lanes, their reverse lanes and, with cut_radius, every
/// lane within it.
std::vector<PsiLane> psi_at(const Map& map, const PlannerOptions& o, Point2 p) {
  std::vector<PsiLane> psi = psi_of(map, map.closest_lanes(p, o.tie_tolerance));
  if (o.cut_radius > 0) {
    for (const LaneDistance& d : map.lanes_within(p, o.cut_radius)) psi.push_back({d.lane, false});
    unique_psi(psi);
  }
  return psi;
}

std::vector<Candidate> map_point(const Map& map, const PlannerOptions& o, Point2 p, End end) {
  std::vector<Candidate> out;
  for (const PsiLane& k : psi_at(map, o, p)) add_candidates(map, o, p, k, end, out);
  if (out.empty()) {
    // Every cut from Psi crosses an obstacle: widen to the nearest lanes.
    for (const PsiLane& k :
         psi_of(map, map.nearest_lanes(p, static_cast<std::size_t>(o.widen_lanes))))
      add_candidates(map, o, p, k, end, out);
  }
  std::sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) {
    return a.lane != b.lane ? a.lane < b.lane : (a.t != b.t ? a.t < b.t : a.cost < b.cost);
  });
  out.erase(std::unique(out.begin(), out.end(),
                        [](const Candidate& a, const Candidate& b) {
                          return a.lane == b.lane && a.t == b.t;
                        }),
            out.end());
  return out;
}

/// Per-thread search buffers, so a query neither allocates them nor clears the
/// whole graph: only the vertices the last search touched are reset.
struct Workspace {
  std::vector<double> dist;
  std::vector<GraphVertex> pred;
  std::vector<boost::default_color_type> color;
  std::vector<double> tail;
  std::vector<int> tail_of;  ///< goal candidate index per vertex, -1 none
  std::vector<int> seed_of;  ///< start candidate index per vertex, -1 none
  std::vector<GraphVertex> sources;
  std::vector<GraphVertex> touched;  ///< every vertex whose entries changed

  void reset(std::size_t n) {
    if (dist.size() != n) {
      dist.assign(n, kInf);
      pred.resize(n);
      for (std::size_t v = 0; v < n; ++v) pred[v] = v;
      color.assign(n, boost::white_color);
      tail.assign(n, kInf);
      tail_of.assign(n, -1);
      seed_of.assign(n, -1);
    } else {
      for (GraphVertex v : touched) {
        dist[v] = kInf;
        pred[v] = v;
        color[v] = boost::white_color;
        tail[v] = kInf;
        tail_of[v] = -1;
        seed_of[v] = -1;
      }
    }
    touched.clear();
    sources.clear();
  }
};

/// Relaxations that cannot beat the bound become +inf, so the queue drains
/// without growing: a bounded Dijkstra without exceptions.
struct BoundedPlus {
  const double* bound;
  double operator()(double d, double w) const {
    const double s = d + w;
    return s >= *bound ? kInf : s;
  }
};

/// Straight-line distance without hypot's overflow care (coordinates are < 1e6).
double fast_dist(Point2 a, Point2 b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return std::sqrt(dx * dx + dy * dy);
}

/// One search from the seeds in ws.sources. For every settled vertex with a
/// finite tail, total = cost + tail; best keeps the minimum.
///
/// heuristic_goal == nullptr: Dijkstra; with `bounded`, relaxations at or above
/// best - min_tail are cut (no later vertex can beat best).
/// heuristic_goal != nullptr: A* as Dijkstra on reduced costs w + h(v) - h(u),
/// h = straight-line distance to the goal, which no lane path plus goal cut can
/// beat (admissible and consistent), so the first bound best stays exact. Then
/// ws.dist holds cost + h and seeds must include h.
void run_search(const LaneGraph& g, const std::vector<Point2>& points, Workspace& ws, double& best,
                GraphVertex& best_vertex, double min_tail, bool bounded,
                const Point2* heuristic_goal) {
  double bound = !bounded ? kInf : (heuristic_goal ? best : best - min_tail);
  auto h = [&](GraphVertex v) {
    if (!heuristic_goal) return 0.0;
    return fast_dist(points[v], *heuristic_goal);
  };
  struct Vis : boost::default_dijkstra_visitor {
    Workspace* ws;
    double* best;
    GraphVertex* best_vertex;
    double* bound;
    double min_tail;
    bool bounded;
    bool astar;
    const decltype(h)* hf;
    void discover_vertex(GraphVertex u, const LaneGraph&) const { ws->touched.push_back(u); }
    void examine_vertex(GraphVertex u, const LaneGraph&) const {
      if (ws->tail[u] == kInf) return;
      const double total = ws->dist[u] - (*hf)(u) + ws->tail[u];
      if (total < *best) {
        *best = total;
        *best_vertex = u;
        if (bounded) *bound = astar ? *best : *best - min_tail;
      }
    }
  } vis;
  vis.ws = &ws;
  vis.best = &best;
  vis.best_vertex = &best_vertex;
  vis.bound = &bound;
  vis.min_tail = min_tail;
  vis.bounded = bounded;
  vis.astar = heuristic_goal != nullptr;
  vis.hf = &h;
  const auto index = boost::get(boost::vertex_index, g);
  const auto weight = boost::get(boost::edge_weight, g);
  // Reduced costs; rounding may make an edge straight at the goal a hair
  // negative, so clamp at zero.
  auto reduced = boost::make_function_property_map<detail::LaneGraph::edge_descriptor, double>(
      [&](const detail::LaneGraph::edge_descriptor& e) {
        const double w = boost::get(weight, e);
        if (!heuristic_goal) return w;
        return std::max(0.0, w + h(boost::target(e, g)) - h(boost::source(e, g)));
      });
  boost::dijkstra_shortest_paths_no_init(
      g, ws.sources.begin(), ws.sources.end(),
      boost::make_iterator_property_map(ws.pred.begin(), index),
      boost::make_iterator_property_map(ws.dist.begin(), index), reduced, index,
      std::less<double>(), BoundedPlus{&bound}, 0.0, vis,
      boost::make_iterator_property_map(ws.color.begin(), index));
}

struct Route {
  bool found = false;
  double cost = kInf;
  int start = -1, goal = -1;          ///< candidate indices
  std::vector<GraphVertex> vertices;  ///< end(start lane) ... start(goal lane); empty if direct
};

/// `bound`: a total already available (the direct grid path in one intersection);
/// only routes below it are returned. `astar`: the straight-line heuristic is
/// admissible only when every tail is at least its straight distance to the goal,
/// which piecewise tails (graph length alone) are not.
Route search(const Map& map, const PlannerOptions& o, const std::vector<Candidate>& S,
             const std::vector<Candidate>& G, Point2 goal, double bound, bool astar) {
  Route route;
  route.cost = bound;
  // Direct: the goal lies ahead on the same lane.
  for (std::size_t i = 0; i < S.size(); ++i) {
    for (std::size_t j = 0; j < G.size(); ++j) {
      if (S[i].lane != G[j].lane || S[i].t > G[j].t) continue;
      const double c = S[i].cut + (G[j].t - S[i].t) * map.lane(S[i].lane).length + G[j].cut;
      if (c < route.cost) {
        route = Route{true, c, static_cast<int>(i), static_cast<int>(j), {}};
      }
    }
  }
  const LaneGraph& g = map.impl().network->graph();
  const std::size_t n = boost::num_vertices(g);
  static thread_local Workspace ws;

  auto extract = [&](GraphVertex target, double cost) {
    route.found = true;
    route.cost = cost;
    route.goal = ws.tail_of[target];
    route.vertices.clear();
    GraphVertex v = target;
    while (ws.pred[v] != v) {
      route.vertices.push_back(v);
      v = ws.pred[v];
    }
    route.vertices.push_back(v);
    std::reverse(route.vertices.begin(), route.vertices.end());
    route.start = ws.seed_of[v];
  };
  const std::vector<Point2>& points = map.impl().network->vertex_points();
  // h: added to seeds in A* mode (ws.dist holds cost + h there).
  auto seed = [&](int i, bool astar) {
    const GraphVertex v = end_vertex(S[i].lane);
    const double d = S[i].cost + (astar ? fast_dist(points[v], goal) : 0.0);
    if (d < ws.dist[v]) {
      if (ws.dist[v] == kInf) {
        ws.sources.push_back(v);
        ws.touched.push_back(v);
      }
      ws.dist[v] = d;
      ws.seed_of[v] = i;
    }
  };
  auto target = [&](int j) {
    const GraphVertex v = start_vertex(G[j].lane);
    if (G[j].cost < ws.tail[v]) {
      ws.tail[v] = G[j].cost;
      ws.tail_of[v] = j;
      ws.touched.push_back(v);
    }
  };

  if (o.mode == SearchMode::kMultiSource) {
    ws.reset(n);
    for (int i = 0; i < static_cast<int>(S.size()); ++i) seed(i, astar);
    double min_tail = kInf;
    for (int j = 0; j < static_cast<int>(G.size()); ++j) {
      target(j);
      min_tail = std::min(min_tail, G[j].cost);
    }
    double best = route.cost;
    GraphVertex best_vertex = 0;
    run_search(g, points, ws, best, best_vertex, min_tail, true, astar ? &goal : nullptr);
    if (best < route.cost) extract(best_vertex, best);
    return route;
  }
  // Pair loops: branch and bound (bound = best so far) or brute force (no bound).
  const bool bounded = o.mode == SearchMode::kBranchAndBound;
  for (int i = 0; i < static_cast<int>(S.size()); ++i) {
    for (int j = 0; j < static_cast<int>(G.size()); ++j) {
      ws.reset(n);
      seed(i, false);
      target(j);
      double best = bounded ? route.cost : kInf;
      GraphVertex best_vertex = 0;
      run_search(g, points, ws, best, best_vertex, G[j].cost, bounded, nullptr);
      if (best < route.cost) extract(best_vertex, best);
    }
  }
  return route;
}

/// Polyline pieces with the lane they run along.
struct Piece {
  Point2 a, b;
  LaneIndex lane;
};

void densify(const std::vector<Piece>& pieces, double spacing, double start_theta, Path& out) {
  out.clear();
  for (const Piece& pc : pieces) {
    const double len = dist(pc.a, pc.b);
    if (len <= 0) continue;
    const double theta = std::atan2(pc.b.y - pc.a.y, pc.b.x - pc.a.x);
    const int steps = std::max(1, static_cast<int>(std::ceil(len / spacing - 1e-9)));
    for (int s = 0; s < steps; ++s) {
      const double f = static_cast<double>(s) / steps;
      out.push_back(
          {pc.a.x + f * (pc.b.x - pc.a.x), pc.a.y + f * (pc.b.y - pc.a.y), theta, pc.lane});
    }
  }
  if (pieces.empty()) return;
  const Piece& last = pieces.back();
  if (out.empty()) {
    out.push_back({pieces.front().a.x, pieces.front().a.y, start_theta, kNoLane});
    return;
  }
  out.push_back({last.b.x, last.b.y, out.back().theta, last.lane});
}

PlanResult fail(PlanResult r, PlanStatus s, std::string message, Clock::time_point t0) {
  r.status = s;
  r.message = std::move(message);
  r.path.clear();
  r.timing.total_us = us_since(t0);
  return r;
}

std::string fmt_point(const char* what, const Pose2& p) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s (%.3f, %.3f)", what, p.x, p.y);
  return buf;
}

/// Checks start or goal; returns a failure status or kOk.
PlanStatus check_point(const Map& map, const Pose2& p, bool is_start, std::string& message) {
  const char* what = is_start ? "start" : "goal";
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
    message = std::string(what) + " is not a finite point";
    return is_start ? PlanStatus::kStartOutsideMap : PlanStatus::kGoalOutsideMap;
  }
  if (!map.in_map({p.x, p.y})) {
    message = fmt_point(what, p) + " is outside the map";
    return is_start ? PlanStatus::kStartOutsideMap : PlanStatus::kGoalOutsideMap;
  }
  const StaticCell cell = map.static_cell({p.x, p.y});
  if (cell != StaticCell::kFree) {
    message = fmt_point(what, p) + (cell == StaticCell::kObstacle
                                        ? " is in an obstacle"
                                        : " is within robot_radius of an obstacle");
    return is_start ? PlanStatus::kStartInObstacle : PlanStatus::kGoalInObstacle;
  }
  return PlanStatus::kOk;
}

/// Where a point lies: the crossings slot of its intersection, or -1 for a
/// passage, a parking area, the margin between areas, or an intersection without
/// a potential map.
int intersection_slot(const Map& map, Point2 p) {
  const auto a = map.locate(p);
  if (!a || a->kind != AreaKind::kIntersection) return -1;
  const detail::GridCache& grids = *map.impl().grids;
  const int slot = grids.crossings_of_area(a->index);
  return slot >= 0 && grids.potential_map(static_cast<std::size_t>(slot)) ? slot : -1;
}

PlanCase classify(int slot_s, int slot_g) {
  if (slot_s >= 0 && slot_g >= 0)
    return slot_s == slot_g ? PlanCase::kSameIntersection : PlanCase::kCase2;
  if (slot_s >= 0) return PlanCase::kIntersectionToPassage;
  if (slot_g >= 0) return PlanCase::kPassageToIntersection;
  return PlanCase::kCase1;
}

double centre_offset(const PotentialMap& pm, std::int32_t cell, Point2 p) {
  return dist(p, pm.cell_centre(cell % pm.width, cell / pm.width));
}

/// The static layer's check every smoothed grid piece must also pass.
std::function<bool(Point2, Point2)> static_free(const Map& map) {
  return [&map](Point2 a, Point2 b) { return map.segment_free(a, b); };
}

/// The exits (start) or entries (goal) of intersection `slot` as candidates, each
/// with its grid cost read from the crossing's field at p's cell, plus the straight
/// bits from p to its cell centre and from the crossing's cell centre to the
/// crossing.
std::vector<Candidate> intersection_candidates(const Map& map, const PlannerOptions& o, Point2 p,
                                               int slot, End end) {
  std::vector<Candidate> out;
  const detail::GridCache& grids = *map.impl().grids;
  const PotentialMap& pm = *grids.potential_map(static_cast<std::size_t>(slot));
  const std::int32_t cell = detail::cell_of(pm, p);
  if (cell < 0 || pm.combined[cell] == kLethal) return out;
  const detail::IntersectionCrossings& ic = map.impl().crossings[static_cast<std::size_t>(slot)];
  const detail::IntersectionFields& fields = grids.fields(static_cast<std::size_t>(slot));
  const double unit = detail::metres_per_unit(pm.resolution);
  const detail::CrossingKind want =
      end == End::kStart ? detail::CrossingKind::kExit : detail::CrossingKind::kEntry;
  constexpr std::uint32_t kMax32 = std::numeric_limits<std::uint32_t>::max();
  for (std::size_t k = 0; k < ic.crossings.size(); ++k) {
    const detail::BoundaryCrossing& c = ic.crossings[k];
    const detail::CrossingField& f = fields.fields[k];
    if (c.kind != want || !c.usable || f.cost.empty() || f.cost[cell] == kMax32) continue;
    const Lane& l = map.lane(c.lane);
    Candidate cand;
    cand.lane = c.lane;
    cand.t = c.t;
    cand.match = c.point;
    cand.field = static_cast<int>(k);
    cand.grid =
        f.cost[cell] * unit + centre_offset(pm, cell, p) + centre_offset(pm, f.cell, c.point);
    cand.cut = o.intersection_mode == IntersectionMode::kExact ? cand.grid : 0.0;
    cand.cost = end == End::kStart ? cand.cut + (1 - c.t) * l.length : c.t * l.length + cand.cut;
    out.push_back(cand);
  }
  return out;
}

/// The access cost a candidate really has (the objective's share).
double access_cost(const Candidate& c) { return c.field >= 0 ? c.grid : c.cut; }

/// Appends the polyline as pieces off the network.
void append_polyline(const std::vector<Point2>& poly, std::vector<Piece>& pieces) {
  for (std::size_t k = 1; k < poly.size(); ++k) pieces.push_back({poly[k - 1], poly[k], kNoLane});
}

/// The smoothed grid path between p and a crossing of intersection `slot`, in
/// travel order (p first for a start, the crossing first for a goal), joined to
/// the lane without a kink where the budget allows (grid_path.hpp).
std::vector<Point2> access_polyline(const Map& map, Point2 p, int slot, const Candidate& c,
                                    End end) {
  const detail::GridCache& grids = *map.impl().grids;
  const PotentialMap& pm = *grids.potential_map(static_cast<std::size_t>(slot));
  const detail::CrossingField& f = grids.fields(static_cast<std::size_t>(slot)).fields[c.field];
  const double w = map.options().potential_weight;
  // Cells from p's cell down to the crossing's.
  const std::vector<std::int32_t> cells =
      detail::descend_field(pm, detail::StepCosts(w), f.cost, detail::cell_of(pm, p));
  const auto free = static_free(map);
  const Lane& lane = map.lane(c.lane);
  const Point2 dir{std::cos(lane.heading), std::sin(lane.heading)};
  // Smoothed and blended from p towards the crossing; a goal's path is the
  // reverse, arriving at p after leaving the lane: blend against -dir, then turn.
  const double budget = detail::polyline_cost(pm, detail::staircase(pm, cells, p, c.match), w);
  std::vector<Point2> poly = detail::smooth_cells(pm, cells, p, c.match, w, free);
  poly = detail::blend_into(pm, poly, end == End::kStart ? dir : Point2{-dir.x, -dir.y}, w, budget,
                            free);
  if (end == End::kGoal) std::reverse(poly.begin(), poly.end());
  return poly;
}

}  // namespace

PlanResult Planner::plan(const Pose2& start, const Pose2& goal) const {
  const auto t0 = Clock::now();
  PlanResult r;
  const Map& map = *map_;
  std::string message;
  PlanStatus s = check_point(map, start, true, message);
  if (s != PlanStatus::kOk) return fail(std::move(r), s, message, t0);
  s = check_point(map, goal, false, message);
  if (s != PlanStatus::kOk) return fail(std::move(r), s, message, t0);

  const Point2 ps{start.x, start.y}, pg{goal.x, goal.y};
  const int slot_s = intersection_slot(map, ps), slot_g = intersection_slot(map, pg);
  r.plan_case = classify(slot_s, slot_g);
  if (dist(ps, pg) == 0) {
    r.status = PlanStatus::kOk;
    r.path.push_back({ps.x, ps.y, start.theta, kNoLane});
    r.timing.total_us = us_since(t0);
    return r;
  }
  const double w = map.options().potential_weight;
  const bool exact = options_.intersection_mode == IntersectionMode::kExact;
  const std::vector<Candidate> S =
      slot_s >= 0 ? intersection_candidates(map, options_, ps, slot_s, End::kStart)
                  : map_point(map, options_, ps, End::kStart);
  const std::vector<Candidate> G =
      slot_g >= 0 ? intersection_candidates(map, options_, pg, slot_g, End::kGoal)
                  : map_point(map, options_, pg, End::kGoal);
  r.timing.mapping_us = us_since(t0);

  const auto t1 = Clock::now();
  // Both in one intersection: the direct grid path is a candidate total.
  double direct = kInf;
  std::vector<std::int32_t> direct_cells;
  if (slot_s >= 0 && slot_s == slot_g) {
    const PotentialMap& pm = *map.impl().grids->potential_map(static_cast<std::size_t>(slot_s));
    const std::int32_t a = detail::cell_of(pm, ps), b = detail::cell_of(pm, pg);
    detail::GridSearchOptions gopt;
    gopt.weight = w;
    const detail::GridPath gp = detail::grid_path(pm, a, b, gopt);
    direct_cells = gp.cells;
    if (!direct_cells.empty())
      direct = static_cast<double>(gp.cost) * detail::metres_per_unit(pm.resolution) +
               centre_offset(pm, a, ps) + centre_offset(pm, b, pg);
  }
  Route route;
  if (!S.empty() && !G.empty()) {
    route = search(map, options_, S, G, pg, exact ? direct : kInf, exact);
    // Piecewise: the route was chosen by graph length; its real total decides
    // against the direct path.
    if (route.found && !exact && direct < kInf) {
      const double total = route.cost - S[route.start].cut - G[route.goal].cut +
                           access_cost(S[route.start]) + access_cost(G[route.goal]);
      if (direct <= total) route = Route{};
    }
  }
  r.timing.search_us = us_since(t1);

  auto t2 = Clock::now();
  std::vector<Piece> pieces;
  if (!route.found && direct < kInf) {
    const PotentialMap& pm = *map.impl().grids->potential_map(static_cast<std::size_t>(slot_s));
    const std::vector<Point2> poly =
        detail::smooth_cells(pm, direct_cells, ps, pg, w, static_free(map));
    append_polyline(poly, pieces);
    r.start_cut = poly;
    r.cost = direct;
  } else if (!route.found) {
    PlanStatus why = PlanStatus::kNoPath;
    std::string what = "goal is not reachable from start on the road network";
    if (S.empty()) {
      why = PlanStatus::kStartNotMappable;
      what = fmt_point("start", start) +
             (slot_s >= 0 ? ": no exit of its intersection is reachable on the grid"
                          : ": no obstacle-free cut to a usable lane");
    } else if (G.empty()) {
      why = PlanStatus::kGoalNotMappable;
      what = fmt_point("goal", goal) +
             (slot_g >= 0 ? ": no entry of its intersection reaches it on the grid"
                          : ": no obstacle-free cut from a usable lane");
    }
    if (!options_.fallback) return fail(std::move(r), why, what, t0);
    // Guaranteed result: the whole-map grid, if the free space connects them.
    const detail::GridCache& grids = *map.impl().grids;
    const PotentialMap& fg = grids.fallback_grid();
    const std::vector<std::uint32_t>& component = grids.fallback_components();
    const std::int32_t a = detail::cell_of(fg, ps), b = detail::cell_of(fg, pg);
    if (a < 0 || b < 0 || component[a] == 0 || component[a] != component[b]) {
      r.timing.search_us = us_since(t1);
      return fail(std::move(r), why,
                  what + "; start and goal are not connected in the inflated free space", t0);
    }
    detail::GridSearchOptions gopt;
    gopt.weight = w;
    const detail::GridPath gp = detail::grid_path(fg, a, b, gopt);
    r.timing.search_us = us_since(t1);
    t2 = Clock::now();
    const std::vector<Point2> poly =
        detail::smooth_cells(fg, gp.cells, ps, pg, w, static_free(map));
    append_polyline(poly, pieces);
    r.plan_case = PlanCase::kFallback;
    r.cost = static_cast<double>(gp.cost) * detail::metres_per_unit(fg.resolution) +
             centre_offset(fg, a, ps) + centre_offset(fg, b, pg);
    r.message = what + "; planned on the whole-map grid";
  } else {
    const Candidate& cs = S[route.start];
    const Candidate& cg = G[route.goal];
    r.cost = route.cost - cs.cut - cg.cut + access_cost(cs) + access_cost(cg);
    if (cs.field >= 0) {
      r.start_cut = access_polyline(map, ps, slot_s, cs, End::kStart);
    } else {
      r.start_cut = {ps, cs.match};
    }
    if (cg.field >= 0) {
      r.goal_cut = access_polyline(map, pg, slot_g, cg, End::kGoal);
    } else {
      r.goal_cut = {cg.match, pg};
    }
    append_polyline(r.start_cut, pieces);
    if (route.vertices.empty()) {
      pieces.push_back({cs.match, cg.match, cs.lane});
      r.lanes.push_back(cs.lane);
    } else {
      // Vertices alternate end(a) -> start(b) (gap) -> end(b) (lane b) ... -> start(goal lane).
      pieces.push_back({cs.match, map.lane(cs.lane).end, cs.lane});
      r.lanes.push_back(cs.lane);
      for (std::size_t k = 1; k < route.vertices.size(); ++k) {
        const GraphVertex u = route.vertices[k - 1], v = route.vertices[k];
        const Lane& lv = map.lane(detail::lane_of(v));
        const Lane& lu = map.lane(detail::lane_of(u));
        if (detail::is_end_vertex(v)) {
          pieces.push_back({lv.start, lv.end, lv.index});
          r.lanes.push_back(lv.index);
        } else {
          pieces.push_back({lu.end, lv.start, lv.index});  // connection gap
        }
      }
      pieces.push_back({map.lane(cg.lane).start, cg.match, cg.lane});
      if (r.lanes.back() != cg.lane) r.lanes.push_back(cg.lane);
    }
    append_polyline(r.goal_cut, pieces);
  }
  densify(pieces, options_.spacing, start.theta, r.path);
  r.length = 0;
  for (const Piece& pc : pieces) r.length += dist(pc.a, pc.b);
  r.status = PlanStatus::kOk;
  r.timing.path_us = us_since(t2);
  r.timing.total_us = us_since(t0);
  return r;
}

}  // namespace laneplan
