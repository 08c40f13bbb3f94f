// The one grid traversal (Amanatides & Woo) behind every "does this segment touch
// a blocked cell" question: StaticLayer::segment_free, and segment_passable /
// segment_cost on potential maps. One walk, so that one rule decides corners.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/tolerance.hpp"
#include "laneplan/grid_frame.hpp"
#include "laneplan/types.hpp"

namespace laneplan::detail {

/// Relative distance (in segment parameter) within which the walk treats the
/// crossing of a cell edge pair as a corner crossing: a sub-segment of a segment,
/// whose parameters round differently, must not pass on the other side of a corner.
inline constexpr double kCornerSlack = 1e-9;

/// Calls visit(col, row, length of ab inside that cell) for every cell of the
/// grid that the closed segment ab touches, in order; a crossing through (or
/// within rounding of) a corner also visits both side cells, with length 0. Returns false when both
/// ends are not inside the grid, when the walk leaves it, or as soon as visit does.
template <typename Visit>
bool walk_segment(const GridFrame& grid, Point2 a, Point2 b, Visit&& visit) {
  const int width = grid.width, height = grid.height;
  const Point2 origin = grid.origin;
  const double res = grid.resolution;
  // In cell units; an end on a cell edge (kCellEdgeTolerance) is put on it, so
  // that the walk starts and ends in the cells cell_index() gives in every frame.
  const auto cells = [res](double v, double o) { return snap_to_edge((v - o) / res, res); };
  const double ax = cells(a.x, origin.x), ay = cells(a.y, origin.y);
  const double bx = cells(b.x, origin.x), by = cells(b.y, origin.y);
  // Comparisons are false for NaN, so NaN ends fail here.
  if (!(ax >= 0 && ay >= 0 && bx >= 0 && by >= 0 && ax < width && bx < width && ay < height &&
        by < height))
    return false;
  auto in = [&](int c, int r) { return c >= 0 && r >= 0 && c < width && r < height; };
  int c = static_cast<int>(ax), r = static_cast<int>(ay);
  const int ce = static_cast<int>(bx), re = static_cast<int>(by);
  const double dx = bx - ax, dy = by - ay;
  const double total = std::hypot(dx, dy) * res;
  const int sc = dx > 0 ? 1 : -1, sr = dy > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double tdx = dx != 0 ? std::abs(1.0 / dx) : inf;
  const double tdy = dy != 0 ? std::abs(1.0 / dy) : inf;
  double tx = dx != 0 ? (dx > 0 ? (c + 1 - ax) : (ax - c)) * tdx : inf;
  double ty = dy != 0 ? (dy > 0 ? (r + 1 - ay) : (ay - r)) * tdy : inf;
  double t_prev = 0.0;
  const int max_steps = std::abs(ce - c) + std::abs(re - r) + 2;
  for (int step = 0; step <= max_steps; ++step) {
    if (!in(c, r)) return false;
    if (c == ce && r == re) return visit(c, r, (1.0 - t_prev) * total);
    const double t_next = std::min({tx, ty, 1.0});
    if (!visit(c, r, (t_next - t_prev) * total)) return false;
    t_prev = t_next;
    const bool corner = std::abs(tx - ty) <= kCornerSlack * std::max(1.0, std::min(tx, ty));
    if (!corner && tx < ty) {
      c += sc;
      tx += tdx;
    } else if (!corner && ty < tx) {
      r += sr;
      ty += tdy;
    } else {
      const int nc = c + sc, nr = r + sr;
      if (!in(nc, r) || !visit(nc, r, 0.0)) return false;
      if (!in(c, nr) || !visit(c, nr, 0.0)) return false;
      c = nc;
      r = nr;
      tx += tdx;
      ty += tdy;
    }
  }
  return true;  // rounding left the walk one cell short of b's cell: all seen were fine
}

}  // namespace laneplan::detail
