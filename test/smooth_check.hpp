// Checks of a smoothed leg against every hard limit of smooth_leg, with
// geometry written here, not the smoother's own helpers: shared by
// test/plan/smoothing_test.cpp and proptest/smooth_prop.cpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"

namespace laneplan::smooth_check {

inline constexpr double kPi = 3.14159265358979323846;

inline double seg_dist(double px, double py, const PathPoint& a, const PathPoint& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((px - a.x) * dx + (py - a.y) * dy) / len2 : 0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  return std::hypot(px - a.x - t * dx, py - a.y - t * dy);
}

inline double to_polyline(const PathPoint& p, const Path& line) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i)
    best = std::min(best, seg_dist(p.x, p.y, line[i], line[i + 1]));
  if (line.size() == 1) best = std::hypot(p.x - line[0].x, p.y - line[0].y);
  return best;
}

inline double length(const Path& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i)
    l += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
  return l;
}

/// |a - b| folded into [0, pi].
inline double angle_diff(double a, double b) { return std::abs(std::remainder(a - b, 2 * kPi)); }

/// Direction of travel at i: to the next point, the last one from the previous;
/// NaN across a zero-length segment (not checked there).
inline double travel(const Path& p, std::size_t i) {
  const std::size_t a = i + 1 < p.size() ? i : i - 1;
  const double dx = p[a + 1].x - p[a].x, dy = p[a + 1].y - p[a].y;
  return std::hypot(dx, dy) > 1e-9 ? std::atan2(dy, dx) : std::numeric_limits<double>::quiet_NaN();
}

/// Max curvature, the turning angle from the cross and dot products.
inline double max_curvature(const Path& p) {
  double best = 0;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const double ux = p[i].x - p[i - 1].x, uy = p[i].y - p[i - 1].y;
    const double vx = p[i + 1].x - p[i].x, vy = p[i + 1].y - p[i].y;
    const double lu = std::hypot(ux, uy), lv = std::hypot(vx, vy);
    if (lu <= 1e-9 || lv <= 1e-9) continue;
    const double turn = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
    best = std::max(best, turn / (0.5 * (lu + lv)));
  }
  return best;
}

/// "" when `out` meets every limit of smooth_leg for `raw`, else the first broken.
/// The heading limit is the option's, or the raw point's own error if larger.
/// `joints`: points where two legs meet, which keep the arriving leg's theta.
inline std::string broken_limit(const Map& map, const Path& raw, const Path& out,
                                const PlannerOptions& o,
                                const std::function<bool(Point2, Point2)>& free,
                                const std::vector<std::size_t>& joints = {}) {
  if (out.size() != raw.size()) return "size";
  if (out.empty()) return "";
  if (out.front().x != raw.front().x || out.front().y != raw.front().y) return "first point";
  if (out.back().x != raw.back().x || out.back().y != raw.back().y) return "last point";
  for (std::size_t i = 0; i < out.size(); ++i) {
    const std::string at = " at point " + std::to_string(i) + " of " + std::to_string(out.size());
    if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y) || !std::isfinite(out[i].theta))
      return "not finite" + at;
    if (out[i].lane != raw[i].lane) return "lane" + at;
    if (to_polyline(out[i], raw) > o.smooth_max_offset + 1e-9) return "offset" + at;
    if (i + 1 < out.size() && !free({out[i].x, out[i].y}, {out[i + 1].x, out[i + 1].y}))
      return "segment not free" + at;
    if (out.size() < 2) continue;
    const double h = travel(out, i), hr = travel(raw, i);
    if (std::isnan(h) || std::isnan(hr)) continue;
    const bool joint = std::find(joints.begin(), joints.end(), i) != joints.end();
    if (!joint && angle_diff(out[i].theta, h) > 1e-9) return "theta" + at;
    if (raw[i].lane == kNoLane) continue;
    const double want = map.lane(raw[i].lane).heading;
    if (angle_diff(h, want) > std::max(o.smooth_max_heading, angle_diff(hr, want)) + 1e-9)
      return "heading" + at;
  }
  if (length(out) > 1.01 * length(raw) + 1e-9) return "length";
  if (max_curvature(out) > max_curvature(raw) + 1e-9) return "curvature";
  return "";
}

}  // namespace laneplan::smooth_check
