#include "import/import_common.hpp"

#include <filesystem>

#include "io/geometry_check.hpp"
#include "io/parts.hpp"
#include "laneplan/error.hpp"

namespace laneplan::import::detail {

void apply_parameters(const ParameterList& parameters, MapOptions& options,
                      io::Diagnostics& diagnostics) {
  const Reporter report{"--param", diagnostics};
  for (const auto& [key, value] : parameters) {
    const std::string error = io::set_map_parameter(options, key, value);
    if (error.empty()) continue;
    std::string message = key;
    message += "=" + value;
    message += ": " + error;
    report.error(-1, "", message);
  }
}

void add_areas(MapData& out, AreaKind kind, const std::string& prefix, const AreaSet& set) {
  int n = 0;
  for (const PolygonData& polygon : set) {
    AreaData area;
    area.kind = kind;
    area.id = prefix + "-" + std::to_string(++n);
    area.polygons.push_back(polygon);
    out.areas.push_back(std::move(area));
  }
}

void check_result(const MapData& data, const std::string& file, io::Diagnostics& diagnostics) {
  io::Diagnostics found;
  laneplan::detail::check_geometry(data, found);
  for (const io::Diagnostic& d : found) {
    if (d.severity != io::Severity::kError) continue;
    diagnostics.push_back({io::Severity::kError, file, -1, d.feature_id,
                           "the imported map would not load: feature " +
                               std::to_string(d.feature_index) + ": " + d.message});
  }
}

bool read_input(const std::string& path, std::string& text, io::Diagnostics& diagnostics) {
  try {
    text = io::read_file(path, io::limits::kMaxDocumentBytes, "imported map");
  } catch (const MapError& e) {
    diagnostics.push_back({io::Severity::kError, path, -1, "", e.message()});
    return false;
  }
  return true;
}

std::string file_stem(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

}  // namespace laneplan::import::detail
