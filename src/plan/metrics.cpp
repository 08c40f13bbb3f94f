#include "laneplan/metrics.hpp"

#include <cmath>
#include <limits>

#include "core/geometry.hpp"
#include "core/tolerance.hpp"

namespace laneplan {

namespace {
using detail::kPi;
constexpr double kTie = detail::kLengthTolerance;  // the ties of docs/design.md §3.15
}  // namespace

double angle_difference(double a, double b) { return detail::angle_between(a, b); }

PathMetrics compute_metrics(const Map& map, const std::vector<Pose2>& path) {
  PathMetrics m;
  m.points = path.size();
  for (std::size_t i = 1; i < path.size(); ++i)
    m.length += std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
  if (map.lane_count() == 0) {
    // Not 0: with no lane there is no distance or angle to a lane to average.
    m.d_e = m.theta_e = std::numeric_limits<double>::quiet_NaN();
    return m;
  }
  if (path.empty()) return m;
  double sum_d = 0, sum_theta = 0;
  for (const Pose2& p : path) {
    // Every tied closest lane counts; the smallest angle wins, so the value does
    // not depend on the order of the lanes in the file.
    const auto closest = map.closest_lanes({p.x, p.y}, kTie);
    double d = std::numeric_limits<double>::infinity(), theta = kPi;
    for (const LaneDistance& c : closest) {
      d = std::min(d, c.distance);
      theta = std::min(theta, angle_difference(p.theta, map.lane(c.lane).heading));
    }
    sum_d += d;
    sum_theta += theta;
  }
  m.d_e = sum_d / static_cast<double>(path.size());
  m.theta_e = sum_theta / static_cast<double>(path.size());
  return m;
}

PathMetrics compute_metrics(const Map& map, const Path& path) {
  std::vector<Pose2> poses;
  poses.reserve(path.size());
  for (const PathPoint& p : path) poses.push_back({p.x, p.y, p.theta});
  return compute_metrics(map, poses);
}

}  // namespace laneplan
