// Reading and writing map format v1 (docs/design.md, "Map format v1").
// Loading collects every problem as a Diagnostic; load_map() refuses a map with
// any error and names the first. Nothing is half-loaded.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "laneplan/map_data.hpp"

namespace laneplan::io {

enum class Severity { kError, kWarning };

/// "error", "warning".
const char* to_string(Severity severity);

/// One problem found in a map file.
struct Diagnostic {
  Severity severity = Severity::kError;
  std::string file;
  long feature_index = -1;  ///< -1: not tied to one feature
  std::string feature_id;
  std::string message;

  /// "file:feature:error: message" (feature is "-" when none; "12" or "12(id)").
  std::string format() const;
};

using Diagnostics = std::vector<Diagnostic>;

/// True when any diagnostic is an error.
bool has_errors(const Diagnostics& diagnostics);

/// Throws MapError for the first error in diagnostics (does nothing without one).
void throw_first_error(const Diagnostics& diagnostics);

// --- whole map -----------------------------------------------------------------

/// Reads a manifest and everything it names. Throws MapError (first error).
MapData load_map(const std::string& manifest_path);

/// Reads like load_map but collects every error and warning of the files instead of
/// throwing. out is filled as far as the files allow. Network-level checks need a
/// built Map: see laneplan::validate_map (validate.hpp).
Diagnostics read_map(const std::string& manifest_path, MapData& out);

// --- writing -----------------------------------------------------------------------

/// Writes `<dir>/<stem>.yaml` (manifest), `<stem>.geojson` and, when data has an
/// occupancy grid, `<stem>_occupancy.yaml` + `<stem>_occupancy.pgm` (P5, trinary:
/// 0 -> 254, 100 -> 0, -1 -> 205). Throws Error when a file cannot be written.
void write_map(const MapData& data, const std::string& dir, const std::string& stem);

/// Like write_map, but the occupancy map is the map_server YAML `occupancy_yaml`
/// and its image, copied: `<stem>_occupancy.yaml` (every key map_server reads, the
/// image renamed) and `<stem>_occupancy.<the image's extension>` byte for byte,
/// instead of data.occupancy re-encoded. Throws MapError when they cannot be read.
void write_map_copying_occupancy(const MapData& data, const std::string& dir,
                                 const std::string& stem, const std::string& occupancy_yaml);

/// The semantic GeoJSON text of data (areas then lanes, ids kept).
std::string semantic_to_geojson(const MapData& data);

}  // namespace laneplan::io
