// The contraction hierarchy and its query against a plain Dijkstra written here
// (an array-scan Dijkstra over an edge list: no heap, no Boost, no hierarchy), on
// random directed graphs with several sources and targets at random costs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <vector>

#include "map/contraction_hierarchy.hpp"
#include "map/lane_graph.hpp"
#include "plan/hierarchy_search.hpp"

namespace laneplan::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct TestEdge {
  std::size_t from, to;
  double w;
};

/// min over sources s and targets t of cost(s) + d(s, t) + cost(t), by an O(n^2)
/// Dijkstra from a virtual source.
double oracle(std::size_t n, const std::vector<TestEdge>& edges, const std::vector<Seed>& S,
              const std::vector<Seed>& T) {
  std::vector<double> d(n, kInf);
  std::vector<bool> done(n, false);
  for (const Seed& s : S) d[s.vertex] = std::min(d[s.vertex], s.cost);
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t u = n;
    for (std::size_t v = 0; v < n; ++v)
      if (!done[v] && d[v] < kInf && (u == n || d[v] < d[u])) u = v;
    if (u == n) break;
    done[u] = true;
    for (const TestEdge& e : edges)
      if (e.from == u) d[e.to] = std::min(d[e.to], d[u] + e.w);
  }
  double best = kInf;
  for (const Seed& t : T) best = std::min(best, d[t.vertex] + t.cost);
  return best;
}

LaneGraph graph_of(std::size_t n, const std::vector<TestEdge>& edges) {
  LaneGraph g(n);
  for (const TestEdge& e : edges) boost::add_edge(e.from, e.to, LaneEdge{e.w, EdgeKind::kGap}, g);
  return g;
}

/// A random graph: a grid-like road of n vertices with one-way streets, plus
/// random chords; weights integers (ties) or reals.
std::vector<TestEdge> random_edges(std::mt19937& rng, std::size_t n, bool integer) {
  std::uniform_real_distribution<double> w(0.1, 10.0);
  std::uniform_int_distribution<int> wi(1, 4);
  std::uniform_int_distribution<std::size_t> any(0, n - 1);
  auto weight = [&] { return integer ? static_cast<double>(wi(rng)) : w(rng); };
  std::vector<TestEdge> out;
  const auto side = static_cast<std::size_t>(std::sqrt(static_cast<double>(n)));
  for (std::size_t v = 0; v < n; ++v) {
    if ((v + 1) % side != 0 && v + 1 < n) out.push_back({v, v + 1, weight()});
    if (v + side < n) out.push_back({v + side, v, weight()});
    if (rng() % 3 == 0) out.push_back({v, any(rng), weight()});
  }
  return out;
}

/// The path's edges exist and add up (in order) to its cost.
void expect_valid(const HierarchyPath& p, const std::vector<TestEdge>& edges,
                  const std::vector<Seed>& S, const std::vector<Seed>& T) {
  ASSERT_GE(p.source, 0);
  ASSERT_GE(p.target, 0);
  ASSERT_FALSE(p.vertices.empty());
  EXPECT_EQ(p.vertices.front(), S[static_cast<std::size_t>(p.source)].vertex);
  EXPECT_EQ(p.vertices.back(), T[static_cast<std::size_t>(p.target)].vertex);
  double cost = S[static_cast<std::size_t>(p.source)].cost;
  for (std::size_t k = 0; k + 1 < p.vertices.size(); ++k) {
    double w = kInf;
    for (const TestEdge& e : edges)
      if (e.from == p.vertices[k] && e.to == p.vertices[k + 1]) w = std::min(w, e.w);
    ASSERT_LT(w, kInf) << "no edge " << p.vertices[k] << " -> " << p.vertices[k + 1];
    cost += w;
  }
  cost += T[static_cast<std::size_t>(p.target)].cost;
  EXPECT_DOUBLE_EQ(cost, p.cost);
}

std::vector<Seed> random_seeds(std::mt19937& rng, std::size_t n, int count) {
  std::uniform_int_distribution<std::size_t> any(0, n - 1);
  std::uniform_real_distribution<double> c(0.0, 5.0);
  std::vector<Seed> out;
  out.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) out.push_back({any(rng), c(rng), i});
  return out;
}

TEST(ContractionHierarchy, MultiSourceQueriesEqualAPlainDijkstra) {
  std::mt19937 rng(20261215);
  int found = 0, queries = 0;
  for (int graph = 0; graph < 40; ++graph) {
    const std::size_t n = 20 + rng() % 200;
    const bool integer = graph % 2 == 0;
    const std::vector<TestEdge> edges = random_edges(rng, n, integer);
    const ContractionHierarchy ch(graph_of(n, edges));
    ASSERT_EQ(ch.vertex_count(), n);
    for (int q = 0; q < 25; ++q, ++queries) {
      const auto S = random_seeds(rng, n, 1 + static_cast<int>(rng() % 4));
      const auto T = random_seeds(rng, n, 1 + static_cast<int>(rng() % 4));
      const double want = oracle(n, edges, S, T);
      const HierarchyPath p = search_hierarchy(ch, S, T, kInf);
      ASSERT_EQ(p.found, want < kInf) << "graph " << graph << " query " << q;
      if (!p.found) continue;
      ++found;
      EXPECT_NEAR(p.cost, want, 1e-9 * std::max(1.0, want)) << "graph " << graph << " query " << q;
      expect_valid(p, edges, S, T);
    }
  }
  EXPECT_GT(found, queries / 2);  // the graphs are mostly connected: the check has teeth
}

TEST(ContractionHierarchy, OnlyRoutesBelowTheBoundAreFound) {
  std::mt19937 rng(7);
  const std::size_t n = 150;
  const std::vector<TestEdge> edges = random_edges(rng, n, false);
  const ContractionHierarchy ch(graph_of(n, edges));
  int checked = 0;
  for (int q = 0; q < 50; ++q) {
    const auto S = random_seeds(rng, n, 2), T = random_seeds(rng, n, 2);
    const double want = oracle(n, edges, S, T);
    if (want == kInf) continue;
    ++checked;
    EXPECT_FALSE(search_hierarchy(ch, S, T, want * (1 - 1e-9)).found);
    const HierarchyPath p = search_hierarchy(ch, S, T, want * (1 + 1e-9));
    EXPECT_TRUE(p.found);
  }
  EXPECT_GT(checked, 25);
}

TEST(ContractionHierarchy, ParallelEdgesKeepTheCheapestAndShortcutsUnpack) {
  // 0 -> 1 twice (5 and 2), a chain 1 -> 2 -> 3 -> 4 whose middle is contracted.
  const std::vector<TestEdge> edges{{0, 1, 5}, {0, 1, 2}, {1, 2, 1}, {2, 3, 1}, {3, 4, 1}};
  const ContractionHierarchy ch(graph_of(5, edges));
  const HierarchyPath p = search_hierarchy(ch, {{0, 0.5, 7}}, {{4, 0.25, 9}}, kInf);
  ASSERT_TRUE(p.found);
  EXPECT_DOUBLE_EQ(p.cost, 0.5 + 2 + 3 + 0.25);
  EXPECT_EQ(p.source, 7);
  EXPECT_EQ(p.target, 9);
  EXPECT_EQ(p.vertices, (std::vector<GraphVertex>{0, 1, 2, 3, 4}));
  EXPECT_GT(ch.bytes(), 0U);
}

TEST(ContractionHierarchy, NoEdgesNoPathAndASourceThatIsATarget) {
  const ContractionHierarchy ch(LaneGraph(3));
  EXPECT_FALSE(search_hierarchy(ch, {{0, 0, 0}}, {{2, 0, 0}}, kInf).found);
  // A vertex that is both a source and a target: the route of no edge.
  const HierarchyPath p = search_hierarchy(ch, {{1, 1.5, 0}}, {{1, 2.0, 3}}, kInf);
  ASSERT_TRUE(p.found);
  EXPECT_DOUBLE_EQ(p.cost, 3.5);
  EXPECT_EQ(p.vertices, (std::vector<GraphVertex>{1}));
  EXPECT_EQ(ch.shortcut_count(), 0U);
}

TEST(ContractionHierarchy, TheSameGraphGivesTheSameHierarchy) {
  std::mt19937 rng(99);
  const std::vector<TestEdge> edges = random_edges(rng, 300, true);
  const ContractionHierarchy a(graph_of(300, edges)), b(graph_of(300, edges));
  ASSERT_EQ(a.edge_count(), b.edge_count());
  for (std::uint32_t v = 0; v < 300; ++v) EXPECT_EQ(a.rank(v), b.rank(v));
}

}  // namespace
}  // namespace laneplan::detail
