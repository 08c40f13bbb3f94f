// The geometry floor's tolerance policy (docs/design.md §3.15): every decision
// taken on a computed value (an interval end, a threshold, a tie) goes through
// these helpers, so that a map plans the same however it is turned, moved or
// mirrored, and whether its coordinates are exact or written with 6 decimals.
//
// The policy: a computed length within kLengthTolerance of a bound counts as ON
// the bound, and the bound's own kind (closed or open) then decides. Two exactly
// opposite lanes of equal extent, pieces sharing a vertex, a point level with a
// lane end: in exact arithmetic these land on the bound, and rounding on a turned
// map scatters them by ~1e-15 m relative either side of it.
#pragma once

#include <algorithm>
#include <cmath>

#include "laneplan/types.hpp"

namespace laneplan::detail {

/// Metres. Far above the rounding of computed values (~1e-12 m on a map of
/// 10^3 m in a local frame) and of 6-decimal coordinates (5e-7 m), far below any
/// length a map means (vertices closer than 1e-3 m merge). Chosen by measurement
/// (docs/design.md §3.15).
#ifdef LANEPLAN_LENGTH_TOLERANCE  // measurements only (docs/design.md §3.15)
inline constexpr double kLengthTolerance = LANEPLAN_LENGTH_TOLERANCE;
#else
inline constexpr double kLengthTolerance = 1e-5;
#endif

/// Radians: the angle a length of kLengthTolerance makes over one metre.
inline constexpr double kAngleTolerance = 1e-5;

/// x <= bound, closed: true when x is within the tolerance above it.
inline bool at_most(double x, double bound, double tol = kLengthTolerance) {
  return x <= bound + tol;
}
/// x >= bound, closed.
inline bool at_least(double x, double bound, double tol = kLengthTolerance) {
  return x >= bound - tol;
}
/// x < bound, open: false when x is within the tolerance below it.
inline bool below(double x, double bound, double tol = kLengthTolerance) { return x < bound - tol; }
/// x > bound, open.
inline bool above(double x, double bound, double tol = kLengthTolerance) { return x > bound + tol; }
/// |a - b| within the tolerance: a tie.
inline bool tied(double a, double b, double tol = kLengthTolerance) {
  return std::abs(a - b) <= tol;
}

/// Metres: a point this close to a grid cell's edge is on the edge, and so in the
/// cell above it (as floor() puts a point exactly on it). Above the rounding of
/// computed points in a local frame (an ulp is 1.5e-11 m at 1e5 m, the farthest
/// a coordinate lies from it), so that the same point falls in the same cell in
/// every frame; far below a cell (1e-9 m is 2e-8 of 5 cm).
inline constexpr double kCellEdgeTolerance = 1e-9;

/// f, a coordinate in cells of `res` metres, put on the nearest cell edge when
/// within kCellEdgeTolerance of it.
inline double snap_to_edge(double f, double res) {
  const double below = std::floor(f);
  if ((f - below) * res <= kCellEdgeTolerance) return below;
  return (below + 1 - f) * res <= kCellEdgeTolerance ? below + 1 : f;
}

/// The index of the cell of width `res` from `origin` holding coordinate v:
/// floor((v - origin) / res), a v on an edge (snap_to_edge) in the cell above it.
inline double cell_index(double v, double origin, double res) {
  const double f = (v - origin) / res, below = std::floor(f);
  return (below + 1 - f) * res <= kCellEdgeTolerance ? below + 1 : below;
}

/// cell_index() for a coordinate f (in cells) already known to lie in [0, size):
/// truncation instead of floor (the hot path of the static layer), the cell
/// above an edge within kCellEdgeTolerance, and never past the last cell.
inline int cell_in_grid(double f, double res, int size) {
  const int c = static_cast<int>(f);
  return (c + 1 - f) * res <= kCellEdgeTolerance ? std::min(c + 1, size - 1) : c;
}

/// Where a point projects on segment ab, measured along it.
struct Projection {
  double t = 0.0;       ///< foot = a + t (b - a), snapped to 0 or 1 within the tolerance
  double along = 0.0;   ///< metres from a to the foot along ab (signed)
  double length = 0.0;  ///< |ab|
  /// The foot lies in the closed segment (within the tolerance of its ends).
  bool inside() const { return t >= 0.0 && t <= 1.0; }
  /// Strictly between the ends (farther than the tolerance from both).
  bool interior() const { return t > 0.0 && t < 1.0; }
};

/// The projection of p on segment ab. A foot within kLengthTolerance of an end
/// (measured along the segment, in metres) is snapped onto it: t = 0 or 1 exactly.
inline Projection project(Point2 p, Point2 a, Point2 b) {
  Projection out;
  const double dx = b.x - a.x, dy = b.y - a.y;
  out.length = std::hypot(dx, dy);
  if (!(out.length > 0)) return out;
  out.along = ((p.x - a.x) * dx + (p.y - a.y) * dy) / out.length;
  if (tied(out.along, 0.0)) {
    out.t = 0.0;
  } else if (tied(out.along, out.length)) {
    out.t = 1.0;
  } else {
    out.t = out.along / out.length;
  }
  return out;
}

/// |cross(b - a, p - a)| / |ab|: the distance from p to the line through a and b
/// (0 for a degenerate segment).
inline double line_distance(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len = std::hypot(dx, dy);
  if (!(len > 0)) return std::hypot(p.x - a.x, p.y - a.y);
  return std::abs((p.x - a.x) * dy - (p.y - a.y) * dx) / len;
}

}  // namespace laneplan::detail
