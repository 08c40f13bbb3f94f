// A lower bound on the rural-postman tour that knows it must be connected: the
// linear program of the balancing (deadhead copies of each arc, >= 0, every
// vertex balanced) with a cut for every set of vertices found that holds some
// required arcs but not all: at least one copy must leave it. Solved by Clp's
// dual simplex, cuts added round by round (docs/coverage.md). Knows nothing of
// maps.
#pragma once

#include <cstddef>
#include <vector>

#include "cover/postman.hpp"

namespace laneplan::detail {

/// The required weights plus the program's optimum: >= the balancing bound
/// (the program without cuts), <= every closed walk driving the required arcs
/// over the `inside` arcs. NaN when the solver fails.
double connected_bound(std::size_t vertices, const std::vector<Arc>& arcs,
                       const std::vector<std::size_t>& required, const std::vector<char>& inside);

}  // namespace laneplan::detail
