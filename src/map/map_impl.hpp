// Map::Impl: what a built Map holds, and detail::impl_of(map) to reach it from the
// library's later stages (grid, plan, output), its tests and its benchmarks. The
// CGAL types stay behind SemanticMap and RoadNetwork.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "laneplan/map.hpp"
#include "laneplan/potential_map.hpp"
#include "map/boundary_crossings.hpp"
#include "map/road_network.hpp"
#include "map/semantic_map.hpp"
#include "map/static_layer.hpp"

namespace laneplan {

namespace detail {

/// One intersection of the map: its area, its potential map and the lanes that
/// cross its boundary. Records are in MapData::areas order.
struct Intersection {
  std::size_t area = 0;  ///< index into MapData::areas
  /// Into Map::Impl::potential_maps (fixed once built); null when it has none.
  const PotentialMap* potential = nullptr;
  IntersectionCrossings crossings;
};

}  // namespace detail

struct Map::Impl {
  /// The local frame (docs/design.md §3.15): map coordinates = local + offset.
  /// (0, 0) for a map near the origin, which is its own local frame.
  Point2 offset;
  /// A map far from the origin is built as `local`, its data moved by -offset,
  /// and every stage reads that; this Impl then holds the caller's data, the
  /// stats and what the public accessors hand out by reference (lanes and
  /// potential maps) moved back into the map frame, and nothing else.
  std::shared_ptr<const Map> local;
  std::vector<Lane> map_frame_lanes;
  MapData data;
  MapOptions options;
  MapStats stats;
  detail::StaticLayer static_layer;
  std::unique_ptr<detail::SemanticMap> semantic;
  std::unique_ptr<detail::RoadNetwork> network;
  /// Lane feature id (or "#<index>") -> its two-node lanes in piece order.
  std::unordered_map<std::string, std::vector<LaneIndex>> lanes_by_id;
  /// One per intersection, in MapData::areas order (map/potential_map.hpp).
  std::vector<PotentialMap> potential_maps;
  std::vector<detail::Intersection> intersections;
  /// Per area (MapData::areas): index into intersections, or -1.
  std::vector<int> intersection_of_area;
  /// A slot for a later stage's query-independent work on this map (the grid
  /// stage keeps its crossing fields and fallback grid here): made by the first
  /// query that needs it, under the flag, so a Map stays const and shared. The
  /// map stage neither builds it nor knows its type (type-erased).
  mutable std::once_flag cache_once;
  mutable std::shared_ptr<const void> cache;

  /// The intersection record of area `area`, or null.
  const detail::Intersection* intersection_at(std::size_t area) const {
    if (area >= intersection_of_area.size() || intersection_of_area[area] < 0) return nullptr;
    return &intersections[static_cast<std::size_t>(intersection_of_area[area])];
  }
};

namespace detail {

/// The only door to a Map's insides (a friend of Map). A map far from the
/// origin opens onto its local frame: the stages never see map coordinates.
struct MapAccess {
  using Impl = Map::Impl;
  static const Impl& impl(const Map& map) {
    return map.impl_->local ? *map.impl_->local->impl_ : *map.impl_;
  }
  /// The map in its local frame, or null for a map near the origin (its own).
  static const std::shared_ptr<const Map>& local_frame(const Map& map) { return map.impl_->local; }
};

using MapImpl = MapAccess::Impl;
inline const MapImpl& impl_of(const Map& map) { return MapAccess::impl(map); }
/// Map coordinates of a point of the local frame, and back.
inline Point2 to_map_frame(const Map& map, Point2 p) {
  const Point2 o = impl_of(map).offset;
  return {p.x + o.x, p.y + o.y};
}

}  // namespace detail

}  // namespace laneplan
