// Scan-line rasterisation of polygons onto a grid (static layer, garage occupancy).
#pragma once

#include <cstdint>
#include <vector>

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

}  // namespace laneplan::detail
