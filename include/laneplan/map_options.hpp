// Map build parameters: the `parameters:` block of a map manifest.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace laneplan {

/// How lanes are connected (MapOptions::connect).
enum class ConnectMode {
  kGeometry,  ///< Eq. (2): end near a successor's start, small heading change
  kNodes,     ///< a lane's `to` node equals the successor's `from` node
  kBoth,      ///< either
};

/// "geometry", "nodes", "both".
const char* to_string(ConnectMode mode);

/// The mode named by text ("geometry", "nodes", "both"), or nullopt.
std::optional<ConnectMode> parse_connect_mode(const std::string& text);

/// Parameters of Map::build. Every field has a default, a unit and a range;
/// map_parameter_specs() lists them for the loader, the docs and the CLI.
struct MapOptions {
  /// alpha_min of Eq. (2): max heading change between a lane and its successor.
  /// Unit: degrees. Range: (0, 180]. DEFAULT: 30
  double connect_angle_deg = 30.0;
  /// d_min of Eq. (2): max gap between a lane end and a successor start.
  /// Unit: metres. Range: (0, 100]. DEFAULT: 0.5
  double connect_distance = 0.5;
  /// theta_threshold of Alg. 1: min heading difference of reverse lanes.
  /// Unit: degrees. Range: [90, 180]. DEFAULT: 150
  double reverse_angle_deg = 150.0;
  /// d_threshold of Alg. 1: max lateral distance of reverse lanes.
  /// Unit: metres. Range: (0, 1000]. DEFAULT: 8
  double reverse_distance = 8.0;
  /// Obstacle inflation of the static layer. Unit: metres. Range: [0, 10]. DEFAULT: 0.35
  double robot_radius = 0.35;
  /// sigma of Eq. (4). Unit: metres. Range: (0, 100]. DEFAULT: 1
  double potential_sigma = 1.0;
  /// p0 of Eq. (4). Unit: potential (dimensionless). Range: (0, 65535]. DEFAULT: 100
  double potential_max = 100.0;
  /// Cell size of rasterised layers (static layer without occupancy file,
  /// potential maps). Unit: metres. Range: [0.005, 5]. DEFAULT: 0.05
  double grid_resolution = 0.05;
  /// w of the grid step cost inside intersections (and of the fallback grid):
  /// step length x (1 + w p/p0). 0 ignores the lanes there. Unit: dimensionless.
  /// Range: [0, 100]. DEFAULT: 1
  double potential_weight = 1.0;
  /// Which connections the road network has besides consecutive pieces of one
  /// polyline: `geometry` (Eq. 2), `nodes` (properties.from/to; every lane then
  /// needs both) or `both`. Unit: none. Range: geometry | nodes | both.
  /// DEFAULT: geometry
  ConnectMode connect = ConnectMode::kGeometry;
};

/// One documented parameter: key, unit, range and how to read/write it.
struct MapParameterSpec {
  const char* key;
  const char* unit;
  double min;
  double max;
  bool min_inclusive;
  bool max_inclusive;
  double MapOptions::*field;
  const char* meaning;
};

/// All parameters in manifest order.
const std::vector<MapParameterSpec>& map_parameter_specs();

/// "(0, 180]" style text of a spec's range.
std::string range_text(const MapParameterSpec& spec);

/// True when value lies in the spec's range (NaN never does).
bool in_range(const MapParameterSpec& spec, double value);

/// Throws UsageError naming the first field out of range, its value and its range.
void validate(const MapOptions& options);

}  // namespace laneplan
