#include "plan/fallback.hpp"

#include "grid/grid_cache.hpp"
#include "grid/grid_path.hpp"
#include "grid/grid_search.hpp"
#include "plan/intersection_access.hpp"

namespace laneplan::detail {

bool fallback_path(const Map& map, Point2 a, Point2 b, FallbackPath& out) {
  const GridCache& grids = grids_of(map);
  const PotentialMap& fg = grids.fallback_grid();
  const std::vector<std::uint32_t>& component = grids.fallback_components();
  const std::int32_t ca = cell_of(fg, a), cb = cell_of(fg, b);
  if (ca < 0 || cb < 0 || component[ca] == 0 || component[ca] != component[cb]) return false;
  const double w = map.options().potential_weight;
  GridSearchOptions gopt;
  gopt.weight = w;
  const GridPath gp = grid_path(fg, ca, cb, gopt);
  out.polyline = smooth_cells(fg, gp.cells, a, b, w, static_free(map));
  out.cost = static_cast<double>(gp.cost) * metres_per_unit(fg.resolution) +
             centre_offset(fg, ca, a) + centre_offset(fg, cb, b);
  return true;
}

}  // namespace laneplan::detail
