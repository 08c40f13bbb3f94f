// Query-independent grid work, computed once per map on first use (docs/design.md):
//  * per intersection, one cost field per boundary crossing on its potential map
//    (symmetric step costs make field[cell] the exact cost between that cell and
//    the crossing, both ways), so a Case 2 query reads the cost from p_s to every
//    exit and from every entry to p_g by lookup;
//  * the whole-map fallback grid: the static layer's cells with the potential of
//    Eq. (4) (lethal where the static layer is not free).
// Each is built at most once, by the first query that needs it, under
// std::call_once: a built Map stays safe to query from many threads, and a map
// whose queries never enter an intersection never pays for it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "core/tiled_raster.hpp"
#include "grid/grid_search.hpp"
#include "laneplan/map_options.hpp"
#include "laneplan/potential_map.hpp"
#include "map/map_impl.hpp"

namespace laneplan::detail {

/// The field of one boundary crossing.
struct CrossingField {
  std::int32_t cell = -1;           ///< the crossing point's cell; -1 outside the grid
  std::vector<std::uint32_t> cost;  ///< grid_field32 from `cell`; empty when unusable
};

/// The fields of one intersection, in IntersectionCrossings::crossings order.
struct IntersectionFields {
  std::vector<CrossingField> fields;
};

class GridCache {
 public:
  /// The map's parts; they outlive the cache (both live in one Map::Impl).
  GridCache(const std::vector<Intersection>& intersections, const StaticLayer& static_layer,
            const RoadNetwork& network, const MapOptions& options);

  /// The fields of intersections[i]'s crossings (built on first call).
  const IntersectionFields& fields(std::size_t i) const;
  /// The fallback grid (built on first call).
  const TiledGrid& fallback_grid() const;
  /// Connected components of the fallback grid's passable cells (label_components),
  /// built with it.
  const TiledRaster<std::uint32_t>& fallback_components() const;

 private:
  const std::vector<Intersection>& intersections_;
  const StaticLayer& static_layer_;
  const RoadNetwork& network_;
  MapOptions options_;
  std::unique_ptr<std::once_flag[]> field_once_;
  mutable std::vector<IntersectionFields> fields_;
  mutable std::once_flag fallback_once_;
  mutable TiledGrid fallback_;
  mutable TiledRaster<std::uint32_t> fallback_components_;
};

/// The map's grid cache, made on first call (thread-safe): nothing here is
/// built by Map::build, so the map stage does not depend on this one.
const GridCache& grids_of(const Map& map);

/// The whole-map grid of the fallback: the frame of the static layer, combined =
/// kLethal where the static layer is not StaticCell::kFree, else Eq. (4) of the distance to the
/// nearest lane (every lane, usable or not: the potential describes the road, not
/// its state), sampled once per block of kFallbackBlock x kFallbackBlock cells at
/// the block centre (sigma is metres, the cells centimetres: a block of 0.4 m moves
/// the potential by at most a few per cent of p0). Tiles of the static layer with no
/// free cell stay uniform kLethal (no storage).
inline constexpr int kFallbackBlock = 8;
static_assert(kTileSize % kFallbackBlock == 0, "a block lies in one tile");
TiledGrid build_fallback_grid(const StaticLayer& static_layer, const RoadNetwork& network,
                              const MapOptions& options);

/// Connected components of the passable cells under the grid search's moves (8
/// neighbours, a diagonal only where both side cells are passable; a knight's
/// move joins nothing more, its two middle cells being passable): one label
/// per cell, 0 for lethal cells, 1, 2, ... in order of each component's first cell.
/// Two cells are joined by a grid path if and only if they share a non-zero label.
/// Tiled like the grid: uniform 0 where it is uniform kLethal, and a tile of one
/// label collapsed.
TiledRaster<std::uint32_t> label_components(const TiledGrid& grid);

}  // namespace laneplan::detail
