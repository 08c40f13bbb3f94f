// Builder of the two-layer potential maps (one grid per intersection), run once by
// Map::build. See include/laneplan/potential_map.hpp for the layers' meaning.
#pragma once

#include <vector>

#include "laneplan/map_data.hpp"
#include "laneplan/map_options.hpp"
#include "laneplan/potential_map.hpp"
#include "map/road_network.hpp"
#include "map/semantic_map.hpp"
#include "map/static_layer.hpp"

namespace laneplan::detail {

/// Options of the potential maps beyond MapOptions (potential_sigma, potential_max,
/// grid_resolution): the margin around each intersection polygon.
struct PotentialMapOptions {
  /// Grid margin around the intersection polygon's bounding box. Unit: metres.
  /// DEFAULT: 1
  double margin = 1.0;
};

/// One PotentialMap per intersection area, in the order of MapData::areas. Each grid
/// covers the bounding box of all the area's polygons plus options.margin, with
/// cell edges on multiples of map_options.grid_resolution from (0, 0).
std::vector<PotentialMap> build_potential_maps(const MapData& data, const MapOptions& map_options,
                                               const StaticLayer& static_layer,
                                               const SemanticMap& semantic,
                                               const RoadNetwork& network,
                                               const PotentialMapOptions& options = {});

/// Eq. (4) quantised: round((1 - exp(-d^2 / 2 sigma^2)) * kPotentialScale), from d^2.
std::uint16_t quantised_potential(double d2, double sigma);

}  // namespace laneplan::detail
