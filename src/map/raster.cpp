#include "map/raster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry.hpp"
#include "core/tolerance.hpp"

namespace laneplan::detail {

void polygon_spans(const PolygonData& polygon, const GridFrame& grid,
                   const std::function<void(int, int, int)>& span) {
  if (grid.width <= 0 || grid.height <= 0 || polygon.outer.size() < 3) return;
  // Collect the edges of every ring once; even-odd over all rings makes holes.
  struct Edge {
    double x0, y0, x1, y1;
  };
  std::vector<Edge> edges;
  double min_y = polygon.outer[0].y, max_y = min_y;
  auto add_ring = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point2& a = ring[i];
      const Point2& b = ring[(i + 1) % ring.size()];
      edges.push_back({a.x, a.y, b.x, b.y});
      min_y = std::min(min_y, std::min(a.y, b.y));
      max_y = std::max(max_y, std::max(a.y, b.y));
    }
  };
  add_ring(polygon.outer);
  for (const Ring& hole : polygon.holes) add_ring(hole);

  const double res = grid.resolution;
  const int row_lo = std::max(0, static_cast<int>(std::floor((min_y - grid.origin.y) / res - 0.5)));
  const int row_hi =
      std::min(grid.height - 1, static_cast<int>(std::ceil((max_y - grid.origin.y) / res - 0.5)));
  std::vector<double> xs;
  for (int row = row_lo; row <= row_hi; ++row) {
    const double yc = grid.origin.y + (row + 0.5) * res;
    xs.clear();
    for (const Edge& e : edges) {
      // Half-open rule in y so a vertex on the scan line is counted once.
      const bool up = e.y0 <= yc && e.y1 > yc;
      const bool down = e.y1 <= yc && e.y0 > yc;
      if (!up && !down) continue;
      const double t = (yc - e.y0) / (e.y1 - e.y0);
      xs.push_back(e.x0 + t * (e.x1 - e.x0));
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Cells whose centre x lies in [xs[k], xs[k+1]].
      const int c0 = std::max(0, static_cast<int>(std::ceil((xs[k] - grid.origin.x) / res - 0.5)));
      const int c1 = std::min(
          grid.width - 1, static_cast<int>(std::floor((xs[k + 1] - grid.origin.x) / res - 0.5)));
      if (c0 <= c1) span(row, c0, c1);
    }
  }
}

/// The x range [lo, hi] of the capsule {p : |p - ab| <= reach} on the line y = yc;
/// false when the line misses it. The capsule is convex, so the range is the hull
/// of its pieces: the two end discs and the rectangle along ab.
bool capsule_row(Point2 a, Point2 b, double reach, double yc, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  const auto take = [&](double x) { lo = std::min(lo, x), hi = std::max(hi, x); };
  for (const Point2& p : {a, b}) {
    const double dy = yc - p.y;
    if (std::abs(dy) > reach) continue;
    const double w = std::sqrt(reach * reach - dy * dy);
    take(p.x - w), take(p.x + w);
  }
  const double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
  if (len > 0) {
    const Point2 n{-dy / len * reach, dx / len * reach};
    const Point2 q[4] = {a + n, b + n, b - n, a - n};
    for (int i = 0; i < 4; ++i) {
      const Point2 u = q[i], v = q[(i + 1) % 4];
      if (yc < std::min(u.y, v.y) || yc > std::max(u.y, v.y)) continue;
      if (u.y == v.y) {
        take(u.x), take(v.x);
      } else {
        take(u.x + (yc - u.y) / (v.y - u.y) * (v.x - u.x));
      }
    }
  }
  return lo <= hi;
}

void fill_polygon(const PolygonData& polygon, const GridFrame& grid,
                  std::vector<std::uint8_t>& mask, std::uint8_t value) {
  polygon_spans(polygon, grid, [&](int row, int c0, int c1) {
    std::uint8_t* line = mask.data() + static_cast<std::size_t>(row) * grid.width;
    std::fill(line + c0, line + c1 + 1, value);
  });
}

void fill_polygon(const PolygonData& polygon, const GridFrame& grid,
                  TiledRaster<std::uint8_t>& mask, std::uint8_t value) {
  int lo = grid.width, hi = -1, bottom = grid.height, top = -1;
  polygon_spans(polygon, grid, [&](int row, int c0, int c1) {
    mask.fill_row(row, c0, c1, value);
    lo = std::min(lo, c0), hi = std::max(hi, c1), bottom = std::min(bottom, row), top = row;
  });
  // Tiles the polygon covers whole become uniform again: a large area costs its
  // edge tiles only, even while the layer is built.
  for (int tr = bottom >> kTileShift; tr <= top >> kTileShift && hi >= 0; ++tr)
    for (int tc = lo >> kTileShift; tc <= hi >> kTileShift; ++tc) {
      const std::size_t t = mask.tile_of(tc << kTileShift, tr << kTileShift);
      if (mask.dense(t)) mask.collapse_tile(t);
    }
}

}  // namespace laneplan::detail
