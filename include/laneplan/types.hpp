// Plain value types shared by every public header. No CGAL or Boost here.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace laneplan {

/// A point in the map frame (metres, x right, y up).
struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

inline bool operator==(const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; }
inline bool operator!=(const Point2& a, const Point2& b) { return !(a == b); }

/// A point with a heading (radians, counter-clockwise from +x). The planner does
/// not constrain the heading at start and goal; it is kept for the caller.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

/// Axis-aligned bounds in metres.
struct Bounds2 {
  double min_x = std::numeric_limits<double>::infinity();
  double min_y = std::numeric_limits<double>::infinity();
  double max_x = -std::numeric_limits<double>::infinity();
  double max_y = -std::numeric_limits<double>::infinity();

  bool empty() const { return !(min_x <= max_x && min_y <= max_y); }
  void extend(const Point2& p) {
    if (p.x < min_x) min_x = p.x;
    if (p.y < min_y) min_y = p.y;
    if (p.x > max_x) max_x = p.x;
    if (p.y > max_y) max_y = p.y;
  }
  bool contains(const Point2& p) const {
    return p.x >= min_x && p.x <= max_x && p.y >= min_y && p.y <= max_y;
  }
};

/// What a semantic area is.
enum class AreaKind : std::uint8_t { kPassage, kIntersection, kParking, kObstacle };

/// "passage", "intersection", "parking", "obstacle".
const char* to_string(AreaKind kind);

/// Index of a two-node lane inside a Map (0 .. lane_count-1).
using LaneIndex = std::int32_t;
inline constexpr LaneIndex kNoLane = -1;

}  // namespace laneplan
