// GridFrame: where a raster lies in the map frame and how its cells are numbered.
// The one description of the five grids of the library: the occupancy grid
// (OccupancyData), the static layer (GridView), the potential maps (PotentialMap)
// and, inside src/, the whole-map fallback grid and the rasteriser's grid.
#pragma once

#include <cstddef>

#include "laneplan/types.hpp"

namespace laneplan {

/// An axis-aligned raster of width x height square cells, `resolution` metres a
/// side. Cell (c, r) covers [origin.x + c*res, +res) x [origin.y + r*res, +res):
/// column c counts to +x, row r to +y, so row 0 is the bottom row. Cells are
/// stored row-major, bottom row first (index(c, r) = r * width + c), and a cell's
/// value is the value at its centre. Which cell a point lies in is decided in
/// src/ by one tolerance policy (a point within 1e-9 m of a cell edge is on it,
/// docs/design.md §3.15), not here.
struct GridFrame {
  int width = 0;   ///< columns; a frame with width or height <= 0 has no cells
  int height = 0;  ///< rows
  /// Metres per cell side. DEFAULT: 0.05 (MapOptions::grid_resolution's default)
  double resolution = 0.05;
  Point2 origin;  ///< map frame (metres): the lower-left corner of cell (0, 0)

  /// Number of cells; 0 when width or height is not positive.
  std::size_t cell_count() const {
    return width > 0 && height > 0 ? static_cast<std::size_t>(width) * height : 0;
  }
  bool in_bounds(int c, int r) const { return c >= 0 && r >= 0 && c < width && r < height; }
  /// Row-major index of cell (c, r), which must be in bounds.
  std::size_t index(int c, int r) const { return static_cast<std::size_t>(r) * width + c; }
  /// The centre of cell (c, r), metres; also defined for cells off the grid.
  Point2 cell_centre(int c, int r) const {
    return {origin.x + (c + 0.5) * resolution, origin.y + (r + 0.5) * resolution};
  }
};

inline bool operator==(const GridFrame& a, const GridFrame& b) {
  return a.width == b.width && a.height == b.height && a.resolution == b.resolution &&
         a.origin == b.origin;
}
inline bool operator!=(const GridFrame& a, const GridFrame& b) { return !(a == b); }

}  // namespace laneplan
