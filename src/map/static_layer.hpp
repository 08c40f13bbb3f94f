// The static layer: occupancy and semantic obstacles on one grid, inflated by
// the robot radius, stored as 64 x 64-cell tiles (core/tiled_raster.hpp) so that
// memory follows the passable area, not the bounding box. Plain grid code, no CGAL.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/geometry.hpp"
#include "core/tiled_raster.hpp"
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
  /// becomes StaticCell::kInflated, and so does every cell whose square comes
  /// within robot_radius of a semantic obstacle polygon: every point of a free
  /// cell keeps robot_radius from the polygons, by exact distance, and a point or
  /// segment in a cell marked for a polygon alone is judged by its exact distance
  /// (docs/design.md §3.15, "Clearance"). Throws MapError when the tiles would not fit in
  /// memory (io/grid_limits.hpp).
  static StaticLayer build(const MapData& data, const MapOptions& options);

  const GridFrame& frame() const { return frame_; }
  /// StaticCell values as bytes; uniform tiles hold no cells.
  const TiledRaster<std::uint8_t>& cells() const { return cells_; }
  /// The value of cell (c, r), which must be on the grid.
  StaticCell cell(int c, int r) const { return static_cast<StaticCell>(cells_.get(c, r)); }
  /// Memory the cells take.
  std::size_t bytes() const { return cells_.bytes(); }

  bool in_bounds(Point2 p) const;
  /// The cell's value at p; StaticCell::kObstacle outside the grid.
  StaticCell at(Point2 p) const;
  /// As at(p), but a cell kept clear only for an obstacle polygon (see build())
  /// reads kFree at a point that keeps robot_radius from every obstacle polygon
  /// by exact distance: what a point (a start, a goal) is judged by.
  StaticCell at_point(Point2 p) const;
  /// True when every cell the closed box meets is StaticCell::kFree.
  bool box_free(const Box2& box) const;
  /// True when every cell the closed segment ab passes through is StaticCell::kFree,
  /// or kept clear only for an obstacle polygon while ab keeps robot_radius from
  /// every obstacle polygon by exact distance.
  bool segment_free(Point2 a, Point2 b) const;

 private:
  /// The cell holding p; false when p is off the grid.
  bool cell_of(Point2 p, int& c, int& r) const;
  void from_occupancy(const OccupancyData& occ);
  void inflate(double radius);
  void keep_clear_of_obstacles(const MapData& data, double radius);
  /// ab keeps the radius from every obstacle polygon (exact; core/tolerance.hpp).
  bool clear_of_obstacles(Point2 a, Point2 b) const;
  GridFrame frame_;
  TiledRaster<std::uint8_t> cells_;
  /// 1 where a cell free by centre distance was marked for a polygon's edge.
  TiledRaster<std::uint8_t> near_polygon_;
  struct Obstacles;
  std::shared_ptr<const Obstacles> obstacles_;  ///< the polygons' edges and their buckets
};

}  // namespace laneplan::detail
