// The planner's query-independent grid work, built ahead of the first query. It
// lives in the plan stage (not on Map): the map stage knows nothing of grids.
#include <cstddef>

#include "grid/grid_cache.hpp"
#include "laneplan/planner.hpp"

namespace laneplan {

void prepare_grids(const Map& map) {
  const detail::GridCache& grids = detail::grids_of(map);
  const std::size_t intersections = detail::impl_of(map).intersections.size();
  for (std::size_t i = 0; i < intersections; ++i) grids.fields(i);
  grids.fallback_grid();
}

}  // namespace laneplan
