#include "plan/fallback.hpp"

#include "grid/grid_cache.hpp"
#include "grid/grid_path.hpp"
#include "grid/grid_search.hpp"
#include "plan/intersection_access.hpp"

namespace laneplan::detail {

bool fallback_path(const QueryLimits& q, Point2 a, Point2 b, FallbackPath& out) {
  const GridCache& grids = grids_of(q.map());
  const TiledRaster<std::uint32_t>& component = grids.fallback_components();
  const TiledGrid& open = grids.fallback_grid();
  const std::int32_t ca = cell_of(open, a), cb = cell_of(open, b);
  const auto label = [&](std::int32_t i) { return component.get(i % open.width, i / open.width); };
  // Blocked areas only take cells away: apart without them, apart with them.
  if (ca < 0 || cb < 0 || label(ca) == 0 || label(ca) != label(cb)) return false;
  const TiledGrid& fg = q.fallback_grid();
  const double w = q.map().options().potential_weight;
  GridSearchOptions gopt;
  gopt.weight = w;
  const GridPath gp = grid_path(fg, ca, cb, gopt);
  if (gp.cells.empty()) return false;
  out.polyline = smooth_cells(fg, gp.cells, a, b, w, query_free(q));
  out.cost = static_cast<double>(gp.cost) * metres_per_unit(fg.resolution) +
             centre_offset(fg, ca, a) + centre_offset(fg, cb, b);
  return true;
}

}  // namespace laneplan::detail
