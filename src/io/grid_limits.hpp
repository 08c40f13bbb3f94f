// The static layer's grid without an occupancy map, and the memory its tiles need
// (docs/design.md §2.5): one rule shared by io::read_map (refuse before building)
// and StaticLayer::build (refuse before allocating).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "core/tiled_raster.hpp"
#include "io/limits.hpp"
#include "laneplan/map_data.hpp"

namespace laneplan::io::limits {

struct StaticGridEstimate {
  Bounds2 bounds;                ///< of every area and lane
  Point2 origin;                 ///< of cell (0, 0): bounds minus the margin
  double width = 0, height = 0;  ///< cells (doubles: they may be absurd)
  double box_tiles = 0;          ///< tiles of the index
  double area_tiles = 0;         ///< tiles touching a passable area's box
  double bytes = 0;              ///< area_tiles x tile bytes + box_tiles x index bytes
};

/// Tile bytes of the widest tiled array.
inline constexpr double kTileBytes = static_cast<double>(detail::kTileCells * kTiledBytesPerCell);

/// Tiles touching the boxes of the passable areas: their sum, or (when the sum is
/// over the limit but the index is not) the size of their union.
inline double passable_tiles(const MapData& data, const StaticGridEstimate& e, double res) {
  struct Box {
    std::size_t c0, r0, c1, r1;
  };
  std::vector<Box> boxes;
  double sum = 0;
  const auto tile = [&](double v, double origin, double cells) {
    const double c = std::clamp(std::floor((v - origin) / res), 0.0, std::max(0.0, cells - 1));
    return static_cast<std::size_t>(c) >> detail::kTileShift;
  };
  for (const AreaData& area : data.areas) {
    if (area.kind == AreaKind::kObstacle) continue;
    for (const PolygonData& poly : area.polygons) {
      Bounds2 b;
      for (const Point2& p : poly.outer) b.extend(p);
      if (b.empty()) continue;
      const Box x{tile(b.min_x, e.origin.x, e.width), tile(b.min_y, e.origin.y, e.height),
                  tile(b.max_x, e.origin.x, e.width), tile(b.max_y, e.origin.y, e.height)};
      sum += static_cast<double>(x.c1 - x.c0 + 1) * static_cast<double>(x.r1 - x.r0 + 1);
      boxes.push_back(x);
    }
  }
  if (sum * kTileBytes <= static_cast<double>(kMaxAllocationBytes) ||
      e.box_tiles * kTileIndexBytes > static_cast<double>(kMaxAllocationBytes))
    return sum;
  const std::size_t tx = detail::tiles_along(static_cast<std::uint64_t>(e.width));
  std::vector<bool> hit(static_cast<std::size_t>(e.box_tiles), false);
  double n = 0;
  for (const Box& x : boxes)
    for (std::size_t r = x.r0; r <= x.r1; ++r) {
      for (std::size_t c = x.c0; c <= x.c1; ++c)
        if (!hit[r * tx + c]) {
          hit[r * tx + c] = true;
          ++n;
        }
    }
  return n;
}

/// The grid at `res` over the map's areas and lanes plus `margin`, and its tiles.
inline StaticGridEstimate estimate_static_grid(const MapData& data, double res, double margin) {
  StaticGridEstimate e;
  for (const AreaData& area : data.areas)
    for (const PolygonData& poly : area.polygons)
      for (const Point2& p : poly.outer) e.bounds.extend(p);
  for (const LaneData& lane : data.lanes)
    for (const Point2& p : lane.points) e.bounds.extend(p);
  if (e.bounds.empty()) return e;
  const Bounds2& b = e.bounds;
  e.origin = {b.min_x - margin, b.min_y - margin};
  e.width = std::max(1.0, std::ceil((b.max_x - b.min_x + 2 * margin) / res));
  e.height = std::max(1.0, std::ceil((b.max_y - b.min_y + 2 * margin) / res));
  e.box_tiles = std::ceil(e.width / detail::kTileSize) * std::ceil(e.height / detail::kTileSize);
  if (e.width * e.height <= static_cast<double>(kMaxGridCells))
    e.area_tiles = passable_tiles(data, e, res);
  e.bytes = e.area_tiles * kTileBytes + e.box_tiles * static_cast<double>(kTileIndexBytes);
  return e;
}

/// Why the estimated grid cannot be built, or "" when it can.
inline std::string static_grid_problem(const StaticGridEstimate& e, double res) {
  if (e.bounds.empty()) return "";
  std::ostringstream out;
  out.precision(15);
  const Bounds2& b = e.bounds;
  out << "the map's areas and lanes span " << (b.max_x - b.min_x) << " m x " << (b.max_y - b.min_y)
      << " m; without an occupancy map its static layer at grid_resolution " << res << " m has "
      << e.width << " x " << e.height << " = " << e.width * e.height << " cells";
  if (e.width * e.height > static_cast<double>(kMaxGridCells)) {
    out << ", more than " << kMaxGridCells << " (2^31 - 1, 32-bit cell indices)";
  } else if (e.bytes > static_cast<double>(kMaxAllocationBytes)) {
    out << "; its " << e.area_tiles << " tiles of 64 x 64 cells near passable areas and index of "
        << e.box_tiles << " tiles need " << e.bytes << " bytes, above the limit of "
        << bytes_text(kMaxAllocationBytes) << " (" << kTiledBytesPerCell << " bytes a cell)";
  } else {
    return "";
  }
  out << "; raise grid_resolution or name an occupancy map";
  return out.str();
}

}  // namespace laneplan::io::limits
