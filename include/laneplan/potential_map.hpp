// The two-layer potential map of the paper (Sec. III-B Case 2, Eq. (4), Fig. 5),
// one grid per intersection, built once in Map::build and read-only afterwards.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "laneplan/types.hpp"

namespace laneplan {

/// Cell values of the layers: 0 .. kPotentialScale is p / p0 scaled to 16 bits;
/// kLethal marks a cell of the inflated static layer.
inline constexpr std::uint16_t kPotentialScale = 65534;
inline constexpr std::uint16_t kLethal = 65535;

/// One intersection's grids. All layers are row-major, bottom row first,
/// width*height cells; cell (c, r) covers [origin.x + c*res, +res) x
/// [origin.y + r*res, +res) and its value is taken at the cell centre.
struct PotentialMap {
  std::size_t area = 0;  ///< index into MapData::areas (an intersection)
  std::string id;        ///< the intersection's id
  int width = 0;
  int height = 0;
  double resolution = 0.05;  ///< metres per cell (MapOptions::grid_resolution)
  Point2 origin;             ///< lower-left corner of cell (0, 0)
  /// Layer 1: kLethal where the static layer (occupancy + semantic obstacles,
  /// inflated by robot_radius) is not free, else 0.
  std::vector<std::uint16_t> static_layer;
  /// Layer 2: Eq. (4), p = p0 [1 - exp(-d^2 / 2 sigma^2)] with d the exact distance
  /// from the cell centre to the nearest lane, scaled by kPotentialScale / p0, for
  /// cells in a passable area; 0 elsewhere.
  std::vector<std::uint16_t> semantic_layer;
  /// max(layer 1, layer 2) per cell: the map the grid search runs on.
  std::vector<std::uint16_t> combined;

  bool in_bounds(int c, int r) const { return c >= 0 && r >= 0 && c < width && r < height; }
  std::size_t index(int c, int r) const { return static_cast<std::size_t>(r) * width + c; }
  Point2 cell_centre(int c, int r) const {
    return {origin.x + (c + 0.5) * resolution, origin.y + (r + 0.5) * resolution};
  }
};

}  // namespace laneplan
