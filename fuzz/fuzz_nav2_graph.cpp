// Fuzz target: the Nav2 route-graph importer (GeoJSON parse, graph checks, the
// exact CGAL unions of corridors and junctions). It never throws: problems are
// Diagnostics. A graph it accepts must build a map and export again.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "laneplan/error.hpp"
#include "laneplan/import.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  laneplan::MapData map;
  const laneplan::io::Diagnostics diagnostics =
      laneplan::import::import_nav2_text(text, "fuzz.geojson", {}, map);
  for (const auto& d : diagnostics) (void)d.format();
  if (laneplan::io::has_errors(diagnostics)) {
    if (!map.lanes.empty() || !map.areas.empty()) std::abort();  // nothing half-imported
    return 0;
  }
  for (const auto& lane : map.lanes) {
    if (lane.points.size() != 2 || lane.from.empty() || lane.to.empty()) std::abort();
  }
  // Bounded work per input: big graphs and big extents (a node moved a
  // kilometre away makes a static layer of 10^8 cells) are the benchmark's job.
  if (map.lanes.size() > 200) return 0;
  laneplan::Bounds2 box;
  for (const auto& lane : map.lanes) {
    for (const auto& p : lane.points) box.extend(p);
  }
  const double cell = map.parameters.grid_resolution;
  const double cells =
      (box.max_x - box.min_x + 10.0) * (box.max_y - box.min_y + 10.0) / (cell * cell);
  if (cells > 4e6) return 0;
  try {
    const auto built = laneplan::Map::build(map);
    (void)laneplan::import::export_nav2(*built);
  } catch (const laneplan::MapError&) {
    // A union of corridors can still be refused by the geometry checks (a
    // vertex rounded onto another ring); that is a clear error, not a crash.
  }
  return 0;
}
