// Scan-line rasterisation of polygons onto a grid (static layer, garage occupancy).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/geometry.hpp"
#include "core/tiled_raster.hpp"
#include "core/tolerance.hpp"

#include "laneplan/grid_frame.hpp"
#include "laneplan/map_data.hpp"

namespace laneplan::detail {

/// Sets to `value` every cell of mask (row-major, bottom row first, size
/// width*height) whose centre lies inside the polygon (holes excluded, even-odd
/// rule over all its rings; a centre exactly on an edge counts as inside).
void fill_polygon(const PolygonData& polygon, const GridFrame& grid,
                  std::vector<std::uint8_t>& mask, std::uint8_t value);
/// The same on a tiled mask of the grid's size: no dense box is allocated.
void fill_polygon(const PolygonData& polygon, const GridFrame& grid,
                  TiledRaster<std::uint8_t>& mask, std::uint8_t value);
/// The cells fill_polygon sets, as row spans: span(row, c0, c1), c0 <= c1, inclusive.
void polygon_spans(const PolygonData& polygon, const GridFrame& grid,
                   const std::function<void(int, int, int)>& span);

/// The x range [lo, hi] of the capsule {p : |p - ab| <= reach} on the line y = yc;
/// false when the line misses it.
bool capsule_row(Point2 a, Point2 b, double reach, double yc, double& lo, double& hi);

/// Calls near(col, row) for every cell whose closed square comes closer than
/// `radius` to edge ab, or that ab passes through (at any radius), by the exact
/// distance between the square and ab; within the tolerance of `radius`, or of
/// the square's sides, counts as on them (core/tolerance.hpp). Only cells for
/// which candidate(col, row) holds are tested. Rows and columns whose centres lie
/// in the capsule of ab grown by half a cell diagonal are the candidates; the
/// centre's distance decides where it can, the square's where it cannot.
template <typename Candidate, typename Near>
void cells_near_edge(Point2 a, Point2 b, const GridFrame& grid, double radius,
                     Candidate&& candidate, Near&& near) {
  const double res = grid.resolution, half_diagonal = res * std::sqrt(0.5);
  // 1 % of a cell more than the half diagonal: rounding cannot drop a candidate.
  const double reach = radius + half_diagonal + 0.01 * res;
  const auto floor_cell = [&](double v) { return static_cast<int>(std::floor(v / res - 0.5)); };
  const auto ceil_cell = [&](double v) { return static_cast<int>(std::ceil(v / res - 0.5)); };
  const int r0 = std::max(0, ceil_cell(std::min(a.y, b.y) - reach - grid.origin.y));
  const int r1 = std::min(grid.height - 1, floor_cell(std::max(a.y, b.y) + reach - grid.origin.y));
  const double t = kLengthTolerance;
  const double reach2 = reach * reach;
  // Below this the whole square is within the radius (its points are within
  // half a diagonal of the centre); negative: never.
  const double inner = radius - t - half_diagonal;
  const double inner2 = inner > 0 ? inner * inner : -1.0;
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
      const double centre2 = point_segment_distance2({x0 + 0.5 * res, yc}, a, b);
      if (centre2 >= reach2) continue;
      if (centre2 < inner2) {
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

/// cells_near_edge over every edge of the polygon (outer ring and holes). Cells
/// inside the polygon but farther than `radius` from its edges are not visited:
/// fill_polygon has them.
template <typename Candidate, typename Near>
void cells_near_edges(const PolygonData& polygon, const GridFrame& grid, double radius,
                      Candidate&& candidate, Near&& near) {
  if (grid.width <= 0 || grid.height <= 0) return;
  const auto ring_edges = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i)
      cells_near_edge(ring[i], ring[(i + 1) % ring.size()], grid, radius, candidate, near);
  };
  ring_edges(polygon.outer);
  for (const Ring& hole : polygon.holes) ring_edges(hole);
}

}  // namespace laneplan::detail
