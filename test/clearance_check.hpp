// Exact clearance and passability of output geometry, with distances written
// here (not the planner's): each output segment against each obstacle edge, and
// each point against the passable areas' polygons. Shared by
// test/cover/clearance_test.cpp, test/plan/drivable_test.cpp and
// proptest/drivable_prop.cpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "laneplan/map_data.hpp"
#include "laneplan/planner.hpp"

namespace laneplan::test {

inline double point_to_segment(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

inline double side(Point2 o, Point2 a, Point2 b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

/// Exact distance between segments pq and ab: 0 when they cross, else the least
/// of the four end-to-segment distances.
inline double segment_to_segment(Point2 p, Point2 q, Point2 a, Point2 b) {
  if (side(a, b, p) * side(a, b, q) < 0 && side(p, q, a) * side(p, q, b) < 0) return 0;
  return std::min({point_to_segment(p, a, b), point_to_segment(q, a, b), point_to_segment(a, p, q),
                   point_to_segment(b, p, q)});
}

inline bool inside_ring(const Ring& ring, Point2 p) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
    if ((ring[i].y > p.y) != (ring[j].y > p.y) &&
        p.x < ring[i].x + (p.y - ring[i].y) * (ring[j].x - ring[i].x) / (ring[j].y - ring[i].y))
      in = !in;
  return in;
}

inline bool inside_polygon(const PolygonData& poly, Point2 p) {
  if (!inside_ring(poly.outer, p)) return false;
  return std::none_of(poly.holes.begin(), poly.holes.end(),
                      [&](const Ring& h) { return inside_ring(h, p); });
}

/// Distance from segment pq to the obstacle polygons, the walls' holes included
/// (0 when an end lies inside one); edges whose box is over 1 m from pq's are
/// skipped (they cannot be the nearest within the radius).
inline double clearance(const MapData& data, Point2 p, Point2 q) {
  double best = std::numeric_limits<double>::infinity();
  const auto ring_distance = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point2 e0 = ring[i], e1 = ring[(i + 1) % ring.size()];
      if (std::min(e0.x, e1.x) > std::max(p.x, q.x) + 1 ||
          std::max(e0.x, e1.x) < std::min(p.x, q.x) - 1 ||
          std::min(e0.y, e1.y) > std::max(p.y, q.y) + 1 ||
          std::max(e0.y, e1.y) < std::min(p.y, q.y) - 1)
        continue;
      best = std::min(best, segment_to_segment(p, q, e0, e1));
    }
  };
  for (const AreaData& a : data.areas) {
    if (a.kind != AreaKind::kObstacle) continue;
    for (const PolygonData& poly : a.polygons) {
      if (inside_polygon(poly, p) || inside_polygon(poly, q)) return 0;
      ring_distance(poly.outer);
      for (const Ring& h : poly.holes) ring_distance(h);
    }
  }
  return best;
}

/// The least clearance along a polyline.
template <typename Points, typename At>
inline double polyline_clearance(const MapData& data, const Points& pts, At at) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < pts.size(); ++k)
    best = std::min(best, clearance(data, at(pts[k - 1]), at(pts[k])));
  if (pts.size() == 1) best = clearance(data, at(pts[0]), at(pts[0]));
  return best;
}

inline double path_clearance(const MapData& data, const Path& path) {
  return polyline_clearance(data, path, [](const PathPoint& p) { return Point2{p.x, p.y}; });
}

inline double points_clearance(const MapData& data, const std::vector<Point2>& pts) {
  return polyline_clearance(data, pts, [](const Point2& p) { return p; });
}

/// True when p lies inside (or on) a passage, intersection or parking polygon.
inline bool in_passable_area(const MapData& data, Point2 p) {
  for (const AreaData& a : data.areas) {
    if (a.kind == AreaKind::kObstacle) continue;
    for (const PolygonData& poly : a.polygons) {
      if (inside_polygon(poly, p)) return true;
      // On an edge: the ray test may say either; the exact distance decides.
      bool on = false;
      for (std::size_t i = 0; i < poly.outer.size() && !on; ++i)
        on = point_to_segment(p, poly.outer[i], poly.outer[(i + 1) % poly.outer.size()]) <= 1e-9;
      if (on) return true;
    }
  }
  return false;
}

}  // namespace laneplan::test
