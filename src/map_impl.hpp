// Map::Impl: what a built Map holds. Included by the planner and metrics; the
// CGAL types stay behind SemanticMap and RoadNetwork.
#pragma once

#include <memory>
#include <vector>

#include "boundary_crossings.hpp"
#include "grid_cache.hpp"
#include "laneplan/map.hpp"
#include "laneplan/potential_map.hpp"
#include "road_network.hpp"
#include "semantic_map.hpp"
#include "static_layer.hpp"

namespace laneplan {

struct Map::Impl {
  MapData data;
  MapOptions options;
  MapStats stats;
  detail::StaticLayer static_layer;
  std::unique_ptr<detail::SemanticMap> semantic;
  std::unique_ptr<detail::RoadNetwork> network;
  /// One per intersection, in MapData::areas order (potential_map.hpp).
  std::vector<PotentialMap> potential_maps;
  /// Lane crossings of each intersection boundary, in MapData::areas order
  /// (boundary_crossings.hpp).
  std::vector<detail::IntersectionCrossings> crossings;
  /// Crossing fields and the fallback grid, built on first use (grid_cache.hpp).
  std::unique_ptr<detail::GridCache> grids;
};

}  // namespace laneplan
