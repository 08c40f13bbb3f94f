// Small geometry helpers every stage uses: pi, distances, angle differences,
// Point2 arithmetic, segment and ring predicates. Plain code, no CGAL.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "laneplan/map_data.hpp"
#include "laneplan/types.hpp"

namespace laneplan::detail {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline double distance(Point2 a, Point2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

/// |a - b| taken modulo 2 pi, in [0, pi]; pi when either is not finite.
inline double angle_between(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 2 * kPi);
  if (!std::isfinite(d)) return kPi;
  return d > kPi ? 2 * kPi - d : d;
}

/// The turn from heading a to heading b, counter-clockwise positive, in (-pi, pi].
inline double signed_turn(double a, double b) {
  double d = std::remainder(b - a, 2 * kPi);
  if (d <= -kPi) d += 2 * kPi;
  return d;
}

inline Point2 operator+(Point2 a, Point2 b) { return {a.x + b.x, a.y + b.y}; }
inline Point2 operator-(Point2 a, Point2 b) { return {a.x - b.x, a.y - b.y}; }
inline Point2 operator*(double k, Point2 a) { return {k * a.x, k * a.y}; }

/// a + t (b - a).
inline Point2 lerp(Point2 a, Point2 b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

/// Twice the signed area of triangle oab: > 0 when b lies left of oa.
inline double cross(Point2 o, Point2 a, Point2 b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

/// Squared distance from p to the closed segment ab, without hypot's care for
/// overflow (for hot loops over cells).
inline double point_segment_distance2(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = p.x - (a.x + t * dx), ey = p.y - (a.y + t * dy);
  return ex * ex + ey * ey;
}

/// Distance from p to the closed segment ab (a point when a == b).
inline double point_segment_distance(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

/// p, known collinear with ab, lies within ab's bounding box (so on the segment).
inline bool within_box_of(Point2 p, Point2 a, Point2 b) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

/// Closed segments ab and cd share a point (touching counts), by the signs of
/// orientations taken on the given doubles.
inline bool segments_meet(Point2 a, Point2 b, Point2 c, Point2 d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b);
  const double d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  return (d1 == 0 && within_box_of(a, c, d)) || (d2 == 0 && within_box_of(b, c, d)) ||
         (d3 == 0 && within_box_of(c, a, b)) || (d4 == 0 && within_box_of(d, a, b));
}

/// Squared distance between the closed segments ab and cd: 0 when they meet,
/// else reached at an end of one of them.
inline double segment_segment_distance2(Point2 a, Point2 b, Point2 c, Point2 d) {
  if (segments_meet(a, b, c, d)) return 0.0;
  return std::min({point_segment_distance2(a, c, d), point_segment_distance2(b, c, d),
                   point_segment_distance2(c, a, b), point_segment_distance2(d, a, b)});
}

/// The edge uv crosses the ray from p towards +x: one step of the even-odd rule,
/// taken on the given doubles (a point on an edge may go either way).
inline bool crosses_ray(Point2 p, Point2 u, Point2 v) {
  return (u.y > p.y) != (v.y > p.y) && p.x < u.x + (p.y - u.y) * (v.x - u.x) / (v.y - u.y);
}

/// Point in ring by the even-odd rule (p on the boundary: either answer).
inline bool inside(const Ring& ring, Point2 p) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
    if (crosses_ray(p, ring[i], ring[j])) in = !in;
  return in;
}

/// An axis-aligned closed box [x0, x1] x [y0, y1].
struct Box2 {
  double x0, y0, x1, y1;
};

/// Squared distance from p to the closed box (0 inside).
inline double point_box_distance2(Point2 p, const Box2& b) {
  const double gx = std::max({0.0, b.x0 - p.x, p.x - b.x1});
  const double gy = std::max({0.0, b.y0 - p.y, p.y - b.y1});
  return gx * gx + gy * gy;
}

/// The closed segment ab meets the closed box (Liang-Barsky clipping).
inline bool segment_meets_box(Point2 a, Point2 b, const Box2& box) {
  double t0 = 0.0, t1 = 1.0;
  const double d[2] = {b.x - a.x, b.y - a.y};
  const double lo[2] = {box.x0 - a.x, box.y0 - a.y}, hi[2] = {box.x1 - a.x, box.y1 - a.y};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0) {
      if (lo[k] > 0 || hi[k] < 0) return false;
      continue;
    }
    double ta = lo[k] / d[k], tb = hi[k] / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

/// Distance between the closed segment ab and the closed box: 0 when they meet,
/// else reached at an end of the segment or a corner of the box (both convex).
inline double segment_box_distance(Point2 a, Point2 b, const Box2& box) {
  if (segment_meets_box(a, b, box)) return 0.0;
  double d2 = std::min(point_box_distance2(a, box), point_box_distance2(b, box));
  const Point2 corners[4] = {
      {box.x0, box.y0}, {box.x1, box.y0}, {box.x1, box.y1}, {box.x0, box.y1}};
  for (const Point2& c : corners) d2 = std::min(d2, point_segment_distance2(c, a, b));
  return std::sqrt(d2);
}

}  // namespace laneplan::detail
