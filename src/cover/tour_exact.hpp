// The exact tour where the instance is small: the least-cost cyclic order of
// the required arcs, an asymmetric travelling-salesman problem on the least
// deadheads between them (a closed walk cut at each required arc's first pass
// is such an order, each drive between two at least the least one). Subtours
// are cut round by round, each round an integer program solved by COIN-OR CBC
// within a node limit (docs/coverage.md). Knows nothing of maps.
#pragma once

#include <cstddef>
#include <vector>

namespace laneplan::detail {

/// cost[i][j] (i != j): required arc i's weight plus the least deadhead from its
/// head to arc j's tail; finite. Returns the positions in the optimal cyclic
/// order, or an empty vector when it is not proven within the limits.
std::vector<std::size_t> exact_order(const std::vector<std::vector<double>>& cost);

}  // namespace laneplan::detail
