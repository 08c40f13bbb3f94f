// Loading a whole map: manifest -> semantic file -> occupancy, each path relative
// to the manifest's folder, every problem collected before anything is refused.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>

#include "io/geometry_check.hpp"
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
    text = read_file(path);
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

}  // namespace

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw MapError(path, -1, "", "cannot read file: it is a directory");
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    throw MapError(
        path, -1, "",
        std::string("cannot read file: ") + (error != 0 ? std::strerror(error) : "cannot open it"));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw MapError(path, -1, "", "cannot read file: read error");
  return text.str();
}

Diagnostics read_map(const std::string& manifest_path, MapData& out) {
  Diagnostics diagnostics;
  out.manifest_file = manifest_path;
  std::string text;
  try {
    text = read_file(manifest_path);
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
  }
  return diagnostics;
}

MapData load_map(const std::string& manifest_path) {
  MapData data;
  throw_first_error(read_map(manifest_path, data));
  return data;
}

}  // namespace laneplan::io
