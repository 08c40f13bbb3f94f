#include "cover/tour_bound.hpp"

#include <cmath>
#include <limits>
#include <numeric>

#include <coin/ClpSimplex.hpp>

namespace laneplan::detail {
namespace {

constexpr std::size_t kNoRow = SIZE_MAX;

/// Rounds of cuts at most; each round re-solves from the last basis.
constexpr int kCutRounds = 60;
/// Support thresholds at which the components are looked for: a fractional
/// solution can hold a set together with copies that add up to less than one.
constexpr double kThresholds[] = {1e-6, 0.25, 0.5, 0.75};
/// Cuts are added when violated by more than this (copies).
constexpr double kViolation = 1e-6;

struct Program {
  std::vector<std::size_t> column;  ///< per arc: its column, kNoRow if outside
  std::vector<std::size_t> arc;     ///< per column: its arc
  std::vector<double> required;     ///< per arc: required copies (0 or 1)
};

/// Columns (deadhead copies of each inside arc) and balance rows (per vertex:
/// copies out - copies in = required in - required out).
Program load(ClpSimplex& lp, std::size_t n, const std::vector<Arc>& arcs,
             const std::vector<std::size_t>& required, const std::vector<char>& inside) {
  Program p{std::vector<std::size_t>(arcs.size(), kNoRow), {}, std::vector<double>(arcs.size())};
  for (std::size_t k : required) p.required[k] = 1;
  std::vector<double> rhs(n, 0.0), cost;
  std::vector<CoinBigIndex> start{0};
  std::vector<int> row;
  std::vector<double> value;
  for (std::size_t k = 0; k < arcs.size(); ++k) {
    rhs[arcs[k].to] += p.required[k];
    rhs[arcs[k].from] -= p.required[k];
    if (!inside[k] || arcs[k].from == arcs[k].to) continue;  // a loop never balances
    p.column[k] = p.arc.size();
    p.arc.push_back(k);
    cost.push_back(arcs[k].weight);
    row.insert(row.end(), {static_cast<int>(arcs[k].from), static_cast<int>(arcs[k].to)});
    value.insert(value.end(), {1.0, -1.0});
    start.push_back(static_cast<CoinBigIndex>(row.size()));
  }
  const std::vector<double> lower(p.arc.size(), 0.0), upper(p.arc.size(), COIN_DBL_MAX);
  lp.loadProblem(static_cast<int>(p.arc.size()), static_cast<int>(n), start.data(), row.data(),
                 value.data(), lower.data(), upper.data(), cost.data(), rhs.data(), rhs.data());
  return p;
}

struct Cut {
  std::vector<int> columns;
};

/// Per vertex, its component of the arcs driven more than `t` times (required
/// copies included); kNoRow where none.
std::vector<std::size_t> components(std::size_t n, const std::vector<Arc>& arcs,
                                    const std::vector<double>& x, double t) {
  std::vector<char> used(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) used[k] = x[k] > t;
  std::size_t count = 0;
  return weak_parts(n, arcs, used, count);
}

/// The sets that hold required arcs, at each threshold, whose leaving copies add
/// up to less than one: a cut each (the copies leaving it >= 1).
std::vector<Cut> violated_cuts(std::size_t n, const std::vector<Arc>& arcs, const Program& p,
                               const std::vector<double>& x,
                               const std::vector<std::size_t>& required) {
  std::vector<Cut> cuts;
  for (double t : kThresholds) {
    const std::vector<std::size_t> comp = components(n, arcs, x, t);
    std::vector<double> leaving(n, 0.0);
    std::vector<std::vector<int>> columns(n);
    for (std::size_t k = 0; k < arcs.size(); ++k) {
      const std::size_t a = comp[arcs[k].from];
      if (a == kNoRow || a == comp[arcs[k].to] || p.column[k] == kNoRow) continue;
      leaving[a] += x[k];
      columns[a].push_back(static_cast<int>(p.column[k]));
    }
    std::vector<char> holds(n, 0);
    std::size_t sets = 0;
    for (std::size_t k : required)
      if (!holds[comp[arcs[k].from]]) holds[comp[arcs[k].from]] = 1, ++sets;
    if (sets < 2) continue;
    for (std::size_t r = 0; r < n; ++r)
      if (holds[r] && leaving[r] < 1.0 - kViolation) cuts.push_back({std::move(columns[r])});
  }
  return cuts;
}

void add_cuts(ClpSimplex& lp, const std::vector<Cut>& cuts) {
  for (const Cut& c : cuts) {
    const std::vector<double> ones(c.columns.size(), 1.0);
    lp.addRow(static_cast<int>(c.columns.size()), c.columns.data(), ones.data(), 1.0, COIN_DBL_MAX);
  }
}

}  // namespace

double connected_bound(std::size_t vertices, const std::vector<Arc>& arcs,
                       const std::vector<std::size_t>& required, const std::vector<char>& inside) {
  ClpSimplex lp;
  lp.setLogLevel(0);
  const Program p = load(lp, vertices, arcs, required, inside);
  double base = 0;
  for (std::size_t k : required) base += arcs[k].weight;
  if (lp.dual() != 0 || !lp.isProvenOptimal()) return std::numeric_limits<double>::quiet_NaN();
  for (int round = 0; round < kCutRounds; ++round) {
    std::vector<double> x = p.required;
    const double* y = lp.primalColumnSolution();
    for (std::size_t c = 0; c < p.arc.size(); ++c) x[p.arc[c]] += y[c];
    const std::vector<Cut> cuts = violated_cuts(vertices, arcs, p, x, required);
    if (cuts.empty()) break;
    add_cuts(lp, cuts);
    if (lp.dual() != 0 || !lp.isProvenOptimal()) return std::numeric_limits<double>::quiet_NaN();
  }
  return base + lp.objectiveValue();
}

}  // namespace laneplan::detail
