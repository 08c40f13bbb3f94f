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

/// Calls near(col, row) for every cell whose closed square comes closer than
/// `radius` to an edge of the polygon (outer ring and holes), or that an edge
/// passes through (at any radius), by the exact distance between the square and
/// each edge; within the tolerance of `radius`, or of the square's sides, counts
/// as on them (core/tolerance.hpp). Cells inside the polygon
/// but farther than `radius` from its edges are not visited: fill_polygon has them.
/// Only cells for which candidate(col, row) holds are tested.
void cells_near_edges(const PolygonData& polygon, const GridSpec& grid, double radius,
                      const std::function<bool(int, int)>& candidate,
                      const std::function<void(int, int)>& near);

}  // namespace laneplan::detail
