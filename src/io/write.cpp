// Writing map format v1: the manifest, the semantic GeoJSON and a map_server
// occupancy pair (YAML + P5 PGM).
//
// Numbers are written by nlohmann_json's dump() (Grisu2): text that always reads
// back to the same double and is almost always the shortest such text. So any
// MapData round-trips bit for bit (a fixed 6-decimal form would not), and the
// generator's millimetre coordinates stay short ("8.3", not
// "8.3000000000000007" as %.17g would print).
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "io/limits.hpp"
#include "io/parts.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"

namespace laneplan::io {
namespace {

using OrderedJson = nlohmann::ordered_json;  // keeps "type", "properties", "geometry" order

/// The thresholds written with every occupancy YAML. free_thresh is ROS 1
/// map_saver's 0.196, not Nav2's 0.25: unknown cells are grey 205, which map_server
/// reads as occupancy (255 - 205) / 255 = 0.19608, and only a free threshold below
/// that keeps them unknown (with 0.25 they come back free; slam_toolbox#587).
constexpr double kOccupiedThresh = 0.65;
constexpr double kFreeThresh = 0.196;
constexpr unsigned char kFreeGrey = 254, kOccupiedGrey = 0, kUnknownGrey = 205;

[[noreturn]] void fail_feature(long index, const std::string& id, const std::string& what) {
  throw Error("semantic_to_geojson: " + describe_feature(index, id) + ": " + what);
}

OrderedJson point_json(const Point2& p, long index, const std::string& id) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) fail_feature(index, id, "non-finite coordinate");
  return OrderedJson::array({p.x, p.y});
}

/// GeoJSON rings are closed: the first vertex is repeated at the end.
OrderedJson ring_json(const Ring& ring, long index, const std::string& id) {
  if (ring.size() < 3) fail_feature(index, id, "a ring needs at least 3 vertices");
  OrderedJson out = OrderedJson::array();
  for (const Point2& p : ring) out.push_back(point_json(p, index, id));
  if (ring.front() != ring.back()) out.push_back(point_json(ring.front(), index, id));
  return out;
}

OrderedJson polygon_json(const PolygonData& polygon, long index, const std::string& id) {
  OrderedJson rings = OrderedJson::array({ring_json(polygon.outer, index, id)});
  for (const Ring& hole : polygon.holes) rings.push_back(ring_json(hole, index, id));
  return rings;
}

OrderedJson area_feature(const AreaData& area, long index) {
  if (area.polygons.empty()) fail_feature(index, area.id, "area without a polygon");
  OrderedJson geometry;
  if (area.polygons.size() == 1) {
    geometry["type"] = "Polygon";
    geometry["coordinates"] = polygon_json(area.polygons[0], index, area.id);
  } else {
    geometry["type"] = "MultiPolygon";
    geometry["coordinates"] = OrderedJson::array();
    for (const PolygonData& p : area.polygons) {
      geometry["coordinates"].push_back(polygon_json(p, index, area.id));
    }
  }
  OrderedJson feature;
  feature["type"] = "Feature";
  feature["properties"]["kind"] = to_string(area.kind);
  if (!area.id.empty()) feature["properties"]["id"] = area.id;
  feature["geometry"] = std::move(geometry);
  return feature;
}

OrderedJson lane_feature(const LaneData& lane, long index) {
  if (lane.points.size() < 2) fail_feature(index, lane.id, "a lane needs at least 2 vertices");
  OrderedJson feature;
  feature["type"] = "Feature";
  feature["properties"]["kind"] = "lane";
  if (!lane.id.empty()) feature["properties"]["id"] = lane.id;
  if (lane.closed) feature["properties"]["closed"] = true;
  if (lane.speed_limit) {
    if (!std::isfinite(*lane.speed_limit)) fail_feature(index, lane.id, "non-finite speed_limit");
    feature["properties"]["speed_limit"] = *lane.speed_limit;
  }
  if (!lane.from.empty()) feature["properties"]["from"] = lane.from;
  if (!lane.to.empty()) feature["properties"]["to"] = lane.to;
  if (lane.cost) {
    if (!std::isfinite(*lane.cost)) fail_feature(index, lane.id, "non-finite cost");
    feature["properties"]["cost"] = *lane.cost;
  }
  for (const auto& [key, text] : lane.extra) {
    OrderedJson value = OrderedJson::parse(text, nullptr, false);
    if (value.is_discarded()) fail_feature(index, lane.id, "property " + key + " is not JSON");
    feature["properties"][key] = std::move(value);
  }
  feature["geometry"]["type"] = "LineString";
  feature["geometry"]["coordinates"] = OrderedJson::array();
  for (const Point2& p : lane.points) {
    feature["geometry"]["coordinates"].push_back(point_json(p, index, lane.id));
  }
  return feature;
}

/// A YAML scalar: plain when it cannot be misread (as a number, bool, null or
/// syntax), else a JSON string, which is a valid YAML double-quoted scalar.
std::string yaml_scalar(const std::string& text) {
  static const char* const kReserved[] = {"true", "false", "yes", "no", "on", "off", "null", "~"};
  bool plain = !text.empty() && (std::isalpha(static_cast<unsigned char>(text[0])) ||
                                 text[0] == '_' || text[0] == '/');
  for (char ch : text) {
    const bool ok = std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' ||
                    ch == '.' || ch == '/';
    plain = plain && ok;
  }
  for (const char* word : kReserved) {
    std::string lower = text;
    for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    plain = plain && lower != word;
  }
  return plain ? text : OrderedJson(text).dump();
}

std::string number(double value) { return OrderedJson(value).dump(); }

void write_file(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error("cannot write " + path.string() + ": " + std::strerror(errno));
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw Error("cannot write " + path.string() + ": write failed");
}

std::string manifest_text(const MapData& data, const std::string& stem, bool with_occupancy) {
  std::ostringstream out;
  out << "# laneplan map (format 1), written by laneplan::io::write_map\n"
      << "laneplan_map: 1\n"
      << "name: " << yaml_scalar(data.name.empty() ? stem : data.name) << "\n"
      << "semantic: " << yaml_scalar(stem + ".geojson") << "\n";
  if (with_occupancy) out << "occupancy: " << yaml_scalar(stem + "_occupancy.yaml") << "\n";
  out << "parameters:\n";
  for (const MapParameterSpec& spec : map_parameter_specs()) {
    out << "  " << spec.key << ": " << number(data.parameters.*spec.field) << "  # "
        << range_text(spec) << ": " << spec.meaning << "\n";
  }
  // Written only when not the default, so maps without it read back unchanged.
  if (data.parameters.connect != MapOptions{}.connect) {
    out << "  connect: " << to_string(data.parameters.connect)
        << "  # geometry | nodes | both: which lane connections the network has\n";
  }
  return out.str();
}

void check_occupancy(const OccupancyData& occ) {
  const GridFrame& f = occ.frame;
  const bool ok = f.width > 0 && f.height > 0 &&
                  occ.cells.size() == static_cast<std::size_t>(f.width) * f.height &&
                  std::isfinite(f.resolution) && f.resolution > 0.0 && std::isfinite(f.origin.x) &&
                  std::isfinite(f.origin.y);
  if (!ok) {
    std::ostringstream out;
    out << "write_map: bad occupancy grid (" << f.width << " x " << f.height << " cells, "
        << occ.cells.size() << " values, resolution " << f.resolution << " m)";
    throw Error(out.str());
  }
}

std::string occupancy_yaml_text(const OccupancyData& occ, const std::string& image) {
  std::ostringstream out;
  out << "image: " << yaml_scalar(image) << "\n"
      << "mode: trinary\n"
      << "resolution: " << number(occ.frame.resolution) << "\n"
      << "origin: [" << number(occ.frame.origin.x) << ", " << number(occ.frame.origin.y) << ", 0]\n"
      << "negate: 0\n"
      << "occupied_thresh: " << number(kOccupiedThresh) << "\n"
      << "free_thresh: " << number(kFreeThresh) << "\n";
  return out.str();
}

/// The grey map_server (trinary, negate 0) reads back as the class of value:
/// occupancy above occupied_thresh is occupied, below free_thresh free, else unknown.
unsigned char grey(std::int8_t value, int col, int row) {
  if (value == -1) return kUnknownGrey;
  if (value < 0 || value > 100) {
    std::ostringstream out;
    out << "write_map: occupancy cell (" << col << ", " << row << ") has value "
        << static_cast<int>(value) << ", not -1 or 0..100";
    throw Error(out.str());
  }
  const double p = value / 100.0;
  if (p > kOccupiedThresh) return kOccupiedGrey;
  if (p < kFreeThresh) return kFreeGrey;
  return kUnknownGrey;
}

/// P5, maxval 255; the first image line is the grid's top row.
std::string pgm_bytes(const OccupancyData& occ) {
  std::string header =
      "P5\n" + std::to_string(occ.frame.width) + " " + std::to_string(occ.frame.height) + "\n255\n";
  std::string bytes = header;
  bytes.reserve(header.size() + occ.cells.size());
  for (int row = occ.frame.height - 1; row >= 0; --row) {
    for (int col = 0; col < occ.frame.width; ++col) {
      bytes.push_back(static_cast<char>(grey(occ.at(col, row), col, row)));
    }
  }
  return bytes;
}

bool plain_file_name(const std::string& stem) {
  return !stem.empty() && stem != "." && stem != ".." && stem.find('/') == std::string::npos &&
         stem.find('\\') == std::string::npos;
}

}  // namespace

std::string semantic_to_geojson(const MapData& data) {
  // One feature per line: readable, and a change shows up as a small diff.
  std::string out = "{\"type\":\"FeatureCollection\",\"features\":[\n";
  long index = 0;
  auto append = [&](const OrderedJson& feature) {
    if (index > 0) out += ",\n";
    out += feature.dump();
    ++index;
  };
  for (const AreaData& area : data.areas) append(area_feature(area, index));
  for (const LaneData& lane : data.lanes) append(lane_feature(lane, index));
  out += "\n]}\n";
  return out;
}

namespace {

// The map_server YAML of a copied occupancy map: every key map_server reads,
// with the image renamed.
std::string copied_yaml_text(const OccupancyYaml& yaml, const std::string& image) {
  static const char* const kModes[] = {"trinary", "scale", "raw"};
  std::ostringstream out;
  out << "image: " << yaml_scalar(image) << "\n"
      << "mode: " << kModes[static_cast<int>(yaml.mode)] << "\n"
      << "resolution: " << number(yaml.resolution) << "\n"
      << "origin: [" << number(yaml.origin_x) << ", " << number(yaml.origin_y) << ", "
      << number(yaml.origin_yaw) << "]\n"
      << "negate: " << (yaml.negate ? 1 : 0) << "\n"
      << "occupied_thresh: " << number(yaml.occupied_thresh) << "\n"
      << "free_thresh: " << number(yaml.free_thresh) << "\n";
  return out.str();
}

struct OccupancyFiles {
  std::string yaml_name, yaml_text, image_name, image_bytes;
};

OccupancyFiles occupancy_files(const MapData& data, const std::string& stem,
                               const std::string& source_yaml) {
  OccupancyFiles files;
  if (!source_yaml.empty()) {
    const OccupancyYaml yaml = parse_occupancy_yaml(
        read_file(source_yaml, limits::kMaxYamlBytes, "map_server YAML"), source_yaml);
    const std::filesystem::path image =
        std::filesystem::path(source_yaml).parent_path() / yaml.image;
    files.image_name = stem + "_occupancy" + image.extension().string();
    files.image_bytes = read_file(image.string(), limits::kMaxFileBytes, "occupancy image");
    files.yaml_text = copied_yaml_text(yaml, files.image_name);
  } else if (data.occupancy) {
    check_occupancy(*data.occupancy);
    files.image_name = stem + "_occupancy.pgm";
    files.yaml_text = occupancy_yaml_text(*data.occupancy, files.image_name);
    files.image_bytes = pgm_bytes(*data.occupancy);
  }
  if (!files.yaml_text.empty()) files.yaml_name = stem + "_occupancy.yaml";
  return files;
}

void write_all(const MapData& data, const std::string& dir, const std::string& stem,
               const std::string& source_yaml) {
  if (!plain_file_name(stem))
    throw UsageError("write_map: stem \"" + stem + "\" is not a file name");
  const std::filesystem::path folder(dir.empty() ? "." : dir);
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw Error("cannot create directory " + folder.string() + ": " + ec.message());
  // Everything is formatted (and every source read) before the first byte is
  // written, so a bad MapData leaves no files behind; the manifest goes last,
  // after the files it names.
  const std::string geojson = semantic_to_geojson(data);
  const OccupancyFiles occ = occupancy_files(data, stem, source_yaml);
  const std::string manifest = manifest_text(data, stem, !occ.yaml_name.empty());
  write_file(folder / (stem + ".geojson"), geojson);
  if (!occ.yaml_name.empty()) {
    write_file(folder / occ.image_name, occ.image_bytes);
    write_file(folder / occ.yaml_name, occ.yaml_text);
  }
  write_file(folder / (stem + ".yaml"), manifest);
}

}  // namespace

void write_map(const MapData& data, const std::string& dir, const std::string& stem) {
  write_all(data, dir, stem, "");
}

void write_map_copying_occupancy(const MapData& data, const std::string& dir,
                                 const std::string& stem, const std::string& occupancy_yaml) {
  if (occupancy_yaml.empty()) throw UsageError("write_map_copying_occupancy: no occupancy YAML");
  write_all(data, dir, stem, occupancy_yaml);
}

}  // namespace laneplan::io
