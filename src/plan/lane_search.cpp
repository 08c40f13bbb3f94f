// Searches of the lane graph: the multi-source search on the contraction
// hierarchy (default, plan/hierarchy_search.hpp), or, with Boost.Graph's
// dijkstra_shortest_paths_no_init on per-thread buffers, one multi-source A* or
// the pair loops of the paper's branch and bound (exact bound) and of brute force.
#include "plan/lane_search.hpp"

#include "core/geometry.hpp"
#include "core/tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/property_map/function_property_map.hpp>

#include "map/contraction_hierarchy.hpp"
#include "map/lane_graph.hpp"
#include "map/map_impl.hpp"
#include "plan/hierarchy_search.hpp"

namespace laneplan::detail {

namespace {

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
/// h = straight-line distance to the goal times `scale` (the smallest cost per
/// metre of a usable lane, at most 1, which gaps and cuts cost), which no lane
/// path plus goal cut can beat (admissible and consistent), so the first bound
/// best stays exact. Then ws.dist holds cost + h and seeds must include h.
void run_search(const LaneGraph& g, const std::vector<Point2>& points, const QueryLimits* limits,
                Workspace& ws, double& best, GraphVertex& best_vertex, double min_tail,
                bool bounded, const Point2* heuristic_goal, double scale) {
  double bound = !bounded ? kInf : (heuristic_goal ? best : best - min_tail);
  auto h = [&](GraphVertex v) {
    if (!heuristic_goal) return 0.0;
    return scale * fast_dist(points[v], *heuristic_goal);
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
  const auto weight = boost::get(&LaneEdge::weight, g);
  const auto kind = boost::get(&LaneEdge::kind, g);
  // An edge the query closes costs +inf, which the bounded sum never relaxes.
  auto open = [&](const LaneGraph::edge_descriptor& e) {
    const LaneIndex from = lane_of(boost::source(e, g));
    if (boost::get(kind, e) == EdgeKind::kLane) return limits->usable(from);
    return limits->gap_open(from, lane_of(boost::target(e, g)));
  };
  // Reduced costs; rounding may make an edge straight at the goal a hair
  // negative, so clamp at zero.
  auto reduced = boost::make_function_property_map<LaneGraph::edge_descriptor, double>(
      [&](const LaneGraph::edge_descriptor& e) {
        if (limits && !open(e)) return kInf;
        const double w = boost::get(weight, e);
        if (!heuristic_goal) return w;
        return std::max(0.0, w + h(boost::target(e, g)) - h(boost::source(e, g)));
      });
  boost::dijkstra_shortest_paths_no_init(
      g, ws.sources.begin(), ws.sources.end(),
      boost::make_iterator_property_map(ws.pred.begin(), index),
      boost::make_iterator_property_map(ws.dist.begin(), index), reduced, index, std::less<>(),
      BoundedPlus{&bound}, 0.0, vis, boost::make_iterator_property_map(ws.color.begin(), index));
}

/// One query's search state: the candidates, the route found so far and the
/// thread's buffers.
class LaneSearch {
 public:
  LaneSearch(const QueryLimits& q, const std::vector<Candidate>& S, const std::vector<Candidate>& G,
             Point2 goal, double bound)
      : map_(q.map()),
        limits_(q.none() ? nullptr : &q),
        g_(impl_of(map_).network->graph()),
        points_(impl_of(map_).network->vertex_points()),
        scale_(impl_of(map_).network->min_cost_per_metre()),
        S_(S),
        G_(G),
        goal_(goal) {
    route_.cost = bound;
  }

  /// The goal lies ahead on the start's own lane: no graph search needed.
  void direct() {
    for (std::size_t i = 0; i < S_.size(); ++i) {
      for (std::size_t j = 0; j < G_.size(); ++j) {
        if (S_[i].lane != G_[j].lane) continue;
        // Ahead, or level within the tolerance (docs/design.md §3.15).
        const Lane& l = map_.lane(S_[i].lane);
        if (!at_least((G_[j].t - S_[i].t) * l.length, 0.0)) continue;
        const double c = S_[i].cut + std::max(0.0, G_[j].t - S_[i].t) * l.cost + G_[j].cut;
        if (c < route_.cost) route_ = Route{true, c, static_cast<int>(i), static_cast<int>(j), {}};
      }
    }
  }

  /// One search seeded with every start candidate, ended by every goal candidate.
  void multi_source(bool astar) {
    ws().reset(boost::num_vertices(g_));
    for (int i = 0; i < static_cast<int>(S_.size()); ++i) seed(i, astar);
    double min_tail = kInf;
    for (int j = 0; j < static_cast<int>(G_.size()); ++j) {
      target(j);
      min_tail = std::min(min_tail, G_[j].cost);
    }
    double best = route_.cost;
    GraphVertex best_vertex = 0;
    run_search(g_, points_, limits_, ws(), best, best_vertex, min_tail, true,
               astar ? &goal_ : nullptr, scale_);
    if (best < route_.cost) extract(best_vertex, best);
  }

  /// The same seeds and tails as multi_source, on the hierarchy: exact for any
  /// tails (no heuristic), so for both intersection modes.
  void hierarchy() {
    std::vector<Seed> sources, targets;
    sources.reserve(S_.size());
    targets.reserve(G_.size());
    for (int i = 0; i < static_cast<int>(S_.size()); ++i)
      sources.push_back({end_vertex(S_[i].lane), S_[i].cost, i});
    for (int j = 0; j < static_cast<int>(G_.size()); ++j)
      targets.push_back({start_vertex(G_[j].lane), G_[j].cost, j});
    HierarchyPath p =
        search_hierarchy(impl_of(map_).network->hierarchy(), sources, targets, route_.cost);
    if (p.found) route_ = Route{true, p.cost, p.source, p.target, std::move(p.vertices)};
  }

  /// Every (start, goal) pair on its own: branch and bound (bound = best so far)
  /// or brute force (no bound).
  void pair_loops(bool bounded) {
    for (int i = 0; i < static_cast<int>(S_.size()); ++i) {
      for (int j = 0; j < static_cast<int>(G_.size()); ++j) {
        // The pair costs at least seed + tail + the straight line between its two
        // lane nodes (times the smallest cost per metre, as the A* heuristic): when
        // that reaches the best total, its search cannot win. Without this, a wide
        // cut_radius (hundreds of candidates a side) took seconds a query. The
        // 1e-12 keeps a rounding hair from skipping a pair that wins.
        if (bounded && lower_bound(i, j) * (1 - 1e-12) >= route_.cost) continue;
        ws().reset(boost::num_vertices(g_));
        seed(i, false);
        target(j);
        double best = bounded ? route_.cost : kInf;
        GraphVertex best_vertex = 0;
        run_search(g_, points_, limits_, ws(), best, best_vertex, G_[j].cost, bounded, nullptr,
                   1.0);
        if (best < route_.cost) extract(best_vertex, best);
      }
    }
  }

  Route take() { return std::move(route_); }

 private:
  static Workspace& ws() {
    static thread_local Workspace w;
    return w;
  }

  /// A lower bound of the total through start candidate i and goal candidate j.
  double lower_bound(int i, int j) const {
    const Point2 a = points_[end_vertex(S_[i].lane)], b = points_[start_vertex(G_[j].lane)];
    return S_[i].cost + G_[j].cost + scale_ * fast_dist(a, b);
  }

  /// Start candidate i seeds end(lane) with its cost (plus h in A* mode, where
  /// ws.dist holds cost + h).
  void seed(int i, bool astar) {
    Workspace& w = ws();
    const GraphVertex v = end_vertex(S_[i].lane);
    const double d = S_[i].cost + (astar ? scale_ * fast_dist(points_[v], goal_) : 0.0);
    if (d < w.dist[v]) {
      if (w.dist[v] == kInf) {
        w.sources.push_back(v);
        w.touched.push_back(v);
      }
      w.dist[v] = d;
      w.seed_of[v] = i;
    }
  }

  /// Goal candidate j ends the route at start(lane) with its tail.
  void target(int j) {
    Workspace& w = ws();
    const GraphVertex v = start_vertex(G_[j].lane);
    if (G_[j].cost < w.tail[v]) {
      w.tail[v] = G_[j].cost;
      w.tail_of[v] = j;
      w.touched.push_back(v);
    }
  }

  void extract(GraphVertex target_vertex, double cost) {
    const Workspace& w = ws();
    route_.found = true;
    route_.cost = cost;
    route_.goal = w.tail_of[target_vertex];
    route_.vertices.clear();
    GraphVertex v = target_vertex;
    while (w.pred[v] != v) {
      route_.vertices.push_back(v);
      v = w.pred[v];
    }
    route_.vertices.push_back(v);
    std::reverse(route_.vertices.begin(), route_.vertices.end());
    route_.start = w.seed_of[v];
  }

  const Map& map_;
  const QueryLimits* limits_;  ///< null when the query adds no limit
  const LaneGraph& g_;
  const std::vector<Point2>& points_;
  double scale_;  ///< of the A* heuristic (RoadNetwork::min_cost_per_metre)
  const std::vector<Candidate>& S_;
  const std::vector<Candidate>& G_;
  Point2 goal_;
  Route route_;
};

}  // namespace

Route search_lanes(const QueryLimits& q, const PlannerOptions& o, const std::vector<Candidate>& S,
                   const std::vector<Candidate>& G, Point2 goal, double bound, bool astar) {
  LaneSearch search(q, S, G, goal, bound);
  search.direct();
  if (o.mode == SearchMode::kHierarchy && q.none()) {
    search.hierarchy();
  } else if (o.mode == SearchMode::kMultiSource || o.mode == SearchMode::kHierarchy) {
    search.multi_source(astar);
  } else {
    search.pair_loops(o.mode == SearchMode::kBranchAndBound);
  }
  return search.take();
}

}  // namespace laneplan::detail
