// A Nav2 route graph as nav2_route's GeoJSON loader reads it: Point features
// are nodes, LineString and MultiLineString features are directed edges from
// `startid` to `endid`. Plain structs, for the importer and its fuzz target.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "laneplan/io.hpp"
#include "laneplan/types.hpp"

namespace laneplan::import::detail {

struct Nav2Node {
  std::uint32_t id = 0;
  Point2 position;
  long feature_index = -1;
};

struct Nav2Edge {
  std::uint32_t id = 0;
  std::uint32_t start = 0;
  std::uint32_t end = 0;
  std::optional<double> cost;  ///< properties.cost, > 0; absent: the length
  long feature_index = -1;
  bool repeated_id = false;  ///< an earlier edge has the same id (a warning)
  /// overridable, metadata, operations and any other property (key, JSON text),
  /// kept for the lane and for export.
  std::vector<std::pair<std::string, std::string>> extra;
};

struct Nav2Graph {
  std::vector<Nav2Node> nodes;
  std::vector<Nav2Edge> edges;
};

/// Parses the GeoJSON text of a route graph. Every problem becomes a diagnostic
/// naming `file` and the feature; the graph holds the features that were sound.
/// Checks: JSON and FeatureCollection structure, the CRS (EPSG:3857 or none),
/// ids (unsigned 32-bit integers; node ids unique; a repeated edge id or an
/// id shared by a node and an edge is a warning, since nav2_route loads those), node coordinates,
/// edges naming missing nodes or starting and ending at one node, cost > 0.
Nav2Graph parse_nav2_graph(std::string_view text, const std::string& file,
                           io::Diagnostics& diagnostics);

}  // namespace laneplan::import::detail
