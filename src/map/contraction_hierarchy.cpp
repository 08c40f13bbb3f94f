// Contraction by lazy priorities (edge difference + contracted neighbours +
// level), witnesses by a local Dijkstra capped at kWitnessSettles vertices: a
// missed witness only adds a shortcut, never a wrong distance.
#include "map/contraction_hierarchy.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace laneplan::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Vertices a witness search settles before it gives up (then: a shortcut).
constexpr int kWitnessSettles = 64;
/// The same while estimating a priority: cheaper, and only an estimate.
constexpr int kEstimateSettles = 24;

/// An arc of the graph still being contracted.
struct Link {
  std::uint32_t other;
  std::uint32_t edge;
  double weight;
};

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
        deleted_(n_, 0),
        level_(n_, 0),
        contracted_(n_, false) {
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
      // Lazy update: a priority that grew since it was queued goes back.
      const double now = priority(v);
      if (!queue.empty() && now > queue.top().first) {
        queue.push({now, v});
        continue;
      }
      ch_.rank_[v] = next_rank++;
      for (const Link& l : out_[v]) up[v].push_back({l.other, l.edge, l.weight});
      for (const Link& l : in_[v]) down[v].push_back({l.other, l.edge, l.weight});
      contract(v);
      for (std::uint32_t u : neighbours(v)) queue.push({priority(u), u});
    }
    compress(up, ch_.up_first_, ch_.up_);
    compress(down, ch_.down_first_, ch_.down_);
  }

 private:
  void add_graph_edges(const LaneGraph& g) {
    for (const auto e : boost::make_iterator_range(boost::edges(g))) {
      const auto u = static_cast<std::uint32_t>(boost::source(e, g));
      const auto x = static_cast<std::uint32_t>(boost::target(e, g));
      if (u != x) add_edge(u, x, g[e].weight, -1, -1);
    }
  }

  /// u -> x of weight w; keeps the cheaper of two parallel arcs.
  void add_edge(std::uint32_t u, std::uint32_t x, double w, std::int32_t a, std::int32_t b) {
    for (Link& l : out_[u]) {
      if (l.other != x) continue;
      if (w >= l.weight) return;
      const std::uint32_t e = new_edge(u, x, w, a, b);
      l.edge = e;
      l.weight = w;
      for (Link& r : in_[x])
        if (r.other == u) r = {u, e, w};
      return;
    }
    const std::uint32_t e = new_edge(u, x, w, a, b);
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
    for (const Link& in : in_[v]) {
      double limit = 0;
      for (const Link& out : out_[v])
        if (out.other != in.other) limit = std::max(limit, in.weight + out.weight);
      if (limit == 0) continue;
      witness(in.other, v, limit, apply ? kWitnessSettles : kEstimateSettles);
      for (const Link& out : out_[v]) {
        if (out.other == in.other) continue;
        const double w = in.weight + out.weight;
        if (dist_[out.other] <= w) continue;
        ++count;
        if (apply)
          add_edge(in.other, out.other, w, static_cast<std::int32_t>(in.edge),
                   static_cast<std::int32_t>(out.edge));
      }
      clear_witness();
    }
    return count;
  }

  /// Distances from s on the remaining graph without v, up to limit (dist_).
  void witness(std::uint32_t s, std::uint32_t v, double limit, int settles) {
    MinHeap heap;
    dist_[s] = 0;
    touched_.push_back(s);
    heap.push({0.0, s});
    while (!heap.empty() && settles-- > 0) {
      const auto [d, u] = heap.top();
      heap.pop();
      if (d > dist_[u]) continue;
      if (d > limit) break;
      for (const Link& l : out_[u]) {
        if (l.other == v) continue;
        const double nd = d + l.weight;
        if (nd >= dist_[l.other] || nd > limit) continue;
        if (dist_[l.other] == kInf) touched_.push_back(l.other);
        dist_[l.other] = nd;
        heap.push({nd, l.other});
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

  std::vector<std::uint32_t> neighbours(std::uint32_t v) const {
    std::vector<std::uint32_t> out;
    for (const Link& l : in_[v]) out.push_back(l.other);
    for (const Link& l : out_[v]) out.push_back(l.other);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  /// Adds v's shortcuts, then removes v from the remaining graph.
  void contract(std::uint32_t v) {
    shortcuts(v, true);
    for (std::uint32_t u : neighbours(v)) {
      auto drop = [v](std::vector<Link>& links) {
        links.erase(
            std::remove_if(links.begin(), links.end(), [v](const Link& l) { return l.other == v; }),
            links.end());
      };
      drop(out_[u]);
      drop(in_[u]);
      ++deleted_[u];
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
  std::vector<std::vector<Link>> out_, in_;
  std::vector<double> dist_;
  std::vector<std::uint32_t> touched_;
  std::vector<int> deleted_, level_;
  std::vector<bool> contracted_;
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
