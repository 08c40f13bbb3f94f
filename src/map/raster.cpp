#include "map/raster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry.hpp"
#include "core/tolerance.hpp"

namespace laneplan::detail {

void polygon_spans(const PolygonData& polygon, const GridSpec& grid,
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

namespace {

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

/// cells_near_edges for one edge ab: rows and columns whose centres lie in the
/// capsule of ab grown by half a cell diagonal (a superset), then the exact test
/// where the centre's distance does not decide it already.
void cells_near_edge(Point2 a, Point2 b, const GridSpec& grid, double radius,
                     const std::function<bool(int, int)>& candidate,
                     const std::function<void(int, int)>& near) {
  const double res = grid.resolution, half_diagonal = res * std::sqrt(0.5);
  // 1 % of a cell more than the half diagonal: rounding cannot drop a candidate.
  const double reach = radius + half_diagonal + 0.01 * res;
  const auto floor_cell = [&](double v) { return static_cast<int>(std::floor(v / res - 0.5)); };
  const auto ceil_cell = [&](double v) { return static_cast<int>(std::ceil(v / res - 0.5)); };
  const int r0 = std::max(0, ceil_cell(std::min(a.y, b.y) - reach - grid.origin.y));
  const int r1 = std::min(grid.height - 1, floor_cell(std::max(a.y, b.y) + reach - grid.origin.y));
  const double t = kLengthTolerance;
  for (int r = r0; r <= r1; ++r) {
    const double yc = grid.origin.y + (r + 0.5) * res;
    double lo, hi;
    if (!capsule_row(a, b, reach, yc, lo, hi)) continue;
    const int c0 = std::max(0, ceil_cell(lo - grid.origin.x));
    const int c1 = std::min(grid.width - 1, floor_cell(hi - grid.origin.x));
    const double y0 = grid.origin.y + r * res;
    for (int c = c0; c <= c1; ++c) {
      if (!candidate(c, r)) continue;
      const double x0 = grid.origin.x + c * res;
      // Every point of the square is within half a diagonal of its centre.
      const double centre = point_segment_distance({x0 + 0.5 * res, y0 + 0.5 * res}, a, b);
      if (centre >= reach) continue;
      if (centre + half_diagonal < radius - t) {
        near(c, r);
        continue;
      }
      // An edge through the square's inside also counts at radius 0 (the square
      // reaches into the polygon); one along its side does not.
      const Box2 square{x0, y0, x0 + res, y0 + res};
      if (below(segment_box_distance(a, b, square), radius) ||
          segment_meets_box(a, b, {x0 + t, y0 + t, x0 + res - t, y0 + res - t}))
        near(c, r);
    }
  }
}

}  // namespace

void cells_near_edges(const PolygonData& polygon, const GridSpec& grid, double radius,
                      const std::function<bool(int, int)>& candidate,
                      const std::function<void(int, int)>& near) {
  if (grid.width <= 0 || grid.height <= 0) return;
  const auto ring_edges = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i)
      cells_near_edge(ring[i], ring[(i + 1) % ring.size()], grid, radius, candidate, near);
  };
  ring_edges(polygon.outer);
  for (const Ring& hole : polygon.holes) ring_edges(hole);
}

void fill_polygon(const PolygonData& polygon, const GridSpec& grid, std::vector<std::uint8_t>& mask,
                  std::uint8_t value) {
  polygon_spans(polygon, grid, [&](int row, int c0, int c1) {
    std::uint8_t* line = mask.data() + static_cast<std::size_t>(row) * grid.width;
    std::fill(line + c0, line + c1 + 1, value);
  });
}

void fill_polygon(const PolygonData& polygon, const GridSpec& grid, TiledRaster<std::uint8_t>& mask,
                  std::uint8_t value) {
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
