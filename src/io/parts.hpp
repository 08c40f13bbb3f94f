// The parts of the map reader: each file format's parser on its own, for the
// loader (load.cpp), the tests and the fuzz targets. Not installed.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "io/limits.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map_data.hpp"

namespace laneplan::io {

/// What the manifest names.
struct Manifest {
  int version = 1;
  std::string name;
  std::string semantic;   ///< path as written in the file
  std::string occupancy;  ///< path as written; empty when absent
  MapOptions parameters;
};

/// A number as messages write it (ostream's default format: "0.05", "1e+07").
std::string number_text(double value);

/// Parses manifest YAML text. `file` is used in messages only.
Manifest parse_manifest(std::string_view text, const std::string& file, Diagnostics& diagnostics);

/// Sets the map parameter `key` from its text as a manifest would read it (a
/// number in range, or the word of `connect`). Returns "" or the error message.
std::string set_map_parameter(MapOptions& options, const std::string& key,
                              const std::string& value);

/// Parses JSON text into out. Returns "" or "invalid JSON: at line L, column C: ...".
std::string parse_json(std::string_view text, nlohmann::json& out);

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

/// Reads a whole file of at most max_bytes (io/limits.hpp), refused by its size on
/// disk before it is read. Throws MapError naming the file when it cannot be read
/// or is too large; `what` names the file in that message ("manifest").
std::string read_file(const std::string& path, std::uint64_t max_bytes = limits::kMaxFileBytes,
                      const char* what = "file");

}  // namespace laneplan::io
