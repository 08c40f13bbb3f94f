// The query on the contraction hierarchy (docs/planning.md, "Search"): a forward
// search upwards from every source at its cost, a backward search upwards from
// every target at its cost, alternating, stopped when neither can beat the best
// meeting; then the shortcuts are unpacked into lane-graph vertices.
#pragma once

#include <limits>
#include <vector>

#include "map/contraction_hierarchy.hpp"

namespace laneplan::detail {

/// A vertex the search starts from (or ends at) with a cost already paid (still
/// to pay); `index` is the caller's (a candidate), returned with the path.
struct Seed {
  GraphVertex vertex = 0;
  double cost = 0.0;
  int index = -1;
};

struct HierarchyPath {
  bool found = false;
  double cost = std::numeric_limits<double>::infinity();
  int source = -1, target = -1;       ///< Seed::index of the ends
  std::vector<GraphVertex> vertices;  ///< source vertex ... target vertex
};

/// The cheapest source cost + path + target cost below `bound`, or not found.
/// cost is summed along the unpacked path from the source on, in driving order
/// (as a Dijkstra from the sources sums it). At most one seed per vertex a side.
HierarchyPath search_hierarchy(const ContractionHierarchy& ch, const std::vector<Seed>& sources,
                               const std::vector<Seed>& targets, double bound);

}  // namespace laneplan::detail
