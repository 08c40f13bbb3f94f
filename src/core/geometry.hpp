// Small geometry helpers every stage uses: pi, distances, angle differences and
// Point2 arithmetic. Plain code, no CGAL.
#pragma once

#include <cmath>

#include "laneplan/types.hpp"

namespace laneplan::detail {

inline constexpr double kPi = 3.14159265358979323846;

inline double distance(Point2 a, Point2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

/// |a - b| taken modulo 2 pi, in [0, pi]; pi when either is not finite.
inline double angle_between(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 2 * kPi);
  if (!std::isfinite(d)) return kPi;
  return d > kPi ? 2 * kPi - d : d;
}

inline Point2 operator+(Point2 a, Point2 b) { return {a.x + b.x, a.y + b.y}; }
inline Point2 operator-(Point2 a, Point2 b) { return {a.x - b.x, a.y - b.y}; }
inline Point2 operator*(double k, Point2 a) { return {k * a.x, k * a.y}; }

/// a + t (b - a).
inline Point2 lerp(Point2 a, Point2 b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

}  // namespace laneplan::detail
