// Occupancy maps in the ROS map_server format: a YAML file (image, resolution,
// origin, negate, thresholds, mode) and its image (pgm.cpp), interpreted exactly as
// nav2_map_server's loadMapFromFile does.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>

#include "io/limits.hpp"
#include "io/parts.hpp"
#include "laneplan/error.hpp"

namespace laneplan::io {

namespace {

// Origins farther out than this are not a map's (the semantic map's limit too).

// --- map_server YAML ----------------------------------------------------------------

[[noreturn]] void yaml_fail(const std::string& file, const YAML::Node& node,
                            const std::string& message) {
  const YAML::Mark mark = node.Mark();
  const std::string where = mark.line < 0 ? "" : "line " + std::to_string(mark.line + 1) + ": ";
  throw MapError(file, -1, "", where + message);
}

std::string scalar_text(const YAML::Node& node) {
  if (node.IsScalar()) return "\"" + node.Scalar() + "\"";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

double yaml_number(const YAML::Node& node, const std::string& key, const std::string& file) {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
    yaml_fail(file, node, key + " must be a finite number, got " + scalar_text(node));
  }
  return value;
}

void read_origin(const YAML::Node& node, OccupancyYaml& out, const std::string& file) {
  if (!node.IsSequence() || node.size() != 3) {
    yaml_fail(file, node, "origin must be a list [x, y, yaw], got " + scalar_text(node));
  }
  out.origin_x = yaml_number(node[0], "origin x", file);
  out.origin_y = yaml_number(node[1], "origin y", file);
  out.origin_yaw = yaml_number(node[2], "origin yaw", file);
  if (std::abs(out.origin_x) > limits::kMaxCoordinate ||
      std::abs(out.origin_y) > limits::kMaxCoordinate) {
    yaml_fail(file, node,
              "origin [" + node[0].Scalar() + ", " + node[1].Scalar() + "] is absurd (|c| > " +
                  std::string(limits::kMaxCoordinateText) + " m)");
  }
  // A rotated grid would need every consumer to rotate cells; no map we know uses it.
  if (out.origin_yaw != 0.0) {
    yaml_fail(file, node[2], "origin yaw " + node[2].Scalar() + " is not supported, only 0");
  }
}

bool read_negate(const YAML::Node& node, const std::string& file) {
  // map_server reads negate as an int first and as a bool second.
  int number = 0;
  bool flag = false;
  if (node.IsScalar() && YAML::convert<int>::decode(node, number) && (number == 0 || number == 1)) {
    return number == 1;
  }
  if (node.IsScalar() && YAML::convert<bool>::decode(node, flag)) return flag;
  yaml_fail(file, node, "negate must be 0, 1, true or false, got " + scalar_text(node));
}

OccupancyYaml::Mode read_mode(const YAML::Node& node, const std::string& file) {
  const std::string mode = node.IsScalar() ? node.Scalar() : "";
  if (mode == "trinary") return OccupancyYaml::Mode::kTrinary;
  if (mode == "scale") return OccupancyYaml::Mode::kScale;
  if (mode == "raw") return OccupancyYaml::Mode::kRaw;
  yaml_fail(file, node, "mode must be trinary, scale or raw, got " + scalar_text(node));
}

// Shared by the YAML parser and occupancy_from_image, which may get a struct built
// in code: scale mode divides by (occupied_thresh - free_thresh).
void check_values(const OccupancyYaml& yaml, const std::string& file) {
  const auto fail = [&](const std::string& message) { throw MapError(file, -1, "", message); };
  if (!(yaml.resolution > 0.0) || !std::isfinite(yaml.resolution)) {
    fail("resolution " + number_text(yaml.resolution) + " must be a positive number (m/cell)");
  }
  for (const auto& [key, value] :
       {std::pair{"occupied_thresh", yaml.occupied_thresh}, {"free_thresh", yaml.free_thresh}}) {
    if (!(value >= 0.0 && value <= 1.0)) {
      fail(std::string(key) + " " + number_text(value) + " is out of range [0, 1]");
    }
  }
  if (!(yaml.free_thresh < yaml.occupied_thresh)) {
    fail("free_thresh " + number_text(yaml.free_thresh) + " must be smaller than occupied_thresh " +
         number_text(yaml.occupied_thresh));
  }
  if (!(std::abs(yaml.origin_x) <= limits::kMaxCoordinate &&
        std::abs(yaml.origin_y) <= limits::kMaxCoordinate)) {
    fail("origin [" + number_text(yaml.origin_x) + ", " + number_text(yaml.origin_y) +
         "] is absurd (|c| > " + std::string(limits::kMaxCoordinateText) + " m)");
  }
  if (yaml.origin_yaw != 0.0) {
    fail("origin yaw " + number_text(yaml.origin_yaw) + " is not supported, only 0");
  }
}

void read_yaml_fields(const YAML::Node& root, OccupancyYaml& out, const std::string& file) {
  if (!root.IsMap()) {
    yaml_fail(file, root, "a map_server YAML must be a mapping (image, resolution, origin, ...)");
  }
  const auto required = [&](const char* key) {
    const YAML::Node node = root[key];
    if (!node.IsDefined()) throw MapError(file, -1, "", std::string("missing required key ") + key);
    return node;
  };
  const YAML::Node image = required("image");
  if (!image.IsScalar() || image.Scalar().empty()) {
    yaml_fail(file, image, "image must name the image file, got " + scalar_text(image));
  }
  out.image = image.Scalar();
  const YAML::Node resolution = required("resolution");
  out.resolution = yaml_number(resolution, "resolution", file);
  if (out.resolution <= 0.0) {
    yaml_fail(file, resolution, "resolution " + resolution.Scalar() + " must be positive (m/cell)");
  }
  read_origin(required("origin"), out, file);
  if (const YAML::Node n = root["negate"]) out.negate = read_negate(n, file);
  if (const YAML::Node n = root["occupied_thresh"]) {
    out.occupied_thresh = yaml_number(n, "occupied_thresh", file);
  }
  if (const YAML::Node n = root["free_thresh"]) {
    out.free_thresh = yaml_number(n, "free_thresh", file);
  }
  if (const YAML::Node n = root["mode"]) out.mode = read_mode(n, file);
  check_values(out, file);
}

// --- interpretation ------------------------------------------------------------------

// One pixel value as map_server reads it (nav2_map_server map_io.cpp).
std::int8_t interpret(int value, int maxval, const OccupancyYaml& yaml) {
  const double shade = static_cast<double>(value) / maxval;  // 0 black .. 1 white
  const double occ = yaml.negate ? shade : 1.0 - shade;
  switch (yaml.mode) {
    case OccupancyYaml::Mode::kTrinary:
      if (yaml.occupied_thresh < occ) return 100;
      if (occ < yaml.free_thresh) return 0;
      return -1;
    case OccupancyYaml::Mode::kScale:
      if (yaml.occupied_thresh < occ) return 100;
      if (occ < yaml.free_thresh) return 0;
      return static_cast<std::int8_t>(
          std::rint((occ - yaml.free_thresh) / (yaml.occupied_thresh - yaml.free_thresh) * 100.0));
    case OccupancyYaml::Mode::kRaw: {
      // Raw ignores negate: the grey value (on a 0..255 scale) is the cell value.
      const double percent = std::round(shade * 255.0);
      return percent >= 0.0 && percent <= 100.0 ? static_cast<std::int8_t>(percent) : -1;
    }
  }
  return -1;
}

}  // namespace

OccupancyYaml parse_occupancy_yaml(std::string_view text, const std::string& file) {
  OccupancyYaml out;
  try {
    read_yaml_fields(YAML::Load(std::string(text)), out, file);
  } catch (const YAML::Exception& e) {
    throw MapError(file, -1, "",
                   "YAML syntax error at line " + std::to_string(e.mark.line + 1) + ", column " +
                       std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  return out;
}

OccupancyData occupancy_from_image(const PgmImage& image, const OccupancyYaml& yaml,
                                   const std::string& yaml_file) {
  check_values(yaml, yaml_file);
  // An image built in code gets the limit parse_pgm gives a file's header.
  if (image.width > 0 && image.height > 0 &&
      static_cast<std::uint64_t>(image.width) * static_cast<std::uint64_t>(image.height) >
          limits::kMaxRasterCells) {
    throw MapError(yaml_file, -1, "",
                   "image " + yaml.image + " of " + std::to_string(image.width) + " x " +
                       std::to_string(image.height) + " = " +
                       std::to_string(static_cast<std::uint64_t>(image.width) * image.height) +
                       " cells is above the limit of " +
                       limits::power_text(limits::kMaxRasterCells) + " cells");
  }
  const std::size_t cells = static_cast<std::size_t>(image.width) * image.height;
  if (image.width <= 0 || image.height <= 0 || image.maxval < 1 || image.maxval > 255 ||
      image.pixels.size() != cells) {
    throw MapError(yaml_file, -1, "",
                   "image " + yaml.image + " is not a valid 8-bit image (size " +
                       std::to_string(image.width) + " x " + std::to_string(image.height) +
                       ", maxval " + std::to_string(image.maxval) + ")");
  }
  // Every pixel with the same value maps to the same cell value.
  std::int8_t table[256];
  for (int v = 0; v < 256; ++v) table[v] = interpret(v, image.maxval, yaml);

  OccupancyData out;
  out.file = yaml_file;
  out.image_file = yaml.image;
  out.frame = {image.width, image.height, yaml.resolution, {yaml.origin_x, yaml.origin_y}};
  out.cells.resize(cells);
  const auto w = static_cast<std::size_t>(image.width);
  for (std::size_t row = 0; row < static_cast<std::size_t>(image.height); ++row) {
    // Image line 0 is the top of the map; grid row 0 is the bottom.
    const std::uint8_t* src = image.pixels.data() + (image.height - 1 - row) * w;
    std::int8_t* dst = out.cells.data() + row * w;
    for (std::size_t col = 0; col < w; ++col) dst[col] = table[src[col]];
  }
  return out;
}

OccupancyData load_occupancy(const std::string& yaml_path) {
  const OccupancyYaml yaml = parse_occupancy_yaml(
      read_file(yaml_path, limits::kMaxYamlBytes, "map_server YAML"), yaml_path);
  // Like map_server: a relative image path is relative to the YAML's folder.
  const std::string image_path =
      (std::filesystem::path(yaml_path).parent_path() / yaml.image).string();
  const PgmImage image =
      parse_pgm(read_file(image_path, limits::kMaxFileBytes, "occupancy image"), image_path);
  OccupancyData out = occupancy_from_image(image, yaml, yaml_path);
  out.image_file = image_path;
  return out;
}

}  // namespace laneplan::io
