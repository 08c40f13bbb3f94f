#include "plan/fallback.hpp"

#include <algorithm>
#include <limits>
#include <vector>

#include "core/geometry.hpp"
#include "grid/grid_cache.hpp"
#include "grid/grid_path.hpp"
#include "grid/grid_search.hpp"
#include "plan/intersection_access.hpp"

namespace laneplan::detail {
namespace {

struct Entry {
  std::int32_t cell;
  double offset;  ///< cost from the point to the cell's centre (centre_offset)
};

/// Where point p joins the fallback grid: its own cell when that is open, else
/// (p keeps robot_radius exactly, in a cell the static layer made lethal for an
/// obstacle polygon's squares or the request's blocks for theirs) every open cell
/// within two cells whose centre p reaches by a free segment.
std::vector<Entry> entries(const QueryLimits& q, const TiledGrid& open,
                           const TiledRaster<std::uint32_t>& component, const TiledGrid& fg,
                           Point2 p) {
  const std::int32_t own = cell_of(open, p);
  if (own < 0) return {};
  const GridFrame& f = open.frame;
  const int c0 = own % f.width, r0 = own / f.width;
  if (component.get(c0, r0) != 0 && fg.combined.get(c0, r0) != kLethal)
    return {{own, centre_offset(fg, own, p, q.map().options().potential_weight)}};
  std::vector<Entry> out;
  for (int dr = -2; dr <= 2; ++dr)
    for (int dc = -2; dc <= 2; ++dc) {
      const int c = c0 + dc, r = r0 + dr;
      if (!f.in_bounds(c, r) || component.get(c, r) == 0) continue;
      if (fg.combined.get(c, r) == kLethal) continue;  // the request's blocks
      const Point2 centre = f.cell_centre(c, r);
      if (q.segment_free(p, centre))
        out.push_back({static_cast<std::int32_t>(f.index(c, r)), distance(p, centre)});
    }
  return out;
}

/// The cost of the polyline as driven, its steps weighed on the grid as the
/// search weighs them; a first or last step out of a point whose own cell is
/// lethal (an exact entry, see entries()) costs its length, as the entry's
/// offset does. +inf when another step is not passable.
double driven_cost(const TiledGrid& fg, const std::vector<Point2>& poly, double w) {
  double sum = 0.0;
  for (std::size_t k = 1; k < poly.size(); ++k) {
    const double c = segment_cost(fg, poly[k - 1], poly[k], w);
    const bool end = k == 1 || k + 1 == poly.size();
    sum += c < std::numeric_limits<double>::infinity() || !end ? c : distance(poly[k - 1], poly[k]);
  }
  return sum;
}

}  // namespace

bool fallback_path(const QueryLimits& q, Point2 a, Point2 b, FallbackPath& out) {
  const GridCache& grids = grids_of(q.map());
  const TiledRaster<std::uint32_t>& component = grids.fallback_components();
  const TiledGrid& open = grids.fallback_grid();
  const TiledGrid& fg = q.fallback_grid();
  const int width = open.frame.width;
  const auto label = [&](std::int32_t i) { return component.get(i % width, i / width); };
  // Pairs of entries in one component, nearest their points first (one pair
  // but where a point sits in a cell kept clear for a polygon). Blocked areas
  // only take cells away: apart without them, apart with them.
  struct Pair {
    std::int32_t a, b;
    double offset;
  };
  std::vector<Pair> pairs;
  for (const Entry& ea : entries(q, open, component, fg, a))
    for (const Entry& eb : entries(q, open, component, fg, b))
      if (label(ea.cell) == label(eb.cell))
        pairs.push_back({ea.cell, eb.cell, ea.offset + eb.offset});
  std::sort(pairs.begin(), pairs.end(),
            [](const Pair& x, const Pair& y) { return x.offset < y.offset; });
  const double w = q.map().options().potential_weight;
  GridSearchOptions gopt;
  gopt.weight = w;
  constexpr std::size_t kMaxPairs = 4;  // a request's blocks may part the nearest
  for (std::size_t k = 0; k < pairs.size() && k < kMaxPairs; ++k) {
    const GridPath gp = grid_path(fg, pairs[k].a, pairs[k].b, gopt);
    if (gp.cells.empty()) continue;
    out.polyline = smooth_cells(fg, gp.cells, a, b, w, query_free(q));
    const double grid = static_cast<double>(gp.cost) * metres_per_unit(fg.frame.resolution);
    out.cost = std::min(grid + pairs[k].offset, driven_cost(fg, out.polyline, w));
    return true;
  }
  return false;
}

}  // namespace laneplan::detail
