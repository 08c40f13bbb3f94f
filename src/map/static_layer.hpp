// The static layer: occupancy and semantic obstacles on one grid, inflated by
// the robot radius. Plain grid code, no CGAL.
#pragma once

#include <cstdint>
#include <vector>

#include "laneplan/map.hpp"
#include "laneplan/map_data.hpp"
#include "map/raster.hpp"

namespace laneplan::detail {

class StaticLayer {
 public:
  /// With an occupancy grid: its cells (100 = occupied and -1 = unknown are
  /// obstacles), plus the semantic obstacles. Without: the union of the passable
  /// areas is free, minus the semantic obstacles. Then every cell whose centre is
  /// within robot_radius of an obstacle cell's centre (or of the grid's outside)
  /// becomes StaticCell::kInflated. Throws MapError when the grid would be absurdly large.
  static StaticLayer build(const MapData& data, const MapOptions& options);

  const GridSpec& grid() const { return grid_; }
  /// StaticCell values as bytes, row-major, bottom row first.
  const std::vector<std::uint8_t>& cells() const { return cells_; }
  /// The value of cell i (row-major index).
  StaticCell cell(std::size_t i) const { return static_cast<StaticCell>(cells_[i]); }

  bool in_bounds(Point2 p) const;
  /// StaticCell::kObstacle outside the grid.
  StaticCell at(Point2 p) const;
  /// True when every cell the closed segment ab passes through is StaticCell::kFree.
  bool segment_free(Point2 a, Point2 b) const;

 private:
  void inflate(double radius);
  GridSpec grid_;
  std::vector<std::uint8_t> cells_;
};

}  // namespace laneplan::detail
