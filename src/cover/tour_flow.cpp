#include "cover/tour_flow.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <utility>

namespace laneplan::detail {
namespace {

constexpr long kNoCost = std::numeric_limits<long>::max();
constexpr std::size_t kNone = SIZE_MAX;

/// Arcs by tail (out) and by head (in), inside arcs only.
struct Adjacency {
  std::vector<std::size_t> out_begin, out, in_begin, in;
};

std::vector<std::size_t> bucket(std::size_t n, const std::vector<std::size_t>& key,
                                const std::vector<std::size_t>& arcs,
                                std::vector<std::size_t>& begin) {
  begin.assign(n + 1, 0);
  for (std::size_t k : arcs) ++begin[key[k] + 1];
  std::partial_sum(begin.begin(), begin.end(), begin.begin());
  std::vector<std::size_t> out(arcs.size()), fill(begin.begin(), begin.end() - 1);
  for (std::size_t k : arcs) out[fill[key[k]]++] = k;
  return out;
}

Adjacency adjacency(const FlowInstance& in) {
  const std::vector<Arc>& arcs = *in.arcs;
  std::vector<std::size_t> tails(arcs.size()), heads(arcs.size()), used;
  for (std::size_t k = 0; k < arcs.size(); ++k) {
    tails[k] = arcs[k].from;
    heads[k] = arcs[k].to;
    if (in.inside[k]) used.push_back(k);
  }
  Adjacency a;
  a.out = bucket(in.vertices, tails, used, a.out_begin);
  a.in = bucket(in.vertices, heads, used, a.in_begin);
  return a;
}

/// Part of every vertex that a counted arc touches (kNone elsewhere), numbered
/// from 0 in the order of the lowest such arc.
std::vector<std::size_t> parts_of(const FlowInstance& in, const std::vector<long>& x,
                                  std::size_t& count) {
  std::vector<char> used(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) used[k] = x[k] > 0;
  return weak_parts(in.vertices, *in.arcs, used, count);
}

/// A path as arcs, each with its direction: +1 drives it, -1 cancels a copy.
struct Step {
  std::size_t arc;
  int sign;
};

/// A shortest-path search's labels, reset vertex by vertex: joining tries
/// thousands of searches that each settle a few vertices of a large graph.
struct Search {
  std::vector<long> dist;
  std::vector<Step> via;  ///< the step into each vertex; arc kNone: a source
  std::vector<std::size_t> touched;

  void reset(std::size_t n) {
    if (dist.size() != n) dist.assign(n, kNoCost), via.assign(n, {kNone, 0}), touched.clear();
    for (std::size_t v : touched) dist[v] = kNoCost, via[v] = {kNone, 0};
    touched.clear();
  }
  void label(std::size_t v, long d, Step s) {
    if (dist[v] == kNoCost) touched.push_back(v);
    dist[v] = d;
    via[v] = s;
  }
};

struct Workspace {
  Search fwd, back;
};

std::vector<Step> path_to(const FlowInstance& in, const Search& t, std::size_t v) {
  std::vector<Step> p;
  while (t.via[v].arc != kNone) {
    const Step s = t.via[v];
    p.push_back(s);
    const Arc& a = (*in.arcs)[s.arc];
    v = s.sign > 0 ? a.from : a.to;
  }
  std::reverse(p.begin(), p.end());
  return p;
}

/// How far a search for joins looks: vertices of how many other parts, and how
/// many vertices of each (each a forced path tried).
struct Breadth {
  std::size_t parts = 3, per_part = 1;
  /// Whether the largest part searches too (its joins are the other parts'
  /// joins to it, found again from its side with more vertices settled).
  bool largest = true;
  /// Whether joins into the part are searched too (backwards from it).
  bool inward = true;
};

/// Counts a settled vertex of part `q`; true when `wanted` is met.
bool settle(std::vector<std::pair<std::size_t, std::size_t>>& met, std::size_t q,
            const Breadth& wanted) {
  auto it = std::find_if(met.begin(), met.end(), [&](const auto& m) { return m.first == q; });
  if (it == met.end()) it = met.insert(met.end(), {q, 0});
  if (++it->second != wanted.per_part) return false;
  std::size_t full = 0;
  for (const auto& m : met) full += m.second >= wanted.per_part ? 1 : 0;
  return full == wanted.parts;
}

using Item = std::pair<long, std::size_t>;
using Heap = std::priority_queue<Item, std::vector<Item>, std::greater<>>;

/// Least driving cost between the vertices `ends` of a part and every vertex
/// (Dijkstra, ties to the lower arc): out of the part, or with `into` into it
/// (arcs searched backwards, `via` the arc each vertex leaves by). Until
/// vertices of `wanted` other parts are settled.
void part_search(const FlowInstance& in, const Adjacency& adj, const std::vector<std::size_t>& part,
                 const std::vector<std::size_t>& ends, const Breadth& wanted, bool into,
                 Search& t) {
  const std::vector<std::size_t>& begin = into ? adj.in_begin : adj.out_begin;
  const std::vector<std::size_t>& list = into ? adj.in : adj.out;
  t.reset(in.vertices);
  std::vector<std::pair<std::size_t, std::size_t>> met;  // (part, vertices settled)
  Heap heap;
  for (std::size_t v : ends) t.label(v, 0, {kNone, 0}), heap.push({0, v});
  const std::size_t p = part[ends.front()];
  while (!heap.empty()) {
    const auto [d, v] = heap.top();
    heap.pop();
    if (d > t.dist[v]) continue;
    if (part[v] != kNone && part[v] != p && settle(met, part[v], wanted)) break;
    for (std::size_t i = begin[v]; i < begin[v + 1]; ++i) {
      const std::size_t k = list[i], w = into ? (*in.arcs)[k].from : (*in.arcs)[k].to;
      const long nd = d + in.cost[k];
      if (nd < t.dist[w] || (nd == t.dist[w] && t.via[w].arc != kNone && k < t.via[w].arc)) {
        if (nd < t.dist[w]) heap.push({nd, w});
        t.label(w, nd, {k, +1});
      }
    }
  }
}

/// The backward search's path from `v` into its part, in driving order.
std::vector<Step> path_from(const FlowInstance& in, const Search& t, std::size_t v) {
  std::vector<Step> p;
  for (; t.via[v].arc != kNone; v = (*in.arcs)[t.via[v].arc].to) p.push_back(t.via[v]);
  return p;
}

/// A least-cost multiset for its lower bounds, the forced paths that hold its
/// parts together, and potentials that make every residual arc's reduced cost
/// >= 0 (so Dijkstra finds the residual graph's least paths).
struct Joined {
  std::vector<long> x, lower, pot;
  std::vector<std::vector<Step>> forced;
};

/// Least cost in the residual graph from `source` until `target` is settled:
/// arcs forward at their cost, copies above `lower` backward at minus it.
/// Dijkstra on reduced costs: `r.dist` holds those; true_cost gives the cost.
void residual_search(const FlowInstance& in, const Adjacency& adj, const Joined& j,
                     std::size_t source, std::size_t target, Search& r) {
  const std::vector<Arc>& arcs = *in.arcs;
  r.reset(in.vertices);
  Heap heap;
  auto relax = [&](std::size_t v, std::size_t w, long c, Step s) {
    const long rc = c + j.pot[v] - j.pot[w];
    if (rc < 0) throw std::logic_error("join_parts: a residual arc below its potential");
    const long nd = r.dist[v] + rc;
    if (nd < r.dist[w]) r.label(w, nd, s), heap.push({nd, w});
  };
  r.label(source, 0, {kNone, 0});
  heap.push({0, source});
  while (!heap.empty()) {
    const auto [d, v] = heap.top();
    heap.pop();
    if (d > r.dist[v]) continue;
    if (v == target) break;
    for (std::size_t i = adj.out_begin[v]; i < adj.out_begin[v + 1]; ++i) {
      const std::size_t k = adj.out[i];
      relax(v, arcs[k].to, in.cost[k], {k, +1});
    }
    for (std::size_t i = adj.in_begin[v]; i < adj.in_begin[v + 1]; ++i) {
      const std::size_t k = adj.in[i];
      if (j.x[k] > j.lower[k]) relax(v, arcs[k].from, -in.cost[k], {k, -1});
    }
  }
}

/// The residual search's true cost from `source` to `v`; kNoCost: not reached.
long true_cost(const Search& r, const Joined& j, std::size_t source, std::size_t v) {
  return r.dist[v] == kNoCost ? kNoCost : r.dist[v] - j.pot[source] + j.pot[v];
}

/// Potentials for the first multiset: least costs from a virtual source joined
/// to every vertex at 0, by Bellman-Ford with a queue (no cycle is negative: the
/// multiset is least-cost).
std::vector<long> first_potentials(const FlowInstance& in, const Adjacency& adj,
                                   const std::vector<long>& lower, const std::vector<long>& x) {
  const std::vector<Arc>& arcs = *in.arcs;
  std::vector<long> pot(in.vertices, 0);
  std::vector<char> queued(in.vertices, 1);
  std::queue<std::size_t> q;
  for (std::size_t v = 0; v < in.vertices; ++v) q.push(v);
  std::size_t budget = (in.vertices + 1) * (adj.out.size() + adj.in.size() + 1);
  auto relax = [&](std::size_t w, long nd) {
    if (nd >= pot[w]) return;
    pot[w] = nd;
    if (!queued[w]) queued[w] = 1, q.push(w);
  };
  while (!q.empty()) {
    const std::size_t v = q.front();
    q.pop();
    queued[v] = 0;
    if (budget-- == 0) throw std::logic_error("join_parts: a negative residual cycle");
    for (std::size_t i = adj.out_begin[v]; i < adj.out_begin[v + 1]; ++i)
      relax(arcs[adj.out[i]].to, pot[v] + in.cost[adj.out[i]]);
    for (std::size_t i = adj.in_begin[v]; i < adj.in_begin[v + 1]; ++i) {
      const std::size_t k = adj.in[i];
      if (x[k] > lower[k]) relax(arcs[k].from, pot[v] - in.cost[k]);
    }
  }
  return pot;
}

/// Drives the residual search's path to its target `v` (one unit) and lifts the
/// potentials by min(reduced cost, the target's) less the target's (a shift of
/// all changes no reduced cost): every reduced cost stays >= 0 with the new
/// residual arcs though the search stopped at `v`.
void augment(const FlowInstance& in, const Search& r, std::size_t v, Joined& j) {
  for (const Step& s : path_to(in, r, v)) j.x[s.arc] += s.sign;
  for (std::size_t u : r.touched)
    if (r.dist[u] < r.dist[v]) j.pot[u] += r.dist[u] - r.dist[v];
}

struct Join {
  long cost = kNoCost;
  std::vector<Step> forced;   ///< from a vertex of one part to one of another
  std::size_t owner = kNone;  ///< a vertex of the part whose search found it
};

std::size_t tail_of(const FlowInstance& in, const std::vector<Step>& p) {
  return (*in.arcs)[p.front().arc].from;
}
std::size_t head_of(const FlowInstance& in, const std::vector<Step>& p) {
  return (*in.arcs)[p.back().arc].to;
}

/// The other parts' nearest vertices that a search reached, by cost: the
/// first `per_part` of each of the `parts` nearest parts.
std::vector<Item> nearest_parts(const std::vector<std::size_t>& part, std::size_t p,
                                const Search& t, const Breadth& wanted) {
  std::vector<Item> reached;
  for (std::size_t v : t.touched)
    if (part[v] != kNone && part[v] != p) reached.emplace_back(t.dist[v], v);
  std::sort(reached.begin(), reached.end());
  std::vector<std::pair<std::size_t, std::size_t>> taken;  // (part, vertices)
  std::vector<Item> out;
  for (const Item& r : reached) {
    auto it = std::find_if(taken.begin(), taken.end(),
                           [&](const auto& m) { return m.first == part[r.second]; });
    if (it == taken.end()) {
      if (taken.size() == wanted.parts) continue;
      it = taken.insert(taken.end(), {part[r.second], 0});
    }
    if (it->second++ < wanted.per_part) out.push_back(r);
  }
  return out;
}

/// The join by the forced path: its cost and the least residual path back.
void try_join(const FlowInstance& in, const Adjacency& adj, const Joined& j, long forward,
              std::vector<Step> forced, Workspace& ws, Join& best) {
  const std::size_t a = tail_of(in, forced), b = head_of(in, forced);
  residual_search(in, adj, j, b, a, ws.back);
  const long home = true_cost(ws.back, j, b, a);
  if (home != kNoCost && forward + home < best.cost)
    best.cost = forward + home, best.forced = std::move(forced);
}

/// The cheapest join of the part of vertices `members` to or from one of its
/// nearest parts: the forced path and the least residual path back.
Join best_join_of(const FlowInstance& in, const Adjacency& adj,
                  const std::vector<std::size_t>& part, const std::vector<std::size_t>& members,
                  const Joined& j, const Breadth& wanted, Workspace& ws) {
  const std::size_t p = part[members.front()];
  Join best;
  part_search(in, adj, part, members, wanted, false, ws.fwd);
  for (const Item& n : nearest_parts(part, p, ws.fwd, wanted))
    try_join(in, adj, j, n.first, path_to(in, ws.fwd, n.second), ws, best);
  if (!wanted.inward) return best.owner = members.front(), best;
  part_search(in, adj, part, members, wanted, true, ws.fwd);
  for (const Item& n : nearest_parts(part, p, ws.fwd, wanted))
    try_join(in, adj, j, n.first, path_from(in, ws.fwd, n.second), ws, best);
  best.owner = members.front();
  return best;
}

/// Forces the path and re-balances by the least residual path back (computed
/// now: the one found when the join was chosen may be stale). False if none.
bool force(const FlowInstance& in, const Adjacency& adj, std::vector<Step> path, Joined& j,
           Workspace& ws) {
  const std::size_t a = tail_of(in, path), b = head_of(in, path);
  residual_search(in, adj, j, b, a, ws.back);
  if (ws.back.dist[a] == kNoCost) return false;
  for (const Step& s : path) ++j.x[s.arc], ++j.lower[s.arc];
  augment(in, ws.back, a, j);
  j.forced.push_back(std::move(path));
  return true;
}

/// Vertices of each part.
std::vector<std::vector<std::size_t>> members_of(const std::vector<std::size_t>& part,
                                                 std::size_t parts) {
  std::vector<std::vector<std::size_t>> m(parts);
  for (std::size_t v = 0; v < part.size(); ++v)
    if (part[v] != kNone) m[part[v]].push_back(v);
  return m;
}

/// Greedy: the cheapest join of any two parts, until one part is left. A part's
/// join is found again only when its part changed; the one applied is re-balanced
/// anew. False if the joins run out (re-balancing can split a part it passes).
bool join_greedily(const FlowInstance& in, const Adjacency& adj, Joined& j, Workspace& ws,
                   const Breadth& wanted) {
  std::vector<Join> cache;
  for (std::size_t round = 0;; ++round) {
    std::size_t parts = 0;
    const std::vector<std::size_t> part = parts_of(in, j.x, parts);
    if (parts <= 1) return true;
    if (round > 4 * in.vertices) return false;
    const std::vector<std::vector<std::size_t>> members = members_of(part, parts);
    std::vector<Join> join(parts);
    std::vector<int> hits(parts, 0);
    for (Join& c : cache) {
      if (c.cost == kNoCost) continue;
      const std::size_t q = part[c.owner];
      if (q == kNone || part[tail_of(in, c.forced)] == part[head_of(in, c.forced)]) continue;
      if (++hits[q] == 1) join[q] = std::move(c);
    }
    // The largest part does not search: every join to or from it is found by
    // the other part's searches, which settle fewer vertices.
    std::size_t largest = 0;
    for (std::size_t q = 1; q < parts; ++q)
      if (members[q].size() > members[largest].size()) largest = q;
    for (std::size_t q = 0; q < parts; ++q)
      if (hits[q] != 1 && (q != largest || wanted.largest))
        join[q] = best_join_of(in, adj, part, members[q], j, wanted, ws);
    std::size_t best = 0;
    for (std::size_t q = 1; q < parts; ++q)
      if (join[q].cost < join[best].cost) best = q;
    if (join[best].cost == kNoCost || !force(in, adj, join[best].forced, j, ws)) return false;
    join.erase(join.begin() + static_cast<long>(best));
    cache = std::move(join);
  }
}

long total_cost(const FlowInstance& in, const std::vector<long>& x) {
  long sum = 0;
  for (std::size_t k = 0; k < x.size(); ++k) sum += x[k] * in.cost[k];
  return sum;
}

/// Frees forced path `f` and re-balances: its copies are taken out and the one
/// unit re-routed by the least residual path (least-cost for the lower bounds
/// left, as the residual graph is the same). False if none.
bool release(const FlowInstance& in, const Adjacency& adj, Joined& j, std::size_t f,
             Workspace& ws) {
  const std::vector<Step> path = j.forced[f];
  const std::size_t a = tail_of(in, path), b = head_of(in, path);
  for (const Step& s : path) --j.x[s.arc], --j.lower[s.arc];
  residual_search(in, adj, j, a, b, ws.back);
  if (ws.back.dist[b] == kNoCost) return false;
  augment(in, ws.back, b, j);
  j.forced.erase(j.forced.begin() + static_cast<long>(f));
  return true;
}

/// A freed forced path leaves two parts (or one): many joins between them are tried.
constexpr Breadth kRejoin{1, 1, false};

/// Passes of the local search over the forced paths.
constexpr int kImprovePasses = 3;

/// Local search: free one forced path and join again, kept when cheaper.
void improve(const FlowInstance& in, const Adjacency& adj, Joined& j, Workspace& ws) {
  long cost = total_cost(in, j.x);
  for (int pass = 0; pass < kImprovePasses; ++pass) {
    bool better = false;
    for (std::size_t f = 0; f < j.forced.size();) {
      Joined trial = j;
      if (release(in, adj, trial, f, ws) && join_greedily(in, adj, trial, ws, kRejoin) &&
          total_cost(in, trial.x) < cost) {
        j = std::move(trial);
        cost = total_cost(in, j.x);
        better = true;  // f now names the next forced path
      } else {
        ++f;
      }
    }
    if (!better) return;
  }
}

}  // namespace

std::vector<long> join_parts(const FlowInstance& in, std::vector<long> lower, std::vector<long> x) {
  const Adjacency adj = adjacency(in);
  std::vector<long> pot = first_potentials(in, adj, lower, x);
  Joined j{std::move(x), std::move(lower), std::move(pot), {}};
  Workspace ws;
  // Two starts: greedy joins looking both ways, and looking out only; each
  // improved, the cheaper kept (docs/coverage.md has what each gives).
  std::vector<long> best;
  long best_cost = kNoCost;
  for (bool inward : {true, false}) {
    Joined start = j;
    if (!join_greedily(in, adj, start, ws, Breadth{3, 1, true, inward})) continue;
    improve(in, adj, start, ws);
    if (total_cost(in, start.x) < best_cost) best_cost = total_cost(in, start.x), best = start.x;
  }
  return best;
}

std::vector<std::size_t> euler_walk(const FlowInstance& in, const std::vector<long>& x,
                                    std::size_t first) {
  const std::vector<Arc>& arcs = *in.arcs;
  const Adjacency adj = adjacency(in);
  std::vector<long> left = x;
  std::vector<std::size_t> next(in.vertices, 0);  // per vertex: position in its out list
  std::vector<std::size_t> walk, stack{first};
  --left[first];
  // Hierholzer: follow unused copies until stuck, then back up, emitting arcs.
  while (!stack.empty()) {
    const std::size_t v = arcs[stack.back()].to;
    std::size_t& i = next[v];
    while (adj.out_begin[v] + i < adj.out_begin[v + 1] && left[adj.out[adj.out_begin[v] + i]] == 0)
      ++i;
    if (adj.out_begin[v] + i < adj.out_begin[v + 1]) {
      const std::size_t k = adj.out[adj.out_begin[v] + i];
      --left[k];
      stack.push_back(k);
    } else {
      walk.push_back(stack.back());
      stack.pop_back();
    }
  }
  std::reverse(walk.begin(), walk.end());
  return walk;
}

}  // namespace laneplan::detail
