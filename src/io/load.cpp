// Loading a whole map: manifest -> semantic file -> occupancy, each path relative
// to the manifest's folder, every problem collected before anything is refused.
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>

#include "io/geometry_check.hpp"
#include "io/grid_limits.hpp"
#include "io/limits.hpp"
#include "io/parts.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"

namespace laneplan::io {

namespace {

void add_error(Diagnostics& diagnostics, const MapError& e) {
  diagnostics.push_back(
      {Severity::kError, e.file(), e.feature_index(), e.feature_id(), e.message()});
}

// A path written in the manifest, relative to the manifest's folder unless absolute.
std::string resolve(const std::string& manifest_path, const std::string& written) {
  return (std::filesystem::path(manifest_path).parent_path() / written).lexically_normal().string();
}

bool read_semantic(const std::string& path, MapData& out, Diagnostics& diagnostics) {
  std::string text;
  try {
    text = read_file(path, limits::kMaxDocumentBytes, "semantic GeoJSON file");
  } catch (const MapError& e) {
    add_error(diagnostics, e);
    return false;
  }
  parse_semantic(text, path, out, diagnostics);
  return true;
}

void read_occupancy(const std::string& path, MapData& out, Diagnostics& diagnostics) {
  try {
    out.occupancy = load_occupancy(path);
  } catch (const MapError& e) {
    add_error(diagnostics, e);
  }
}

// Under connect: nodes, lanes are joined only by their from/to nodes, so a lane
// without either could never be entered or left (Map::build refuses it too).
void check_nodes(const MapData& data, Diagnostics& diagnostics) {
  if (data.parameters.connect != ConnectMode::kNodes) return;
  for (const LaneData& lane : data.lanes) {
    for (const auto& [node, key] : {std::pair{&lane.from, "from"}, std::pair{&lane.to, "to"}}) {
      if (!node->empty()) continue;
      diagnostics.push_back({Severity::kError, data.semantic_file, lane.feature_index, lane.id,
                             std::string("lane has no ") + key + " node (properties." + key +
                                 "), which connect: nodes needs"});
    }
  }
}

// The grids Map::build will allocate from the map's numbers, checked before it
// does: the static layer without an occupancy map (its tiles near passable areas,
// by the rule StaticLayer::build applies: io/grid_limits.hpp) and one potential
// map per intersection (its box plus 1 m, at grid_resolution, dense;
// src/map/potential_map.hpp), refused above limits::kMaxRasterCells.
constexpr double kPotentialMapMargin = 1.0;

std::string metres(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string cells_text(double width, double height) {
  std::ostringstream out;
  out.precision(17);
  out << width << " x " << height << " = " << width * height << " cells";
  return out.str();
}

std::string limit_text() {
  return "above the limit of " + limits::power_text(limits::kMaxRasterCells) + " cells (" +
         limits::bytes_text(limits::kMaxAllocationBytes) + " at " +
         std::to_string(limits::kBytesPerCell) + " bytes a cell)";
}

void check_grids(const MapData& data, bool has_occupancy, Diagnostics& diagnostics) {
  const double res = data.parameters.grid_resolution;
  const auto too_many = [](double w, double h) {
    return w * h > static_cast<double>(limits::kMaxRasterCells);
  };
  if (!has_occupancy) {
    const double margin = data.parameters.robot_radius + 2 * res;
    const std::string why =
        limits::static_grid_problem(limits::estimate_static_grid(data, res, margin), res);
    if (!why.empty()) diagnostics.push_back({Severity::kError, data.manifest_file, -1, "", why});
  }
  for (const AreaData& area : data.areas) {
    if (area.kind != AreaKind::kIntersection) continue;
    Bounds2 b;
    for (const PolygonData& polygon : area.polygons)
      for (const Point2& p : polygon.outer) b.extend(p);
    if (b.empty()) continue;
    // At most one cell more a side than the builder's grid, whatever its alignment.
    const double w = std::ceil((b.max_x - b.min_x + 2 * kPotentialMapMargin) / res) + 1;
    const double h = std::ceil((b.max_y - b.min_y + 2 * kPotentialMapMargin) / res) + 1;
    if (!too_many(w, h)) continue;
    diagnostics.push_back({Severity::kError, data.semantic_file, area.feature_index, area.id,
                           "intersection of " + metres(b.max_x - b.min_x) + " m x " +
                               metres(b.max_y - b.min_y) +
                               " m needs a potential map (its box plus 1 m) at grid_resolution " +
                               metres(res) + " m of " + cells_text(w, h) + ", " + limit_text() +
                               "; raise grid_resolution or split the intersection"});
  }
}

}  // namespace

std::string read_file(const std::string& path, std::uint64_t max_bytes, const char* what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw MapError(path, -1, "", "cannot read file: it is a directory");
  }
  const auto too_large = [&](std::uint64_t size, const char* how) {
    return MapError(path, -1, "",
                    std::string(what) + " of " + std::to_string(size) + " bytes" + how +
                        " is above the limit of " + limits::bytes_text(max_bytes) + " (" +
                        std::to_string(max_bytes) + " bytes)");
  };
  // The size on disk is checked before a byte is read (a pipe has none: its bytes
  // are counted as they come).
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  const bool sized = !ec;
  if (sized && size > max_bytes) throw too_large(size, " on disk");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    throw MapError(
        path, -1, "",
        std::string("cannot read file: ") + (error != 0 ? std::strerror(error) : "cannot open it"));
  }
  // A file of known size is read straight into its string; what follows (a file
  // without a size, or one that grew) in blocks, counted against the limit.
  std::string text(sized ? static_cast<std::size_t>(size) : 0, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  char buffer[1 << 16];
  while (in && (in.read(buffer, sizeof buffer) || in.gcount() > 0)) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) throw too_large(text.size(), " or more");
  }
  if (in.bad()) throw MapError(path, -1, "", "cannot read file: read error");
  return text;
}

Diagnostics read_map(const std::string& manifest_path, MapData& out) {
  Diagnostics diagnostics;
  out.manifest_file = manifest_path;
  std::string text;
  try {
    text = read_file(manifest_path, limits::kMaxYamlBytes, "manifest");
  } catch (const MapError& e) {
    add_error(diagnostics, e);
    return diagnostics;
  }
  const Manifest manifest = parse_manifest(text, manifest_path, diagnostics);
  out.name = manifest.name;
  out.parameters = manifest.parameters;
  // Without a semantic file name there is nothing more to read; with one, the
  // other files are read even after manifest errors so that one run lists all.
  if (manifest.semantic.empty()) return diagnostics;
  out.semantic_file = resolve(manifest_path, manifest.semantic);
  const bool semantic_read = read_semantic(out.semantic_file, out, diagnostics);
  if (!manifest.occupancy.empty()) {
    read_occupancy(resolve(manifest_path, manifest.occupancy), out, diagnostics);
  }
  if (semantic_read) {
    detail::check_geometry(out, diagnostics);
    check_nodes(out, diagnostics);
    check_grids(out, !manifest.occupancy.empty(), diagnostics);
  }
  return diagnostics;
}

MapData load_map(const std::string& manifest_path) {
  MapData data;
  throw_first_error(read_map(manifest_path, data));
  return data;
}

}  // namespace laneplan::io
