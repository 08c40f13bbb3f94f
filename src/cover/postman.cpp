#include "cover/postman.hpp"

#include "core/geometry.hpp"
#include "core/tolerance.hpp"
#include "cover/tour_bound.hpp"
#include "cover/tour_exact.hpp"
#include "cover/tour_flow.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>
#include <boost/graph/successive_shortest_path_nonnegative_weights.hpp>

namespace laneplan::detail {
namespace {

// --- strongly connected components -------------------------------------------------

using Digraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;

std::vector<int> strong_components_of(std::size_t n, const std::vector<Arc>& arcs) {
  Digraph g(n);
  for (const Arc& a : arcs) boost::add_edge(a.from, a.to, g);
  std::vector<int> comp(n, 0);
  if (n > 0) boost::strong_components(g, comp.data());
  return comp;
}

/// The component holding the most required weight (ties: the lowest required
/// arc's); a required arc can be in a closed route only if its ends share it.
int main_component(const std::vector<Arc>& arcs, const std::vector<std::size_t>& required,
                   const std::vector<int>& comp) {
  std::unordered_map<int, double> weight;
  std::vector<int> order;  // components by their first required arc
  for (std::size_t k : required) {
    const Arc& a = arcs[k];
    if (comp[a.from] != comp[a.to]) continue;
    if (!weight.count(comp[a.from])) order.push_back(comp[a.from]);
    weight[comp[a.from]] += a.weight;
  }
  // Components of equal weight (within the tolerance, as two mirror halves of a
  // map are): the first wins, whatever rounding says (docs/design.md §3.15).
  int best = -1;
  for (int c : order)
    if (best < 0 || detail::above(weight[c], weight[best])) best = c;
  return best;
}

// --- balancing: minimum-cost flow from required ends to required starts ------------------

using FlowTraits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
using FlowGraph = boost::adjacency_list<
    boost::vecS, boost::vecS, boost::directedS, boost::no_property,
    boost::property<
        boost::edge_capacity_t, long,
        boost::property<boost::edge_residual_capacity_t, long,
                        boost::property<boost::edge_reverse_t, FlowTraits::edge_descriptor,
                                        boost::property<boost::edge_weight_t, long>>>>>;
using FlowEdge = FlowTraits::edge_descriptor;

FlowEdge add_flow_edge(FlowGraph& g, std::size_t u, std::size_t v, long cap, long cost) {
  const FlowEdge e = boost::add_edge(u, v, g).first;
  const FlowEdge r = boost::add_edge(v, u, g).first;
  boost::put(boost::edge_capacity, g, e, cap);
  boost::put(boost::edge_capacity, g, r, 0);
  boost::put(boost::edge_weight, g, e, cost);
  boost::put(boost::edge_weight, g, r, -cost);
  boost::put(boost::edge_reverse, g, e, r);
  boost::put(boost::edge_reverse, g, r, e);
  return e;
}

/// Integer costs (Boost's Dijkstra refuses the tiny negative reduced costs that
/// doubles would leave): as fine as the summed weights allow, at most 1e-6.
double cost_scale(const std::vector<Arc>& arcs) {
  double total = 1.0;
  for (const Arc& a : arcs) total += a.weight;
  return std::min(1e6, 1e17 / total);
}

/// Copies of each arc the balancing adds (its flow). The flow graph holds only
/// the main component's vertices, and arc capacities above the total flow, so
/// every vertex stays reachable from the source while any unit is left: Boost
/// adds the distances of unreachable vertices (the maximum of long) to their
/// potentials, which overflows.
std::vector<long> balance(std::size_t n, const std::vector<Arc>& arcs,
                          const std::vector<std::size_t>& required,
                          const std::vector<char>& inside) {
  std::vector<std::size_t> index(n, SIZE_MAX);
  std::size_t m = 0;
  for (std::size_t k = 0; k < arcs.size(); ++k)
    if (inside[k])
      for (std::size_t v : {arcs[k].from, arcs[k].to})
        if (index[v] == SIZE_MAX) index[v] = m++;
  FlowGraph g(m + 2);
  const std::size_t source = m, sink = m + 1;
  const double scale = cost_scale(arcs);
  const long cap = static_cast<long>(required.size()) + 1;
  std::vector<FlowEdge> edge(arcs.size());
  for (std::size_t k = 0; k < arcs.size(); ++k)
    if (inside[k])
      edge[k] = add_flow_edge(g, index[arcs[k].from], index[arcs[k].to], cap,
                              std::lround(arcs[k].weight * scale));
  for (std::size_t k : required) {
    add_flow_edge(g, source, index[arcs[k].to], 1, 0);
    add_flow_edge(g, index[arcs[k].from], sink, 1, 0);
  }
  boost::successive_shortest_path_nonnegative_weights(g, source, sink);
  std::vector<long> flow(arcs.size(), 0);
  for (std::size_t k = 0; k < arcs.size(); ++k)
    if (inside[k])
      flow[k] = boost::get(boost::edge_capacity, g, edge[k]) -
                boost::get(boost::edge_residual_capacity, g, edge[k]);
  return flow;
}

// --- shortest paths over the arcs ----------------------------------------------------

struct OutArcs {
  std::vector<std::size_t> begin, arc;
};

OutArcs out_arcs(std::size_t n, const std::vector<Arc>& arcs, const std::vector<char>& inside) {
  OutArcs o;
  o.begin.assign(n + 1, 0);
  for (std::size_t k = 0; k < arcs.size(); ++k)
    if (inside[k]) ++o.begin[arcs[k].from + 1];
  std::partial_sum(o.begin.begin(), o.begin.end(), o.begin.begin());
  o.arc.resize(o.begin[n]);
  std::vector<std::size_t> fill(o.begin.begin(), o.begin.end() - 1);
  for (std::size_t k = 0; k < arcs.size(); ++k)
    if (inside[k]) o.arc[fill[arcs[k].from]++] = k;
  return o;
}

struct ShortestPaths {
  std::vector<double> dist;
  std::vector<std::size_t> via;  ///< the arc into each vertex; SIZE_MAX: none
};

ShortestPaths dijkstra(const OutArcs& out, const std::vector<Arc>& arcs, std::size_t n,
                       std::size_t source) {
  ShortestPaths sp{std::vector<double>(n, kInf), std::vector<std::size_t>(n, SIZE_MAX)};
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  sp.dist[source] = 0;
  heap.push({0.0, source});
  while (!heap.empty()) {
    const auto [d, v] = heap.top();
    heap.pop();
    if (d > sp.dist[v]) continue;
    for (std::size_t i = out.begin[v]; i < out.begin[v + 1]; ++i) {
      const Arc& a = arcs[out.arc[i]];
      const double nd = d + a.weight;
      if (detail::below(nd, sp.dist[a.to])) {
        sp.dist[a.to] = nd;
        sp.via[a.to] = out.arc[i];
        heap.push({nd, a.to});
      } else if (detail::tied(nd, sp.dist[a.to]) && out.arc[i] < sp.via[a.to]) {
        // Tied paths: the lower arc index wins, whatever order rounding pops them
        // in, so the tour is the same however the map is turned (design.md §3.15).
        sp.via[a.to] = out.arc[i];
      }
    }
  }
  return sp;
}

// --- the assignment and its cycles ------------------------------------------------------

/// Per required arc (by position in `req`), the one whose start its balancing
/// path reaches: the flow split into paths, each taking the first free sink.
std::vector<std::size_t> successors_of(std::size_t n, const std::vector<Arc>& arcs,
                                       const std::vector<std::size_t>& req, const OutArcs& out,
                                       std::vector<long> flow) {
  std::vector<std::vector<std::size_t>> sinks(n);  // required positions by start vertex
  for (std::size_t i = req.size(); i-- > 0;) sinks[arcs[req[i]].from].push_back(i);
  std::vector<std::size_t> next(req.size(), SIZE_MAX);
  for (std::size_t i = 0; i < req.size(); ++i) {
    std::size_t v = arcs[req[i]].to;
    for (std::size_t guard = 0; sinks[v].empty() && guard <= arcs.size() * req.size(); ++guard) {
      std::size_t step = SIZE_MAX;
      for (std::size_t j = out.begin[v]; j < out.begin[v + 1] && step == SIZE_MAX; ++j)
        if (flow[out.arc[j]] > 0) step = out.arc[j];
      if (step == SIZE_MAX) break;  // not reached: the flow conserves
      --flow[step];
      v = arcs[step].to;
    }
    if (sinks[v].empty())
      throw std::logic_error("solve_postman: the balancing flow does not split");
    next[i] = sinks[v].back();
    sinks[v].pop_back();
  }
  return next;
}

/// Cycle number of every position of the permutation.
std::vector<std::size_t> cycles_of(const std::vector<std::size_t>& next) {
  std::vector<std::size_t> cycle(next.size(), SIZE_MAX);
  std::size_t count = 0;
  for (std::size_t i = 0; i < next.size(); ++i) {
    if (cycle[i] != SIZE_MAX) continue;
    for (std::size_t j = i; cycle[j] == SIZE_MAX; j = next[j]) cycle[j] = count;
    ++count;
  }
  return cycle;
}

/// d[i][j]: least cost from required arc i's head to required arc j's tail, and
/// the shortest-path trees that give the paths.
struct Deadheads {
  std::vector<ShortestPaths> from;  ///< per required position: from its head
  double cost(const std::vector<Arc>& arcs, const std::vector<std::size_t>& req, std::size_t i,
              std::size_t j) const {
    return from[i].dist[arcs[req[j]].from];
  }
};

/// Joins the cycles of `next` by the cheapest exchange of two successors (one
/// in each of two cycles: i -> next[j], j -> next[i]), one exchange at a time.
void join_cycles(const std::vector<Arc>& arcs, const std::vector<std::size_t>& req,
                 const Deadheads& dh, std::vector<std::size_t>& next) {
  for (;;) {
    const std::vector<std::size_t> cycle = cycles_of(next);
    if (std::count(cycle.begin(), cycle.end(), 0) == static_cast<long>(cycle.size())) return;
    double best = kInf;
    std::size_t bi = 0, bj = 0;
    for (std::size_t i = 0; i < req.size(); ++i)
      for (std::size_t j = 0; j < req.size(); ++j) {
        if (cycle[i] == cycle[j]) continue;
        const double delta = dh.cost(arcs, req, i, next[j]) + dh.cost(arcs, req, j, next[i]) -
                             dh.cost(arcs, req, i, next[i]) - dh.cost(arcs, req, j, next[j]);
        if (detail::below(delta, best)) best = delta, bi = i, bj = j;
      }
    if (best == kInf) throw std::logic_error("solve_postman: cycles that cannot be joined");
    std::swap(next[bi], next[bj]);
  }
}

/// The arcs of the shortest path from required position i's head to the tail
/// of position j, in driving order.
std::vector<std::size_t> deadhead_path(const std::vector<Arc>& arcs,
                                       const std::vector<std::size_t>& req, const Deadheads& dh,
                                       std::size_t i, std::size_t j) {
  std::vector<std::size_t> path;
  const ShortestPaths& sp = dh.from[i];
  for (std::size_t v = arcs[req[j]].from; v != arcs[req[i]].to; v = arcs[sp.via[v]].from)
    path.push_back(sp.via[v]);
  std::reverse(path.begin(), path.end());
  return path;
}

/// The tour from position `first`: each required arc, then its deadhead path.
std::vector<std::size_t> expand(const std::vector<Arc>& arcs, const std::vector<std::size_t>& req,
                                const Deadheads& dh, const std::vector<std::size_t>& order) {
  std::vector<std::size_t> walk;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = order[k], j = order[(k + 1) % order.size()];
    walk.push_back(req[i]);
    const std::vector<std::size_t> p = deadhead_path(arcs, req, dh, i, j);
    walk.insert(walk.end(), p.begin(), p.end());
  }
  return walk;
}

/// Drops from the cyclic order every required arc that the deadhead paths of
/// the others drive anyway: i between h and j gives way to h's path to j, never
/// dearer (the old way through i is one of h's paths to j), kept only if every
/// required arc is still driven.
std::vector<std::size_t> drop_driven(const std::vector<Arc>& arcs,
                                     const std::vector<std::size_t>& req, const Deadheads& dh,
                                     const std::vector<char>& is_required,
                                     std::vector<std::size_t> order) {
  std::vector<int> count(arcs.size(), 0);
  for (std::size_t k : expand(arcs, req, dh, order)) ++count[k];
  auto add = [&](const std::vector<std::size_t>& path, int d) {
    for (std::size_t k : path) count[k] += d;
  };
  for (std::size_t k = 0; k < order.size() && order.size() > 2;) {
    const std::size_t h = order[(k + order.size() - 1) % order.size()], i = order[k],
                      j = order[(k + 1) % order.size()];
    std::vector<std::size_t> removed = deadhead_path(arcs, req, dh, h, i);
    removed.push_back(req[i]);
    const std::vector<std::size_t> after = deadhead_path(arcs, req, dh, i, j);
    removed.insert(removed.end(), after.begin(), after.end());
    const std::vector<std::size_t> added = deadhead_path(arcs, req, dh, h, j);
    add(removed, -1);
    add(added, +1);
    const bool ok = std::all_of(removed.begin(), removed.end(),
                                [&](std::size_t a) { return !is_required[a] || count[a] > 0; });
    if (ok) {
      order.erase(order.begin() + static_cast<long>(k));
    } else {
      add(added, -1);
      add(removed, +1);
      ++k;
    }
  }
  return order;
}

/// The permutation as one cyclic order, from position 0.
std::vector<std::size_t> cyclic_order(const std::vector<std::size_t>& next) {
  std::vector<std::size_t> order;
  std::size_t i = 0;
  do {
    order.push_back(i);
    i = next[i];
  } while (i != 0);
  return order;
}

/// Required arcs up to which the orders (Karp's patching, Or-opt) are tried too.
constexpr std::size_t kOrderLimit = 400;

double walk_cost(const std::vector<Arc>& arcs, const std::vector<std::size_t>& walk) {
  double sum = 0;
  for (std::size_t k : walk) sum += arcs[k].weight;
  return sum;
}

/// Or-opt on the cyclic order: a run of one to three required arcs moved to
/// another place wherever that shortens the deadheads, until none does.
void or_opt(const std::vector<Arc>& arcs, const std::vector<std::size_t>& req, const Deadheads& dh,
            std::vector<std::size_t>& order) {
  const std::size_t n = order.size();
  auto c = [&](std::size_t i, std::size_t j) { return dh.cost(arcs, req, order[i], order[j]); };
  for (bool better = true; better && n > 3;) {
    better = false;
    for (std::size_t len = 1; len <= 3 && !better; ++len)
      for (std::size_t s = 0; s + len < n && !better; ++s) {
        const std::size_t e = s + len - 1, before = (s + n - 1) % n, after = (e + 1) % n;
        const double cut = c(before, s) + c(e, after) - c(before, after);
        for (std::size_t q = 0; q < n && !better; ++q) {
          const std::size_t q1 = (q + 1) % n;
          if ((q >= s && q <= e) || q == before) continue;
          if (!detail::below(c(q, s) + c(e, q1) - c(q, q1), cut)) continue;
          std::vector<std::size_t> run(order.begin() + static_cast<long>(s),
                                       order.begin() + static_cast<long>(e + 1));
          std::vector<std::size_t> rest;
          for (std::size_t i = 0; i < n; ++i) {
            if (i < s || i > e) rest.push_back(order[i]);
            if (i == q) rest.insert(rest.end(), run.begin(), run.end());
          }
          order = std::move(rest);
          better = true;
        }
      }
  }
}

/// The required arcs (positions in req) in the order a walk first drives them.
std::vector<std::size_t> order_of(const std::vector<std::size_t>& req,
                                  const std::vector<std::size_t>& walk) {
  std::vector<std::size_t> order;
  std::vector<char> seen(req.size(), 0);
  for (std::size_t k : walk) {
    const auto it = std::lower_bound(req.begin(), req.end(), k);
    if (it == req.end() || *it != k) continue;
    const auto i = static_cast<std::size_t>(it - req.begin());
    if (!seen[i]) seen[i] = 1, order.push_back(i);
  }
  return order;
}

/// Required arcs up to which the exact order is sought (an integer program).
constexpr std::size_t kExactLimit = 60;

struct OrderedTour {
  std::vector<std::size_t> walk;
  bool optimal = false;  ///< the exact order was found
};

/// Tours in the order of the required arcs with least deadheads between them:
/// Karp's patching of the balancing's assignment, and the order of `walk`; each
/// improved by Or-opt; up to kExactLimit arcs the exact order. The cheapest of
/// them and `walk`.
OrderedTour ordered_tour(std::size_t n, const std::vector<Arc>& arcs,
                         const std::vector<std::size_t>& req, const std::vector<char>& inside,
                         const std::vector<long>& flow, std::vector<std::size_t> walk) {
  std::vector<char> is_required(arcs.size(), 0);
  for (std::size_t k : req) is_required[k] = 1;
  const OutArcs out = out_arcs(n, arcs, inside);
  std::vector<std::size_t> next = successors_of(n, arcs, req, out, flow);
  Deadheads dh;
  for (std::size_t k : req) dh.from.push_back(dijkstra(out, arcs, n, arcs[k].to));
  join_cycles(arcs, req, dh, next);
  std::vector<std::vector<std::size_t>> orders{cyclic_order(next)};
  if (!walk.empty()) orders.push_back(order_of(req, walk));
  for (std::vector<std::size_t>& order : orders) or_opt(arcs, req, dh, order);
  OrderedTour best{std::move(walk), false};
  if (req.size() <= kExactLimit) {
    std::vector<std::vector<double>> cost(req.size(), std::vector<double>(req.size()));
    for (std::size_t i = 0; i < req.size(); ++i)
      for (std::size_t j = 0; j < req.size(); ++j)
        cost[i][j] = arcs[req[i]].weight + dh.cost(arcs, req, i, j);
    std::vector<std::size_t> exact = exact_order(cost);
    if (!exact.empty()) orders.push_back(std::move(exact)), best.optimal = true;
  }
  double best_cost = best.walk.empty() ? kInf : walk_cost(arcs, best.walk);
  for (const std::vector<std::size_t>& order : orders) {
    std::vector<std::size_t> w =
        expand(arcs, req, dh, drop_driven(arcs, req, dh, is_required, order));
    if (detail::below(walk_cost(arcs, w), best_cost))
      best_cost = walk_cost(arcs, w), best.walk = std::move(w);
  }
  return best;
}

/// The tour by joining the balanced graph's parts with re-balanced forced paths
/// (cover/tour_flow.hpp).
std::vector<std::size_t> flow_tour(std::size_t n, const std::vector<Arc>& arcs,
                                   const std::vector<std::size_t>& req,
                                   const std::vector<char>& inside, const std::vector<long>& flow) {
  FlowInstance in{n, &arcs, std::vector<long>(arcs.size()), inside};
  const double scale = cost_scale(arcs);
  for (std::size_t k = 0; k < arcs.size(); ++k) in.cost[k] = std::lround(arcs[k].weight * scale);
  std::vector<long> lower(arcs.size(), 0), x = flow;
  for (std::size_t k : req) ++lower[k], ++x[k];
  const std::vector<long> joined = join_parts(in, lower, x);
  if (joined.empty()) return {};
  return euler_walk(in, joined, req.front());
}

void check_input(std::size_t n, const std::vector<Arc>& arcs,
                 const std::vector<std::size_t>& required) {
  for (const Arc& a : arcs)
    if (a.from >= n || a.to >= n || !(a.weight >= 0) || !std::isfinite(a.weight))
      throw std::invalid_argument(
          "solve_postman: an arc has a vertex out of range or a bad weight");
  for (std::size_t k : required)
    if (k >= arcs.size()) throw std::invalid_argument("solve_postman: required arc out of range");
}

}  // namespace

std::vector<std::size_t> weak_parts(std::size_t vertices, const std::vector<Arc>& arcs,
                                    const std::vector<char>& used, std::size_t& count) {
  std::vector<std::size_t> parent(vertices);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](std::size_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (std::size_t k = 0; k < arcs.size(); ++k)
    if (used[k]) parent[root(arcs[k].from)] = root(arcs[k].to);
  std::vector<std::size_t> part(vertices, SIZE_MAX), number(vertices, SIZE_MAX);
  count = 0;
  for (std::size_t k = 0; k < arcs.size(); ++k)
    if (used[k]) {
      const std::size_t r = root(arcs[k].from);
      if (number[r] == SIZE_MAX) number[r] = count++;
      part[arcs[k].from] = part[arcs[k].to] = number[r];
    }
  return part;
}

PostmanTour solve_postman(std::size_t vertices, const std::vector<Arc>& arcs,
                          const std::vector<std::size_t>& required_in) {
  check_input(vertices, arcs, required_in);
  std::vector<std::size_t> required = required_in;
  std::sort(required.begin(), required.end());
  required.erase(std::unique(required.begin(), required.end()), required.end());
  PostmanTour tour;
  const std::vector<int> comp = strong_components_of(vertices, arcs);
  const int main = main_component(arcs, required, comp);
  std::vector<std::size_t> kept;
  for (std::size_t k : required)
    (main >= 0 && comp[arcs[k].from] == main && comp[arcs[k].to] == main ? kept : tour.unreachable)
        .push_back(k);
  if (kept.empty()) return tour;
  std::vector<char> inside(arcs.size(), 0);
  for (std::size_t k = 0; k < arcs.size(); ++k)
    inside[k] = comp[arcs[k].from] == main && comp[arcs[k].to] == main;

  const std::vector<long> flow = balance(vertices, arcs, kept, inside);
  std::vector<long> copies = flow;
  for (std::size_t k = 0; k < arcs.size(); ++k) tour.balance_bound += flow[k] * arcs[k].weight;
  for (std::size_t k : kept) {
    tour.balance_bound += arcs[k].weight;
    ++copies[k];
  }
  tour.bound = tour.balance_bound;
  std::vector<char> used(arcs.size());
  for (std::size_t k = 0; k < arcs.size(); ++k) used[k] = copies[k] > 0;
  weak_parts(vertices, arcs, used, tour.parts);
  tour.walk = flow_tour(vertices, arcs, kept, inside, flow);
  tour.cost = walk_cost(arcs, tour.walk);
  // Orders with least deadheads need one shortest-path tree a required arc:
  // tried too where that is cheap (docs/coverage.md).
  bool optimal = tour.parts <= 1;
  if (!optimal && (tour.walk.empty() || kept.size() <= kOrderLimit)) {
    OrderedTour ordered = ordered_tour(vertices, arcs, kept, inside, flow, std::move(tour.walk));
    tour.walk = std::move(ordered.walk);
    tour.cost = walk_cost(arcs, tour.walk);
    optimal = ordered.optimal;
  }
  if (optimal) {
    tour.bound = std::max(tour.bound, tour.cost);  // proven: the tour is its own bound
  } else {
    const double lp = connected_bound(vertices, arcs, kept, inside);
    // The program's optimum is found to the solver's tolerance: never above the
    // walk found, which is a solution of it.
    if (detail::above(lp, tour.bound)) tour.bound = std::min(lp, tour.cost);
  }
  return tour;
}

}  // namespace laneplan::detail
