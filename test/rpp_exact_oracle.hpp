// An exact oracle for lane tours of any size (the directed rural postman), from
// the Map's public lanes and successors alone (nothing of the library's solver),
// solved by COIN-OR CBC. Costs as in tour_oracle.hpp: a lane its cost, a
// connection the gap from one lane's end to the next one's start, usable lanes
// only.
//
// A closed route driving the required lanes is, cut at each required lane's first
// pass, those lanes joined in some cyclic order by least-cost drives; so the
// optimum is an asymmetric TSP over the required lanes, arc i -> j costing lane
// i and the least drive from its end to lane j's start. (The program over every
// connection, y_uv >= 0 with flow balance, has the same LP bound but so many
// equal-cost ways to route each drive that CBC does not close the demo garage's
// gap in minutes; this one it solves in about a second.) Subtours are cut lazily:
// on the LP relaxation, inside CBC's search, and on what CBC returns, re-solving
// until the tour is connected.
#pragma once

#include <CbcModel.hpp>  // before CbcCutGenerator.hpp, which needs its CbcNode

#include <CbcCutGenerator.hpp>
#include <CglCutGenerator.hpp>
#include <CglGomory.hpp>
#include <CglZeroHalf.hpp>
#include <CoinFinite.hpp>
#include <CoinPackedMatrix.hpp>
#include <CoinPackedVector.hpp>
#include <OsiAuxInfo.hpp>
#include <OsiClpSolverInterface.hpp>
#include <OsiCuts.hpp>
#include <OsiRowCut.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <optional>
#include <queue>
#include <set>
#include <utility>
#include <vector>

#include "laneplan/coverage.hpp"
#include "laneplan/map.hpp"

namespace laneplan::test {

struct ExactTour {
  double cost = 0;
  bool solved = false;  ///< proven optimal within the time limit
  int cut_rounds = 0;   ///< rounds of subtour cuts added outside CBC, LP and MIP
  int mip_solves = 0;   ///< MIPs solved (each after cuts on the one before)
};

namespace rpp {

/// The program's graph: the required lanes, arc (i, j) for i != j (for one lane
/// its loop back to itself), the columns in this order.
struct Graph {
  int nodes = 0;
  std::vector<std::pair<int, int>> arc;
  std::vector<double> weight;  ///< lane i's cost + the least drive to lane j's start
};

/// Least cost from lane `from`'s start to each lane's start, over usable lanes:
/// a lane's cost, then the gap to its successor. [from] is the cheapest return.
inline std::vector<double> drives_from(const Map& map, LaneIndex from) {
  std::vector<double> dist(map.lane_count(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, LaneIndex>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  const auto leave = [&](LaneIndex u, double at) {
    const Lane& lu = map.lane(u);
    for (LaneIndex v : map.successors(u)) {
      const Lane& lv = map.lane(v);
      const double d = at + lu.cost + std::hypot(lv.start.x - lu.end.x, lv.start.y - lu.end.y);
      if (lv.usable() && d < dist[v]) dist[v] = d, heap.push({d, v});
    }
  };
  leave(from, 0.0);
  while (!heap.empty()) {
    const auto [d, v] = heap.top();
    heap.pop();
    if (d <= dist[v]) leave(v, d);
  }
  return dist;
}

/// Empty when a required lane is unusable or cannot reach another (or itself).
inline std::optional<Graph> build_graph(const Map& map, const std::vector<LaneIndex>& req) {
  Graph g;
  g.nodes = static_cast<int>(req.size());
  for (int i = 0; i < g.nodes; ++i) {
    if (!map.lane(req[i]).usable()) return std::nullopt;
    const std::vector<double> dist = drives_from(map, req[i]);
    for (int j = 0; j < g.nodes; ++j) {
      if (!std::isfinite(dist[req[j]])) return std::nullopt;
      if (i != j || g.nodes == 1) g.arc.emplace_back(i, j), g.weight.push_back(dist[req[j]]);
    }
  }
  return g;
}

/// Binary x_ij, each lane left once and entered once.
inline void load_model(OsiClpSolverInterface& lp, const Graph& g) {
  CoinPackedMatrix m(true, 0, 0);  // column-ordered
  m.setDimensions(2 * g.nodes, 0);
  for (const auto& [i, j] : g.arc) {
    CoinPackedVector col;
    col.insert(i, 1.0);
    col.insert(g.nodes + j, 1.0);
    m.appendCol(col);
  }
  const std::vector<double> ones(2 * g.nodes, 1.0), lo(g.arc.size(), 0.0), hi(g.arc.size(), 1.0);
  lp.loadProblem(m, lo.data(), hi.data(), g.weight.data(), ones.data(), ones.data());
  lp.messageHandler()->setLogLevel(0);
}

/// Σ x(arcs leaving S) >= 1 for S of `in_s`: the tour leaves every proper subset.
inline OsiRowCut cut_row(const Graph& g, const std::vector<char>& in_s) {
  CoinPackedVector out;
  for (std::size_t a = 0; a < g.arc.size(); ++a)
    if (in_s[g.arc[a].first] && !in_s[g.arc[a].second]) out.insert(static_cast<int>(a), 1.0);
  OsiRowCut cut;
  cut.setRow(out);
  cut.setLb(1.0);
  cut.setUb(COIN_DBL_MAX);
  cut.setGloballyValid(true);
  return cut;
}

inline int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

/// The weak components of the arcs with x > `used`, when there are several.
inline std::vector<std::vector<char>> split_parts(const Graph& g, const double* x, double used) {
  std::vector<int> parent(g.nodes);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t a = 0; a < g.arc.size(); ++a)
    if (x[a] > used) parent[find_root(parent, g.arc[a].first)] = find_root(parent, g.arc[a].second);
  std::vector<int> roots;
  for (int v = 0; v < g.nodes; ++v)
    if (find_root(parent, v) == v) roots.push_back(v);
  std::vector<std::vector<char>> out;
  for (std::size_t k = 0; roots.size() > 1 && k < roots.size(); ++k) {
    out.emplace_back(g.nodes);
    for (int v = 0; v < g.nodes; ++v) out.back()[v] = find_root(parent, v) == roots[k];
  }
  return out;
}

/// The support as an undirected network, capacity x_ij + x_ji: arcs 2k and
/// 2k + 1 are each other's reverse.
struct Residual {
  std::vector<int> to;
  std::vector<double> cap;
  std::vector<std::vector<int>> out;
};

inline Residual residual(const Graph& g, const double* x) {
  Residual r;
  r.out.resize(g.nodes);
  for (std::size_t a = 0; a < g.arc.size(); ++a) {
    const auto [u, v] = g.arc[a];
    if (x[a] <= 1e-9 || u == v) continue;
    r.out[u].push_back(static_cast<int>(r.to.size()));
    r.to.push_back(v);
    r.out[v].push_back(static_cast<int>(r.to.size()));
    r.to.push_back(u);
    r.cap.insert(r.cap.end(), 2, x[a]);
  }
  return r;
}

/// Breadth first from s over arcs with capacity left: per node the arc it was
/// reached by, -2 for s, -1 unreached.
inline std::vector<int> reached_by(const Residual& r, int s) {
  std::vector<int> by(r.out.size(), -1);
  std::vector<int> queue{s};
  by[s] = -2;
  for (std::size_t k = 0; k < queue.size(); ++k)
    for (int e : r.out[queue[k]])
      if (r.cap[e] > 1e-9 && by[r.to[e]] == -1) by[r.to[e]] = e, queue.push_back(r.to[e]);
  return by;
}

/// s's side of a least s-t cut when the cut is below 2 (once out, once back);
/// Edmonds-Karp on a copy of r.
inline std::optional<std::vector<char>> small_cut(Residual r, int s, int t) {
  constexpr double kViolation = 1e-5;  // less is the LP's tolerance, not a cut
  double flow = 0;
  for (;;) {
    const std::vector<int> by = reached_by(r, s);
    if (by[t] == -1) {
      std::vector<char> side(by.size());
      for (std::size_t v = 0; v < by.size(); ++v) side[v] = by[v] != -1;
      return side;
    }
    double push = 2;
    for (int v = t; v != s; v = r.to[by[v] ^ 1]) push = std::min(push, r.cap[by[v]]);
    for (int v = t; v != s; v = r.to[by[v] ^ 1]) r.cap[by[v]] -= push, r.cap[by[v] ^ 1] += push;
    if ((flow += push) >= 2 - kViolation) return std::nullopt;
  }
}

/// The sets a fractional x violates: its components, else the least cuts below
/// 2 between lane 0 and each other (exact separation).
inline std::vector<std::vector<char>> violated_sets(const Graph& g, const double* x) {
  std::vector<std::vector<char>> out = split_parts(g, x, 1e-9);
  if (!out.empty()) return out;
  const Residual r = residual(g, x);
  std::set<std::vector<char>> seen;
  for (int t = 1; t < g.nodes; ++t)
    if (auto side = small_cut(r, 0, t); side && seen.insert(*side).second)
      out.push_back(std::move(*side));
  return out;
}

/// The cuts inside CBC's search, at every node and every integer solution.
class SubtourCuts : public CglCutGenerator {
 public:
  explicit SubtourCuts(const Graph& g) : g_(&g) {}
  CglCutGenerator* clone() const override { return new SubtourCuts(*this); }
  void generateCuts(const OsiSolverInterface& si, OsiCuts& cs,
                    const CglTreeInfo = CglTreeInfo()) override {
    for (const std::vector<char>& in_s : violated_sets(*g_, si.getColSolution()))
      cs.insert(cut_row(*g_, in_s));
  }

 private:
  const Graph* g_;
};

inline void add_cuts(OsiSolverInterface& lp, const Graph& g,
                     const std::vector<std::vector<char>>& sets) {
  for (const std::vector<char>& in_s : sets) {
    const OsiRowCut cut = cut_row(g, in_s);
    lp.applyRowCuts(1, &cut);
  }
}

/// Re-solves the LP relaxation and cuts it until no cut is violated: cheap, and
/// every MIP's root starts from it. Returns the rounds.
inline int cut_lp(OsiClpSolverInterface& lp, const Graph& g) {
  for (int rounds = 0;; ++rounds) {
    lp.resolve();
    if (!lp.isProvenOptimal()) return rounds;
    const std::vector<std::vector<char>> sets = violated_sets(g, lp.getColSolution());
    if (sets.empty()) return rounds;
    add_cuts(lp, g, sets);
  }
}

/// The integer optimum of `lp` with the cuts CBC adds, rounded; empty unless
/// proven in time. No preprocessing: the cuts name lp's columns.
inline std::optional<std::vector<double>> solve_mip(const OsiClpSolverInterface& lp, const Graph& g,
                                                    double seconds) {
  OsiClpSolverInterface copy(lp);
  for (int c = 0; c < copy.getNumCols(); ++c) copy.setInteger(c);
  OsiBabSolver lazy(4);  // an integer solution goes through the cut generators
  copy.setAuxiliaryInfo(&lazy);
  CbcModel model(copy);
  model.setLogLevel(0);
  model.solver()->messageHandler()->setLogLevel(0);
  model.setAllowableGap(0);
  model.setAllowableFractionGap(1e-9);
  model.setMaximumSeconds(std::max(seconds, 0.01));
  SubtourCuts subtours(g);
  model.addCutGenerator(&subtours, 1, "subtours", true, true);
  model.cutGenerator(0)->setMustCallAgain(true);
  CglGomory gomory;
  model.addCutGenerator(&gomory, -1, "gomory");
  CglZeroHalf zero_half;
  model.addCutGenerator(&zero_half, -1, "zero-half");
  model.branchAndBound();
  if (!model.isProvenOptimal() || model.bestSolution() == nullptr) return std::nullopt;
  std::vector<double> x(model.bestSolution(), model.bestSolution() + lp.getNumCols());
  for (double& v : x) v = std::round(v);
  return x;
}

}  // namespace rpp

/// The least cost of a closed route on usable lanes that drives every lane of
/// `required` (distinct lanes, all strongly connected: else solved is false).
inline ExactTour exact_lane_tour(const Map& map, const std::vector<LaneIndex>& required,
                                 double time_limit_s = 60) {
  ExactTour out;
  if (required.empty()) return out.solved = true, out;
  const auto t0 = std::chrono::steady_clock::now();
  const auto left = [&] {
    return time_limit_s -
           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const std::optional<rpp::Graph> g = rpp::build_graph(map, required);
  if (!g) return out;
  OsiClpSolverInterface lp;
  rpp::load_model(lp, *g);
  lp.initialSolve();
  out.cut_rounds = rpp::cut_lp(lp, *g);
  // CBC may take an integer solution its generators did not see: what it
  // returns is checked, and cut, here.
  while (left() > 0) {
    ++out.mip_solves;
    const std::optional<std::vector<double>> x = rpp::solve_mip(lp, *g, left());
    if (!x) return out;
    const std::vector<std::vector<char>> parts = rpp::split_parts(*g, x->data(), 0.5);
    if (parts.empty()) {
      for (std::size_t a = 0; a < g->arc.size(); ++a) out.cost += g->weight[a] * (*x)[a];
      out.solved = true;
      return out;
    }
    rpp::add_cuts(lp, *g, parts);
    out.cut_rounds += 1 + rpp::cut_lp(lp, *g);
  }
  return out;
}

}  // namespace laneplan::test
