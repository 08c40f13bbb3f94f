// Map: the immutable, queryable map built once from MapData.
// Semantic areas (polygons + spatial index), the road network (lanes,
// connections, reverse lanes, lane graph, AABB tree) and the static layer.
// All queries are const and safe to call from many threads at once.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "laneplan/grid_frame.hpp"
#include "laneplan/map_data.hpp"
#include "laneplan/map_options.hpp"
#include "laneplan/potential_map.hpp"
#include "laneplan/types.hpp"

namespace laneplan {

namespace detail {
struct MapAccess;
}

/// One two-node lane (a piece of a lane polyline).
struct Lane {
  LaneIndex index = kNoLane;
  std::size_t source = 0;  ///< index into MapData::lanes
  int piece = 0;           ///< which piece of the polyline (0-based)
  Point2 start;
  Point2 end;
  double length = 0.0;   ///< metres
  double cost = 0.0;     ///< travel cost: its feature's cost shared by length (default: length)
  double heading = 0.0;  ///< radians, direction start -> end
  bool closed = false;   ///< properties.closed of its feature
  bool blocked = false;  ///< crosses a lethal cell of the static layer
  std::string name;      ///< "<feature id or #index>:<piece>", for output

  /// Closed or blocked lanes are not travelled.
  bool usable() const { return !closed && !blocked; }
};

/// A semantic area as the map holds it.
struct AreaRef {
  std::size_t index = 0;  ///< index into MapData::areas
  AreaKind kind = AreaKind::kPassage;
};

/// Result of a closest-lane query.
struct LaneDistance {
  LaneIndex lane = kNoLane;
  double distance = 0.0;  ///< metres, exact to the segment
  Point2 foot;            ///< closest point on the segment
  double t = 0.0;         ///< foot = start + t (end - start), t in [0, 1]
};

/// Static layer cell values.
enum class StaticCell : std::uint8_t {
  kFree = 0,
  kInflated = 1,  ///< within robot_radius of an obstacle
  kObstacle = 2,  ///< occupied, unknown, semantic obstacle, or outside all areas
};

/// "free", "inflated", "obstacle".
const char* to_string(StaticCell cell);

/// A read-only view of the static layer: its frame and the value of every cell.
/// Cheap to copy (it holds no cells), valid while the Map it came from lives.
class GridView {
 public:
  GridView() = default;  ///< a view of no cells

  const GridFrame& frame() const { return frame_; }
  /// Cell (col, row), which must be in bounds (frame().in_bounds(col, row)).
  StaticCell at(int col, int row) const {
    const std::size_t t = static_cast<std::size_t>(row >> tile_shift_) * tiles_per_row_ +
                          static_cast<std::size_t>(col >> tile_shift_);
    const int mask = (1 << tile_shift_) - 1;
    const std::uint8_t* cells = tiles_[t];
    return static_cast<StaticCell>(
        cells ? cells[(static_cast<std::size_t>(row & mask) << tile_shift_) |
                      static_cast<std::size_t>(col & mask)]
              : fills_[t]);
  }

 private:
  friend class Map;  // Map::static_layer() points the view at its tiles
  // The layer's storage, which may change: square tiles of 2^tile_shift_ cells
  // a side (row-major, bottom row first), each either uniform (its value in
  // fills_) or dense (its cells, row-major within the tile, in tiles_).
  GridFrame frame_;
  int tile_shift_ = 6;
  std::size_t tiles_per_row_ = 0;
  const std::uint8_t* const* tiles_ = nullptr;  ///< per tile: its cells, or null when uniform
  const std::uint8_t* fills_ = nullptr;         ///< per tile: its value when uniform
};

/// Counts and timings of a built map (laneplan info).
struct MapStats {
  std::size_t passages = 0, intersections = 0, parkings = 0, obstacles = 0;
  std::size_t lane_features = 0;
  std::size_t lanes = 0;          ///< two-node lanes
  std::size_t connections = 0;    ///< successor links (Eq. 2 or nodes + consecutive pieces)
  std::size_t reverse_pairs = 0;  ///< unordered pairs of reverse lanes
  std::size_t closed_lanes = 0;
  std::size_t blocked_lanes = 0;
  double build_ms = 0.0;
  std::size_t potential_maps = 0;      ///< one per intersection
  double potential_build_ms = 0.0;     ///< part of build_ms
  std::size_t potential_cells = 0;     ///< summed over the potential maps
  std::size_t boundary_crossings = 0;  ///< lane entries + exits, all intersections
  Bounds2 bounds;                      ///< of areas, lanes and the static layer
  int grid_width = 0, grid_height = 0;
  double grid_resolution = 0.0;
};

class Map {
 public:
  /// Builds with data.parameters. Throws MapError for geometry that cannot be used
  /// (a polygon that is not simple, a lane with fewer than 2 distinct vertices, ...).
  /// A map with a coordinate beyond 1e5 m (UTM, EPSG:3857) is built relative to
  /// its centre, so that it plans as it would near the origin; every accessor
  /// takes and gives the map's own coordinates (docs/design.md §3.15).
  static std::shared_ptr<const Map> build(MapData data);
  /// Builds with the given options instead of data.parameters.
  static std::shared_ptr<const Map> build(MapData data, const MapOptions& options);

  ~Map();
  Map(const Map&) = delete;
  Map& operator=(const Map&) = delete;

  const MapData& data() const;
  const MapOptions& options() const;
  const MapStats& stats() const;
  Bounds2 bounds() const;

  // --- semantic areas -------------------------------------------------------
  /// The passable area (passage, intersection, parking) containing p, boundary
  /// included. Where areas overlap or touch, intersection wins over parking over
  /// passage, then the lower index. Uses a spatial index.
  std::optional<AreaRef> locate(Point2 p) const;
  /// Every passable area containing p (boundary included), in index order.
  std::vector<AreaRef> locate_all(Point2 p) const;
  /// True when p is inside (or on) a semantic obstacle polygon.
  bool in_semantic_obstacle(Point2 p) const;

  // --- road network ---------------------------------------------------------
  std::size_t lane_count() const;
  const Lane& lane(LaneIndex i) const;
  const std::vector<Lane>& lanes() const;
  /// The two-node lanes of the lane feature with this id (properties.id, or
  /// "#<index>" for a feature without one), in piece order; empty when no lane
  /// feature has it.
  std::vector<LaneIndex> lanes_of(const std::string& feature_id) const;
  const std::vector<LaneIndex>& successors(LaneIndex i) const;
  const std::vector<LaneIndex>& predecessors(LaneIndex i) const;
  const std::vector<LaneIndex>& reverse_lanes(LaneIndex i) const;
  /// Every lane within tie_tolerance of the minimal distance to p (all lanes, usable
  /// or not), sorted by lane index. Empty when the map has no lane.
  std::vector<LaneDistance> closest_lanes(Point2 p, double tie_tolerance = 1e-5) const;
  /// The k nearest lanes to p (ties at the k-th kept), sorted by distance then index.
  std::vector<LaneDistance> nearest_lanes(Point2 p, std::size_t k) const;
  /// Every lane whose segment comes within radius of p (all lanes, usable or not),
  /// sorted by lane index.
  std::vector<LaneDistance> lanes_within(Point2 p, double radius) const;
  /// Distance from p to the nearest lane; +inf when there is none.
  double distance_to_network(Point2 p) const;

  // --- static layer ---------------------------------------------------------
  GridView static_layer() const;
  /// True when p lies on the static layer grid.
  bool in_map(Point2 p) const;
  /// Cell value at p; StaticCell::kObstacle outside the grid. A cell inflated
  /// only because its square comes within robot_radius of an obstacle polygon
  /// reads kFree at a point that keeps robot_radius from every polygon by exact
  /// distance (docs/design.md §3.15, "Clearance").
  StaticCell static_cell(Point2 p) const;
  /// True when no point of segment ab lies in a lethal (inflated or obstacle)
  /// cell, the cells inflated only for a polygon judged by ab's exact distance
  /// to the polygons as in static_cell().
  bool segment_free(Point2 a, Point2 b) const;

  // --- potential maps (one per intersection) ---------------------------------
  /// In the order of the intersections in MapData::areas.
  const std::vector<PotentialMap>& potential_maps() const;
  /// The potential map of the intersection with this id, or nullptr.
  const PotentialMap* potential_map(const std::string& intersection_id) const;

 private:
  struct Impl;  // src/map/map_impl.hpp
  friend struct detail::MapAccess;
  explicit Map(std::unique_ptr<Impl> impl);
  /// Builds data as it is; `offset` is where its frame lies in the caller's.
  static std::shared_ptr<const Map> build_in_frame(MapData data, const MapOptions& options,
                                                   Point2 offset);
  std::unique_ptr<Impl> impl_;
};

}  // namespace laneplan
