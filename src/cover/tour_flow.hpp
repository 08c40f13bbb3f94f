// The second way to a rural-postman tour (docs/coverage.md): the balanced arc
// multiset (required arcs + least-cost balancing copies) is connected part by
// part. Each join forces a path from one part to another and re-balances at
// least cost with one augmenting path in the residual graph, so the multiset
// stays the cheapest balanced one that holds every forced path. An Euler walk
// of the result is the tour. Knows nothing of maps.
#pragma once

#include <cstddef>
#include <vector>

#include "cover/postman.hpp"

namespace laneplan::detail {

/// The arcs of a rural-postman instance with integer costs: exact sums, so the
/// residual graph of a least-cost multiset has no negative cycle.
struct FlowInstance {
  std::size_t vertices = 0;
  const std::vector<Arc>* arcs = nullptr;
  std::vector<long> cost;    ///< per arc, scaled
  std::vector<char> inside;  ///< per arc: usable (the tour's strong component)
};

/// Arc counts `x` (a least-cost balanced multiset with x >= lower) joined into
/// one part by forced paths, greedily and then by local search, from two starts
/// (the cheaper kept). Returns the joined counts (`x` when it is one part
/// already), or an empty vector when the joins run out.
std::vector<long> join_parts(const FlowInstance& in, std::vector<long> lower, std::vector<long> x);

/// An Euler walk over the counts (balanced and connected), from arc `first`.
std::vector<std::size_t> euler_walk(const FlowInstance& in, const std::vector<long>& x,
                                    std::size_t first);

}  // namespace laneplan::detail
