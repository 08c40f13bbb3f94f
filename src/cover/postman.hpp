// The directed rural-postman problem on a plain arc list: a closed walk that
// drives every required arc. The balancing of required heads to required tails
// by minimum-cost flow (Boost.Graph) gives the bound and, split into paths, a
// successor for every required arc; its cycles are joined by the cheapest
// exchange of two successors (Karp's patching) and required arcs that other
// paths drive anyway are dropped from the order (docs/coverage.md). Knows
// nothing of maps.
#pragma once

#include <cstddef>
#include <vector>

namespace laneplan::detail {

struct Arc {
  std::size_t from = 0, to = 0;
  double weight = 0.0;  ///< >= 0, finite
};

struct PostmanTour {
  /// Arc indices of the closed walk in driving order (it ends where it starts);
  /// empty when no required arc can be driven.
  std::vector<std::size_t> walk;
  double cost = 0.0;  ///< summed weights of the walk
  /// The best lower bound: balance_bound, the balancing's linear program with
  /// connectivity cuts (cover/tour_bound.hpp), or the cost of a proven optimum.
  double bound = 0.0;
  double balance_bound = 0.0;  ///< required weights + minimum-cost balancing
  /// Components of the balanced graph (required arcs + balancing copies): 1
  /// means the bound is reached.
  std::size_t parts = 0;
  /// Required arcs left out: not strongly connected with the others (the
  /// tour covers the strongly connected component holding the most required weight).
  std::vector<std::size_t> unreachable;
};

/// Weak components of the arcs that `used` marks: per vertex its part, numbered
/// from 0 in the order of the lowest such arc, SIZE_MAX where no such arc
/// touches it; `count` gets the number of parts.
std::vector<std::size_t> weak_parts(std::size_t vertices, const std::vector<Arc>& arcs,
                                    const std::vector<char>& used, std::size_t& count);

/// Throws std::invalid_argument for an arc index or vertex out of range.
PostmanTour solve_postman(std::size_t vertices, const std::vector<Arc>& arcs,
                          const std::vector<std::size_t>& required);

}  // namespace laneplan::detail
