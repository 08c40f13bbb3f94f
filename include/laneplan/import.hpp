// Maps from other tools, in and out (docs/import.md): Nav2 route graphs
// (GeoJSON, as nav2_route reads them) and Lanelet2 maps (OSM XML) become map
// format v1; a map's lane network becomes a Nav2 route graph.
// Importers collect every problem as a Diagnostic naming the file, the feature
// (index or OSM element id) and what is wrong; with any error, `out` is left empty.
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "laneplan/io.hpp"
#include "laneplan/map_data.hpp"

namespace laneplan {
class Map;
}

namespace laneplan::import {

/// `KEY=VALUE` map parameters to write into the imported manifest, each checked
/// against its range (map_options.hpp) like a manifest's `parameters:`.
using ParameterList = std::vector<std::pair<std::string, std::string>>;

// --- Nav2 route graphs -------------------------------------------------------------

struct Nav2Options {
  /// Width of the passage corridor around every edge. Unit: metres. Range: (0, 100].
  /// DEFAULT: 2
  double corridor_width = 2.0;
  /// Radius of the intersection area at every junction node (3 or more distinct
  /// neighbours). Unit: metres. Range: [0, 100]; 0 means corridor_width.
  /// DEFAULT: 0 (= corridor_width)
  double junction_radius = 0.0;
  /// A ROS map_server YAML whose free cells are the free space; empty: none.
  /// DEFAULT: ""
  std::string occupancy;
  /// Map parameters for the manifest. DEFAULT: none
  ParameterList parameters;
};

/// Reads a Nav2 route-graph GeoJSON file into map format v1 (connect: nodes).
io::Diagnostics import_nav2(const std::string& graph_file, const Nav2Options& options,
                            MapData& out);

/// Same, from the file's text (`file` names it in messages).
io::Diagnostics import_nav2_text(std::string_view text, const std::string& file,
                                 const Nav2Options& options, MapData& out);

/// The lane network of map as a Nav2 route graph (GeoJSON text): one node per
/// distinct lane end (ends within 1e-6 m are one node), one edge per two-node lane
/// that is not closed, `cost` where it differs from the length, ids stable for a
/// given map.
std::string export_nav2(const Map& map);

// --- Lanelet2 OSM maps -------------------------------------------------------------

/// How latitude and longitude become map metres.
enum class Projector {
  kLocalCartesian,  ///< GeographicLib::LocalCartesian at the origin (east, north)
  kUtm,             ///< UTM of the origin's zone, minus the origin's UTM position
};

/// "local_cartesian", "utm".
const char* to_string(Projector projector);

struct Lanelet2Options {
  /// The map origin, degrees: latitude in [-90, 90], longitude in [-180, 180].
  /// Required (no default map origin exists); NaN means not given.
  double origin_lat = std::numeric_limits<double>::quiet_NaN();
  double origin_lon = std::numeric_limits<double>::quiet_NaN();
  /// DEFAULT: kLocalCartesian
  Projector projector = Projector::kLocalCartesian;
  /// Road user whose lanelets become lanes (Lanelet2's German traffic rules).
  /// Range: "vehicle". DEFAULT: "vehicle"
  std::string participant = "vehicle";
  /// Map parameters for the manifest. DEFAULT: none
  ParameterList parameters;
};

/// Reads a Lanelet2 OSM XML file into map format v1 (connect: nodes).
io::Diagnostics import_lanelet2(const std::string& osm_file, const Lanelet2Options& options,
                                MapData& out);

/// Same, from the file's text.
io::Diagnostics import_lanelet2_text(std::string_view text, const std::string& file,
                                     const Lanelet2Options& options, MapData& out);

}  // namespace laneplan::import
