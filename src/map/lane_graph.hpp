// The lane graph as a Boost.Graph adjacency list, for the files that build or
// search it. Apart from road_network.hpp, which most of the planner reads, so
// that Boost.Graph is parsed only where it is used.
#pragma once

#include <type_traits>

#include <boost/graph/adjacency_list.hpp>

#include "map/road_network.hpp"

namespace laneplan::detail {

/// A class, not an alias, so that road_network.hpp can declare it; Boost.Graph's
/// functions take it as the adjacency_list it is.
struct LaneGraph : boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS,
                                         boost::no_property, LaneEdge> {
  using adjacency_list::adjacency_list;
};

static_assert(std::is_same_v<boost::graph_traits<LaneGraph>::vertex_descriptor, GraphVertex>,
              "road_network.hpp's GraphVertex is the lane graph's vertex descriptor");

}  // namespace laneplan::detail
