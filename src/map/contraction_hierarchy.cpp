// Contraction by lazy priorities (edge difference + contracted neighbours +
// level), witnesses by a local Dijkstra capped at a number of arc scans: a
// missed witness only adds a shortcut, never a wrong distance. Costs are kept
// per arc scanned, not per vertex settled, because the last vertices of a
// grid-like garage form a dense core where one settle scans hundreds of arcs.
#include "map/contraction_hierarchy.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include "core/geometry.hpp"
#include "map/lane_graph.hpp"

namespace laneplan::detail {

/// An arc of the graph still being contracted (HierarchyBuilder holds them, so
/// not in the anonymous namespace).
struct HierarchyLink {
  std::uint32_t other;
  std::uint32_t edge;
  double weight;
};

namespace {

/// Arcs a witness search scans before it gives up (then: a shortcut); the
/// source's own arcs are always scanned, so a direct arc is always a witness.
constexpr int kWitnessScans = 20000;
/// The same while estimating a priority: cheaper, and only an estimate.
constexpr int kEstimateScans = 500;

using MinHeap = std::priority_queue<std::pair<double, std::uint32_t>,
                                    std::vector<std::pair<double, std::uint32_t>>, std::greater<>>;

}  // namespace

class HierarchyBuilder {
 public:
  HierarchyBuilder(const LaneGraph& g, ContractionHierarchy& ch)
      : ch_(ch),
        n_(static_cast<std::uint32_t>(boost::num_vertices(g))),
        out_(n_),
        in_(n_),
        dist_(n_, kInf),
        slot_(n_, -1),
        deleted_(n_, 0),
        level_(n_, 0),
        contracted_(n_, false),
        dirty_(n_, false) {
    add_graph_edges(g);
  }

  void run() {
    ch_.rank_.assign(n_, 0);
    std::vector<std::vector<ContractionHierarchy::Arc>> up(n_), down(n_);
    MinHeap queue;
    for (std::uint32_t v = 0; v < n_; ++v) queue.push({priority(v), v});
    std::uint32_t next_rank = 0;
    while (!queue.empty()) {
      const std::uint32_t v = queue.top().second;
      queue.pop();
      if (contracted_[v]) continue;
      // Lazy update: a priority that grew since it was queued goes back. Only
      // a vertex whose neighbourhood changed since then needs the estimate again.
      if (dirty_[v]) {
        const double now = priority(v);
        dirty_[v] = false;
        if (!queue.empty() && now > queue.top().first) {
          queue.push({now, v});
          continue;
        }
      }
      ch_.rank_[v] = next_rank++;
      for (const HierarchyLink& l : out_[v]) up[v].push_back({l.other, l.edge, l.weight});
      for (const HierarchyLink& l : in_[v]) down[v].push_back({l.other, l.edge, l.weight});
      contract(v);
    }
    compress(up, ch_.up_first_, ch_.up_);
    compress(down, ch_.down_first_, ch_.down_);
  }

 private:
  void add_graph_edges(const LaneGraph& g) {
    for (const auto e : boost::make_iterator_range(boost::edges(g))) {
      const auto u = static_cast<std::uint32_t>(boost::source(e, g));
      const auto x = static_cast<std::uint32_t>(boost::target(e, g));
      if (u != x) add_graph_edge(u, x, g[e].weight);
    }
  }

  /// The lane-graph edge u -> x of weight w; of two parallel edges the cheaper stays.
  void add_graph_edge(std::uint32_t u, std::uint32_t x, double w) {
    for (HierarchyLink& l : out_[u]) {
      if (l.other != x) continue;
      if (w >= l.weight) return;
      const std::uint32_t e = new_edge(u, x, w, -1, -1);
      l.edge = e;
      l.weight = w;
      for (HierarchyLink& r : in_[x])
        if (r.other == u) r = {u, e, w};
      return;
    }
    const std::uint32_t e = new_edge(u, x, w, -1, -1);
    out_[u].push_back({x, e, w});
    in_[x].push_back({u, e, w});
  }

  std::uint32_t new_edge(std::uint32_t u, std::uint32_t x, double w, std::int32_t a,
                         std::int32_t b) {
    ch_.edges_.push_back({u, x, w, a, b});
    if (a >= 0) ++ch_.shortcuts_;
    return static_cast<std::uint32_t>(ch_.edges_.size() - 1);
  }

  /// Shortcuts contracting v would need; with `apply`, adds them.
  int shortcuts(std::uint32_t v, bool apply) {
    int count = 0;
    for (const HierarchyLink& in : in_[v]) {
      double limit = 0;
      for (const HierarchyLink& out : out_[v])
        if (out.other != in.other) limit = std::max(limit, in.weight + out.weight);
      if (limit == 0) continue;
      witness(in.other, v, limit, apply ? kWitnessScans : kEstimateScans);
      if (apply) mark(in.other);
      for (const HierarchyLink& out : out_[v]) {
        if (out.other == in.other) continue;
        const double w = in.weight + out.weight;
        if (dist_[out.other] <= w) continue;
        ++count;
        if (apply) add_shortcut(in, out, w);
      }
      if (apply) unmark(in.other);
      clear_witness();
    }
    return count;
  }

  /// slot_[x] = position of u -> x in out_[u], for O(1) lookups while u's
  /// shortcuts are added.
  void mark(std::uint32_t u) {
    for (std::size_t k = 0; k < out_[u].size(); ++k)
      slot_[out_[u][k].other] = static_cast<std::int32_t>(k);
  }
  void unmark(std::uint32_t u) {
    for (const HierarchyLink& l : out_[u]) slot_[l.other] = -1;
  }

  /// The shortcut in.other -> out.other through v; replaces a dearer arc. No
  /// witness was found, so an existing arc is dearer than w.
  void add_shortcut(const HierarchyLink& in, const HierarchyLink& out, double w) {
    const std::uint32_t u = in.other, x = out.other;
    const std::uint32_t e =
        new_edge(u, x, w, static_cast<std::int32_t>(in.edge), static_cast<std::int32_t>(out.edge));
    if (slot_[x] >= 0) {
      out_[u][static_cast<std::size_t>(slot_[x])] = {x, e, w};
      for (HierarchyLink& r : in_[x])
        if (r.other == u) r = {u, e, w};
      return;
    }
    slot_[x] = static_cast<std::int32_t>(out_[u].size());
    out_[u].push_back({x, e, w});
    in_[x].push_back({u, e, w});
  }

  /// Distances from s on the remaining graph without v, up to limit (dist_).
  void witness(std::uint32_t s, std::uint32_t v, double limit, int scans) {
    auto& heap = heap_;
    heap.clear();
    const auto later = std::greater<>();
    dist_[s] = 0;
    touched_.push_back(s);
    heap.emplace_back(0.0, s);
    while (!heap.empty() && scans > 0) {
      std::pop_heap(heap.begin(), heap.end(), later);
      const auto [d, u] = heap.back();
      heap.pop_back();
      if (d > dist_[u]) continue;
      if (d > limit) break;
      scans -= static_cast<int>(out_[u].size());
      for (const HierarchyLink& l : out_[u]) {
        if (l.other == v) continue;
        const double nd = d + l.weight;
        if (nd >= dist_[l.other] || nd > limit) continue;
        if (dist_[l.other] == kInf) touched_.push_back(l.other);
        dist_[l.other] = nd;
        heap.emplace_back(nd, l.other);
        std::push_heap(heap.begin(), heap.end(), later);
      }
    }
  }

  void clear_witness() {
    for (std::uint32_t u : touched_) dist_[u] = kInf;
    touched_.clear();
  }

  double priority(std::uint32_t v) {
    const int added = shortcuts(v, false);
    const int removed = static_cast<int>(in_[v].size() + out_[v].size());
    return 2.0 * (added - removed) + deleted_[v] + level_[v];
  }

  const std::vector<std::uint32_t>& neighbours(std::uint32_t v) {
    std::vector<std::uint32_t>& out = near_;
    out.clear();
    for (const HierarchyLink& l : in_[v]) out.push_back(l.other);
    for (const HierarchyLink& l : out_[v]) out.push_back(l.other);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  /// Adds v's shortcuts, then removes v from the remaining graph.
  void contract(std::uint32_t v) {
    shortcuts(v, true);
    for (std::uint32_t u : neighbours(v)) {
      auto drop = [v](std::vector<HierarchyLink>& links) {
        links.erase(std::remove_if(links.begin(), links.end(),
                                   [v](const HierarchyLink& l) { return l.other == v; }),
                    links.end());
      };
      drop(out_[u]);
      drop(in_[u]);
      ++deleted_[u];
      dirty_[u] = true;
      level_[u] = std::max(level_[u], level_[v] + 1);
    }
    contracted_[v] = true;
    out_[v].clear();
    in_[v].clear();
    out_[v].shrink_to_fit();
    in_[v].shrink_to_fit();
  }

  static void compress(const std::vector<std::vector<ContractionHierarchy::Arc>>& lists,
                       std::vector<std::uint32_t>& first,
                       std::vector<ContractionHierarchy::Arc>& arcs) {
    first.assign(lists.size() + 1, 0);
    for (std::size_t v = 0; v < lists.size(); ++v)
      first[v + 1] = first[v] + static_cast<std::uint32_t>(lists[v].size());
    arcs.reserve(first.back());
    for (const auto& l : lists) arcs.insert(arcs.end(), l.begin(), l.end());
    if (arcs.empty()) arcs.emplace_back();  // up()/down() take &arcs[0]
  }

  ContractionHierarchy& ch_;
  std::uint32_t n_;
  std::vector<std::vector<HierarchyLink>> out_, in_;
  std::vector<double> dist_;
  std::vector<std::int32_t> slot_;  ///< see mark()
  std::vector<std::uint32_t> touched_;
  std::vector<std::pair<double, std::uint32_t>> heap_;  ///< the witness search's
  std::vector<std::uint32_t> near_;                     ///< neighbours()'s buffer
  std::vector<int> deleted_, level_;
  std::vector<bool> contracted_;
  std::vector<bool> dirty_;  ///< the queued priority is stale (a neighbour went)
};

ContractionHierarchy::ContractionHierarchy(const LaneGraph& g) { HierarchyBuilder(g, *this).run(); }

void ContractionHierarchy::unpack(std::uint32_t e, std::vector<std::uint32_t>& out) const {
  std::vector<std::uint32_t> stack{e};
  while (!stack.empty()) {
    const Edge& x = edges_[stack.back()];
    const std::uint32_t id = stack.back();
    stack.pop_back();
    if (x.first < 0) {
      out.push_back(id);
      continue;
    }
    stack.push_back(static_cast<std::uint32_t>(x.second));
    stack.push_back(static_cast<std::uint32_t>(x.first));
  }
}

std::size_t ContractionHierarchy::bytes() const {
  return rank_.capacity() * sizeof(std::uint32_t) + edges_.capacity() * sizeof(Edge) +
         (up_first_.capacity() + down_first_.capacity()) * sizeof(std::uint32_t) +
         (up_.capacity() + down_.capacity()) * sizeof(Arc);
}

}  // namespace laneplan::detail
