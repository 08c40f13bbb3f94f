// Reading and writing map format v1 (DESIGN.md §2).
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

// --- parts (for tests and fuzzers) -------------------------------------------------

/// What the manifest names.
struct Manifest {
  int version = 1;
  std::string name;
  std::string semantic;   ///< path as written in the file
  std::string occupancy;  ///< path as written; empty when absent
  MapOptions parameters;
};

/// Parses manifest YAML text. `file` is used in messages only.
Manifest parse_manifest(std::string_view text, const std::string& file, Diagnostics& diagnostics);

/// Parses semantic GeoJSON text into out.areas and out.lanes.
void parse_semantic(std::string_view text, const std::string& file, MapData& out,
                    Diagnostics& diagnostics);

/// A decoded PGM image: 8-bit grey values, top row first.
struct PgmImage {
  int width = 0;
  int height = 0;
  int maxval = 255;
  std::vector<std::uint8_t> pixels;  ///< width*height values in [0, maxval]
};

/// Decodes P5 (binary) and P2 (ASCII) PGM with maxval <= 255. Throws MapError.
PgmImage parse_pgm(std::string_view bytes, const std::string& file);

/// The map_server YAML of an occupancy map.
struct OccupancyYaml {
  std::string image;
  double resolution = 0.0;
  double origin_x = 0.0, origin_y = 0.0, origin_yaw = 0.0;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  enum class Mode { kTrinary, kScale, kRaw } mode = Mode::kTrinary;
};

/// Parses a map_server YAML. Throws MapError (yaw != 0 is refused).
OccupancyYaml parse_occupancy_yaml(std::string_view text, const std::string& file);

/// Interprets an image exactly as ROS map_server does (mode, negate, thresholds;
/// the image's top row becomes the grid's top row).
OccupancyData occupancy_from_image(const PgmImage& image, const OccupancyYaml& yaml,
                                   const std::string& yaml_file);

/// Reads a map_server YAML and its image. Throws MapError.
OccupancyData load_occupancy(const std::string& yaml_path);

// --- writing -----------------------------------------------------------------------

/// Writes `<dir>/<stem>.yaml` (manifest), `<stem>.geojson` and, when data has an
/// occupancy grid, `<stem>_occupancy.yaml` + `<stem>_occupancy.pgm` (P5, trinary:
/// 0 -> 254, 100 -> 0, -1 -> 205). Throws Error when a file cannot be written.
void write_map(const MapData& data, const std::string& dir, const std::string& stem);

/// The semantic GeoJSON text of data (areas then lanes, ids kept).
std::string semantic_to_geojson(const MapData& data);

/// Reads a whole file. Throws MapError naming the file when it cannot be read.
std::string read_file(const std::string& path);

}  // namespace laneplan::io
