// Fuzz target: the Lanelet2 OSM importer on arbitrary bytes with a fixed origin
// (49, 8.4). It may not crash, hang or throw: problems are Diagnostics, and with
// any error the output is empty.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "laneplan/import.hpp"
#include "laneplan/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  laneplan::import::Lanelet2Options options;
  options.origin_lat = 49.0;
  options.origin_lon = 8.4;
  options.projector = (size % 2 == 0) ? laneplan::import::Projector::kLocalCartesian
                                      : laneplan::import::Projector::kUtm;
  laneplan::MapData map;
  const laneplan::io::Diagnostics diagnostics =
      laneplan::import::import_lanelet2_text(text, "fuzz.osm", options, map);
  if (laneplan::io::has_errors(diagnostics)) {
    if (!map.lanes.empty() || !map.areas.empty()) std::abort();
  } else if (map.lanes.empty()) {
    std::abort();  // success always has lanes
  }
  for (const auto& lane : map.lanes) {
    if (lane.points.size() < 2 || lane.from.empty() || lane.to.empty()) std::abort();
    for (const auto& p : lane.points) {
      if (!(std::fabs(p.x) <= 2.1e7 && std::fabs(p.y) <= 2.1e7)) std::abort();
    }
  }
  for (const auto& area : map.areas) {
    for (const auto& polygon : area.polygons) {
      if (polygon.outer.size() < 3) std::abort();
    }
  }
  for (const auto& d : diagnostics) (void)d.format();
  return 0;
}
