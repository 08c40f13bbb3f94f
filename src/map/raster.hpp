// Scan-line rasterisation of polygons onto a grid (static layer, garage occupancy).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/tiled_raster.hpp"

#include "laneplan/map_data.hpp"

namespace laneplan::detail {

struct GridSpec {
  int width = 0;
  int height = 0;
  double resolution = 0.05;
  Point2 origin;  ///< lower-left corner of cell (0, 0)
};

/// Sets to `value` every cell of mask (row-major, bottom row first, size
/// width*height) whose centre lies inside the polygon (holes excluded, even-odd
/// rule over all its rings; a centre exactly on an edge counts as inside).
void fill_polygon(const PolygonData& polygon, const GridSpec& grid, std::vector<std::uint8_t>& mask,
                  std::uint8_t value);
/// The same on a tiled mask of the grid's size: no dense box is allocated.
void fill_polygon(const PolygonData& polygon, const GridSpec& grid, TiledRaster<std::uint8_t>& mask,
                  std::uint8_t value);
/// The cells fill_polygon sets, as row spans: span(row, c0, c1), c0 <= c1, inclusive.
void polygon_spans(const PolygonData& polygon, const GridSpec& grid,
                   const std::function<void(int, int, int)>& span);

}  // namespace laneplan::detail
