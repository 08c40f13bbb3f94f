// Bidirectional upward Dijkstra with stall-on-demand, on per-thread buffers
// reset through the vertices they touched.
#include "plan/hierarchy_search.hpp"

#include <algorithm>
#include <functional>
#include <utility>

#include "core/geometry.hpp"

namespace laneplan::detail {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

using HeapEntry = std::pair<double, std::uint32_t>;

/// One direction's state.
struct Side {
  std::vector<double> dist;
  std::vector<std::uint32_t> pred;  ///< hierarchy edge into the vertex, kNone at a seed
  std::vector<int> seed;            ///< Seed::index at a seed vertex
  std::vector<std::uint32_t> touched;
  std::vector<HeapEntry> heap;  ///< min-heap by std::greater

  void reset(std::size_t n) {
    if (dist.size() != n) {
      dist.assign(n, kInf);
      pred.assign(n, kNone);
      seed.assign(n, -1);
    } else {
      for (std::uint32_t v : touched) {
        dist[v] = kInf;
        pred[v] = kNone;
        seed[v] = -1;
      }
    }
    touched.clear();
    heap.clear();
  }
  void set(std::uint32_t v, double d, std::uint32_t edge) {
    if (dist[v] == kInf) touched.push_back(v);
    dist[v] = d;
    pred[v] = edge;
    heap.emplace_back(d, v);
    std::push_heap(heap.begin(), heap.end(), std::greater<>());
  }
  void add_seeds(const std::vector<Seed>& seeds) {
    for (const Seed& s : seeds) {
      const auto v = static_cast<std::uint32_t>(s.vertex);
      if (s.cost >= dist[v]) continue;
      set(v, s.cost, kNone);
      seed[v] = s.index;
    }
  }
  double top() const { return heap.empty() ? kInf : heap.front().first; }
  HeapEntry pop() {
    std::pop_heap(heap.begin(), heap.end(), std::greater<>());
    const HeapEntry e = heap.back();
    heap.pop_back();
    return e;
  }
};

struct HierarchyWorkspace {
  Side forward, backward;
};

HierarchyWorkspace& workspace() {
  static thread_local HierarchyWorkspace w;
  return w;
}

/// A vertex whose distance a higher vertex beats is not on an optimal path
/// through it: its arcs are not relaxed. `back` are the arcs into u from above.
bool stalled(const Side& s, std::uint32_t u, ContractionHierarchy::Arcs back) {
  for (const auto& a : back)
    if (s.dist[a.head] + a.weight < s.dist[u]) return true;
  return false;
}

/// Settles one vertex of `s`; updates best and meet from the other side.
void step(Side& s, const Side& other, ContractionHierarchy::Arcs ahead,
          ContractionHierarchy::Arcs back, double& best, std::uint32_t& meet) {
  const auto [d, u] = s.pop();
  if (d > s.dist[u]) return;
  if (other.dist[u] < kInf && d + other.dist[u] < best) {
    best = d + other.dist[u];
    meet = u;
  }
  if (stalled(s, u, back)) return;
  for (const auto& a : ahead) {
    const double nd = d + a.weight;
    if (nd < s.dist[a.head] && nd < best) s.set(a.head, nd, a.edge);
  }
}

/// Lane-graph edges from the forward seed to `meet` and on to the backward seed.
std::vector<std::uint32_t> unpacked_edges(const ContractionHierarchy& ch,
                                          const HierarchyWorkspace& w, std::uint32_t meet,
                                          std::uint32_t& source, std::uint32_t& target) {
  std::vector<std::uint32_t> up;
  std::uint32_t v = meet;
  for (; w.forward.pred[v] != kNone; v = ch.edge(w.forward.pred[v]).from)
    up.push_back(w.forward.pred[v]);
  source = v;
  std::vector<std::uint32_t> out;
  for (auto it = up.rbegin(); it != up.rend(); ++it) ch.unpack(*it, out);
  for (v = meet; w.backward.pred[v] != kNone; v = ch.edge(w.backward.pred[v]).to)
    ch.unpack(w.backward.pred[v], out);
  target = v;
  return out;
}

}  // namespace

HierarchyPath search_hierarchy(const ContractionHierarchy& ch, const std::vector<Seed>& sources,
                               const std::vector<Seed>& targets, double bound) {
  HierarchyWorkspace& w = workspace();
  w.forward.reset(ch.vertex_count());
  w.backward.reset(ch.vertex_count());
  w.forward.add_seeds(sources);
  w.backward.add_seeds(targets);
  double best = bound;
  std::uint32_t meet = kNone;
  while (std::min(w.forward.top(), w.backward.top()) < best) {
    if (w.forward.top() <= w.backward.top()) {
      const std::uint32_t u = w.forward.heap.front().second;
      step(w.forward, w.backward, ch.up(u), ch.down(u), best, meet);
    } else {
      const std::uint32_t u = w.backward.heap.front().second;
      step(w.backward, w.forward, ch.down(u), ch.up(u), best, meet);
    }
  }
  HierarchyPath path;
  if (meet == kNone) return path;
  std::uint32_t source = 0, target = 0;
  const std::vector<std::uint32_t> edges = unpacked_edges(ch, w, meet, source, target);
  path.source = w.forward.seed[source];
  path.target = w.backward.seed[target];
  // Summed as a Dijkstra from the source sums it: seed, edges in order, tail.
  double cost = w.forward.dist[source];
  path.vertices.push_back(source);
  for (std::uint32_t e : edges) {
    cost += ch.edge(e).weight;
    path.vertices.push_back(ch.edge(e).to);
  }
  path.cost = cost + w.backward.dist[target];
  path.found = path.cost < bound;
  if (!path.found) path = HierarchyPath{};
  return path;
}

}  // namespace laneplan::detail
