// Fuzz target: the semantic GeoJSON reader and the CGAL geometry checks on
// whatever it loaded. Neither may throw: both report problems as Diagnostics.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "io/geometry_check.hpp"
#include "io/parts.hpp"
#include "laneplan/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  laneplan::MapData map;
  map.semantic_file = "fuzz.geojson";
  laneplan::io::Diagnostics diagnostics;
  laneplan::io::parse_semantic(text, map.semantic_file, map, diagnostics);
  // Loaded features satisfy what the reader promises.
  for (const auto& area : map.areas) {
    for (const auto& polygon : area.polygons) {
      if (polygon.outer.size() < 3) std::abort();
    }
  }
  for (const auto& lane : map.lanes) {
    if (lane.points.size() < 2) std::abort();
    if (lane.cost && !(std::isfinite(*lane.cost) && *lane.cost > 0.0)) std::abort();
  }
  laneplan::detail::check_geometry(map, diagnostics);
  for (const auto& d : diagnostics) (void)d.format();
  return 0;
}
