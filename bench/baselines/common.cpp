#include "baselines/common.hpp"

#include <algorithm>
#include <cmath>

namespace laneplan::baselines {

const char* to_string(Status status) {
  switch (status) {
    case Status::kOk:
      return "ok";
    case Status::kNoPath:
      return "no_path";
    case Status::kTimeout:
      return "timeout";
    case Status::kInvalidStart:
      return "invalid_start";
    case Status::kInvalidGoal:
      return "invalid_goal";
  }
  return "unknown";
}

Path densify(const std::vector<Point2>& polyline, double spacing) {
  Path out;
  if (polyline.empty()) return out;
  std::vector<Point2> pts;
  pts.reserve(polyline.size());
  for (const Point2& p : polyline) {
    if (pts.empty() || p != pts.back()) pts.push_back(p);
  }
  if (pts.size() == 1) {
    out.push_back(PathPoint{pts[0].x, pts[0].y, 0.0, kNoLane});
    return out;
  }
  double theta = 0.0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const Point2 a = pts[i];
    const Point2 b = pts[i + 1];
    const double dx = b.x - a.x;
    const double dy = b.y - a.y;
    const double len = std::hypot(dx, dy);
    theta = std::atan2(dy, dx);
    // Equal pieces (not "0.1 m and a remainder") keep the spacing even at the ends.
    const int pieces = std::max(1, static_cast<int>(std::ceil(len / spacing - 1e-9)));
    for (int k = 0; k < pieces; ++k) {
      const double t = static_cast<double>(k) / pieces;
      out.push_back(PathPoint{a.x + t * dx, a.y + t * dy, theta, kNoLane});
    }
  }
  out.push_back(PathPoint{pts.back().x, pts.back().y, theta, kNoLane});
  return out;
}

std::vector<Point2> merge_collinear(const std::vector<Point2>& polyline) {
  std::vector<Point2> out;
  out.reserve(polyline.size());
  for (const Point2& p : polyline) {
    if (!out.empty() && p == out.back()) continue;
    if (out.size() >= 2) {
      const Point2 a = out[out.size() - 2];
      const Point2 b = out.back();
      const double cross = (b.x - a.x) * (p.y - b.y) - (b.y - a.y) * (p.x - b.x);
      const double dot = (b.x - a.x) * (p.x - b.x) + (b.y - a.y) * (p.y - b.y);
      // Grid steps are exact multiples of the resolution: a relative test suffices.
      const double scale = std::hypot(b.x - a.x, b.y - a.y) * std::hypot(p.x - b.x, p.y - b.y);
      if (std::abs(cross) <= 1e-9 * scale && dot > 0.0) {
        out.back() = p;
        continue;
      }
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace laneplan::baselines
