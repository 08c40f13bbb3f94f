#include "cover/tour_exact.hpp"

#include <cmath>
#include <numeric>

#include <coin/CbcModel.hpp>
#include <coin/CoinPackedMatrix.hpp>
#include <coin/CoinPackedVector.hpp>
#include <coin/OsiClpSolverInterface.hpp>

namespace laneplan::detail {
namespace {

/// Rounds of subtour cuts at most, and branch-and-bound nodes a round: past
/// them the heuristic tour stands (limits by count, not time, so that the
/// result does not depend on the machine's load).
constexpr int kMaxRounds = 20;
constexpr int kMaxNodes = 500;

struct Columns {
  std::vector<std::pair<std::size_t, std::size_t>> arc;  ///< (i, j) per column
};

/// Binary x_ij: each required arc followed by exactly one other, and preceded.
Columns load(OsiClpSolverInterface& lp, const std::vector<std::vector<double>>& cost) {
  const std::size_t n = cost.size();
  Columns c;
  CoinPackedMatrix m(true, 0, 0);
  m.setDimensions(static_cast<int>(2 * n), 0);
  std::vector<double> obj;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      CoinPackedVector col;
      col.insert(static_cast<int>(i), 1.0);
      col.insert(static_cast<int>(n + j), 1.0);
      m.appendCol(col);
      c.arc.emplace_back(i, j);
      obj.push_back(cost[i][j]);
    }
  const std::vector<double> ones(2 * n, 1.0), lo(c.arc.size(), 0.0), hi(c.arc.size(), 1.0);
  lp.loadProblem(m, lo.data(), hi.data(), obj.data(), ones.data(), ones.data());
  for (std::size_t k = 0; k < c.arc.size(); ++k) lp.setInteger(static_cast<int>(k));
  lp.messageHandler()->setLogLevel(0);
  return c;
}

/// Per position its successor in the integer solution.
std::vector<std::size_t> successors(const Columns& c, const double* x, std::size_t n) {
  std::vector<std::size_t> next(n, SIZE_MAX);
  for (std::size_t k = 0; k < c.arc.size(); ++k)
    if (x[k] > 0.5) next[c.arc[k].first] = c.arc[k].second;
  return next;
}

/// The cycles of the successors, each as its positions marked.
std::vector<std::vector<char>> cycles(const std::vector<std::size_t>& next) {
  std::vector<std::vector<char>> out;
  std::vector<char> seen(next.size(), 0);
  for (std::size_t s = 0; s < next.size(); ++s) {
    if (seen[s]) continue;
    out.emplace_back(next.size(), 0);
    for (std::size_t v = s; !seen[v]; v = next[v]) seen[v] = out.back()[v] = 1;
  }
  return out;
}

/// x(arcs leaving S) >= 1 for each cycle S: every set must be left.
void cut_subtours(OsiClpSolverInterface& lp, const Columns& c,
                  const std::vector<std::vector<char>>& sets) {
  for (const std::vector<char>& in : sets) {
    CoinPackedVector row;
    for (std::size_t k = 0; k < c.arc.size(); ++k)
      if (in[c.arc[k].first] && !in[c.arc[k].second]) row.insert(static_cast<int>(k), 1.0);
    lp.addRow(row, 1.0, COIN_DBL_MAX);
  }
}

/// One round's integer program; empty when not solved to optimality.
std::vector<std::size_t> solve_round(const OsiClpSolverInterface& lp, const Columns& c,
                                     std::size_t n) {
  CbcModel model(lp);  // works on its own copy of lp
  model.setLogLevel(0);
  model.messageHandler()->setLogLevel(0);
  model.solver()->messageHandler()->setLogLevel(0);
  model.setAllowableGap(1e-9);
  model.setAllowableFractionGap(0.0);
  model.setMaximumNodes(kMaxNodes);
  model.setNumberThreads(0);
  model.branchAndBound();
  if (!model.isProvenOptimal() || model.bestSolution() == nullptr) return {};
  return successors(c, model.bestSolution(), n);
}

}  // namespace

std::vector<std::size_t> exact_order(const std::vector<std::vector<double>>& cost) {
  const std::size_t n = cost.size();
  if (n <= 2) {
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    return order;
  }
  OsiClpSolverInterface lp;
  const Columns c = load(lp, cost);
  for (int round = 0; round < kMaxRounds; ++round) {
    const std::vector<std::size_t> next = solve_round(lp, c, n);
    if (next.empty()) return {};
    const std::vector<std::vector<char>> sets = cycles(next);
    if (sets.size() == 1) {
      std::vector<std::size_t> order{0};
      for (std::size_t v = next[0]; v != 0; v = next[v]) order.push_back(v);
      return order;
    }
    cut_subtours(lp, c, sets);
  }
  return {};
}

}  // namespace laneplan::detail
