// Checks of a drivable plan (PlannerOptions::min_turn_radius) with geometry
// written here: the discrete curvature, the headings at both ends, exact
// clearance, passable points, via-points on the path, the cost against the plan
// without the radius. Shared by test/plan/drivable_test.cpp and
// proptest/drivable_prop.cpp.
#pragma once

#include <cmath>
#include <string>

#include "clearance_check.hpp"
#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"
#include "smooth_check.hpp"

namespace laneplan::drivable_check {

inline constexpr double kDegree = smooth_check::kPi / 180;

/// The direction of the first (last) segment longer than 1e-9 m, NaN if none.
inline double end_chord(const Path& p, bool last) {
  const std::size_t n = p.size();
  for (std::size_t m = 1; m < n; ++m) {
    const PathPoint& a = last ? p[n - 1 - m] : p[m - 1];
    const PathPoint& b = last ? p[n - m] : p[m];
    if (std::hypot(b.x - a.x, b.y - a.y) > 1e-9) return std::atan2(b.y - a.y, b.x - a.x);
  }
  return std::nan("");
}

/// "" when `r` (planned with radius R) is drivable as promised for `req`, else
/// the first thing broken; `plain` is the same request without the radius.
inline std::string broken(const Map& map, const PlanRequest& req, const PlanResult& r,
                          const PlanResult& plain, double radius) {
  if (r.status != plain.status) return "status differs from the plan without radius";
  if (!r.ok()) return "";
  const Path& p = r.path;
  const bool clean = r.warnings.empty();
  if (clean && smooth_check::max_curvature(p) > 1.01 / radius)
    return "curvature " + std::to_string(smooth_check::max_curvature(p)) + " over 1/R";
  using smooth_check::angle_diff;
  if (req.start_heading && angle_diff(p.front().theta, req.start.theta) > kDegree)
    return "start heading";
  if (req.goal_heading && angle_diff(p.back().theta, req.goal.theta) > kDegree)
    return "goal heading";
  // The first chord leaves along the heading, within the arc it spans.
  const double c0 = end_chord(p, false), c1 = end_chord(p, true);
  if (clean && req.start_heading && std::isfinite(c0) && p.size() >= 2 &&
      angle_diff(c0, req.start.theta) > 0.5 * 1.01 * 0.1 / radius + kDegree)
    return "first chord leaves off the start heading";
  if (clean && req.goal_heading && std::isfinite(c1) &&
      angle_diff(c1, req.goal.theta) > 0.5 * 1.01 * 0.1 / radius + kDegree)
    return "last chord arrives off the goal heading";
  if (test::path_clearance(map.data(), p) < map.options().robot_radius - 1e-5)
    return "clearance below robot_radius";
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!test::in_passable_area(map.data(), {p[i].x, p[i].y}))
      return "point " + std::to_string(i) + " outside the passable areas";
  for (std::size_t k = 0; k < req.via.size(); ++k) {
    double best = 1e300;
    for (const PathPoint& q : p)
      best = std::min(best, std::hypot(q.x - req.via[k].x, q.y - req.via[k].y));
    if (best > 1e-6) return "via " + std::to_string(k) + " not on the path";
  }
  if (r.cost < plain.cost - 1e-9) return "cost below the plan without radius";
  if (std::abs(r.length - smooth_check::length(p)) > 1e-6 * (1 + r.length)) return "length";
  return "";
}

}  // namespace laneplan::drivable_check
