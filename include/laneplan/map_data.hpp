// MapData: everything read from the map files, as plain structs.
// io::load_map() fills and validates it; Map::build() turns it into geometry.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "laneplan/grid_frame.hpp"
#include "laneplan/map_options.hpp"
#include "laneplan/types.hpp"

namespace laneplan {

/// A closed ring without the repeated closing vertex.
using Ring = std::vector<Point2>;

/// A polygon with optional holes. Orientation as read; Map::build normalises.
struct PolygonData {
  Ring outer;
  std::vector<Ring> holes;
};

/// One semantic area feature (Polygon or MultiPolygon).
struct AreaData {
  AreaKind kind = AreaKind::kPassage;
  std::string id;                     ///< properties.id as text; empty when absent
  long feature_index = -1;            ///< index in the GeoJSON features array
  std::vector<PolygonData> polygons;  ///< one for Polygon, several for MultiPolygon
};

/// One lane feature: a directed polyline (N vertices make N-1 two-node lanes).
struct LaneData {
  std::string id;  ///< properties.id as text; empty when absent
  long feature_index = -1;
  std::vector<Point2> points;         ///< direction of travel = vertex order
  bool closed = false;                ///< properties.closed
  std::optional<double> speed_limit;  ///< properties.speed_limit, m/s
  /// properties.from / properties.to: node ids (integers as JSON wrote them);
  /// empty when absent. A lane whose `to` is another's `from` leads into it
  /// (MapOptions::connect kNodes or kBoth).
  std::string from;
  std::string to;
  /// properties.cost: travel cost of the whole feature, > 0 and finite, spread
  /// over its pieces by length. Absent: the feature's length.
  std::optional<double> cost;
  /// Every other property of the feature as (key, value as JSON text), sorted by
  /// key: read, kept and written back, never used for planning (an imported Nav2
  /// edge's metadata and operations, a lanelet's id).
  std::vector<std::pair<std::string, std::string>> extra;
};

/// An occupancy grid as ROS map_server produces it: one value per cell,
/// 0..100 (occupancy probability in percent) or -1 (unknown).
/// Cells as GridFrame numbers them: row 0 is the bottom row (the image's last line).
struct OccupancyData {
  std::string file;                ///< the map_server YAML it came from (for messages)
  std::string image_file;          ///< the image it names
  GridFrame frame;                 ///< size, resolution and origin (the YAML's, x and y)
  std::vector<std::int8_t> cells;  ///< row-major, bottom row first, size frame.cell_count()

  std::int8_t at(int col, int row) const { return cells[frame.index(col, row)]; }
};

/// The whole map as read from disk.
struct MapData {
  std::string name;             ///< manifest `name`
  std::string manifest_file;    ///< path of the manifest YAML ("" when built in code)
  std::string semantic_file;    ///< path of the GeoJSON
  MapOptions parameters;        ///< manifest `parameters`, defaults filled in
  std::vector<AreaData> areas;  ///< passages, intersections, parking, obstacles
  std::vector<LaneData> lanes;
  std::optional<OccupancyData> occupancy;
};

}  // namespace laneplan
