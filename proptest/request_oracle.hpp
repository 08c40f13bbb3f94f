// The oracle's view of a request's limits (PlanRequest::closed_lanes and
// ::blocked) for the property tests: closed lanes as a mask, blocked polygons
// with geometry written here (winding numbers, orientation tests), not the
// planner's, and a generator of random limits on a garage.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "laneplan/demo/sampling.hpp"
#include "laneplan/error.hpp"
#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"

namespace laneplan::oracle {

/// A request's closures and blocked areas as the oracle sees them: a mask of
/// closed lanes and the polygons, with geometry written here.
struct OracleLimits {
  std::vector<char> closed;  ///< per lane; empty: none closed
  std::vector<Ring> blocked;
  double radius = 0;  ///< robot_radius
};

/// Orientation of c against ab: > 0 left, < 0 right, 0 on the line.
inline double orient(Point2 a, Point2 b, Point2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

/// Winding number of the ring around p (non-zero: inside).
inline int winding(const Ring& ring, Point2 p) {
  int w = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2 a = ring[i], b = ring[(i + 1) % ring.size()];
    if (a.y <= p.y) {
      if (b.y > p.y && orient(a, b, p) > 0) ++w;
    } else if (b.y <= p.y && orient(a, b, p) < 0) {
      --w;
    }
  }
  return w;
}

inline double point_seg(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

/// Distance between segment ab and the polygon (0 when they meet or ab is inside).
inline double polygon_dist(const Ring& ring, Point2 a, Point2 b) {
  if (winding(ring, a) != 0 || winding(ring, b) != 0) return 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2 c = ring[i], d = ring[(i + 1) % ring.size()];
    const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a),
                 o4 = orient(c, d, b);
    if (((o1 > 0) != (o2 > 0)) && ((o3 > 0) != (o4 > 0)) && o1 != 0 && o2 != 0 && o3 != 0 &&
        o4 != 0)
      return 0;
    best = std::min(
        {best, point_seg(a, c, d), point_seg(b, c, d), point_seg(c, a, b), point_seg(d, a, b)});
  }
  return best;
}

inline bool clear_of_blocks(const OracleLimits& lim, Point2 a, Point2 b) {
  for (const Ring& ring : lim.blocked)
    if (polygon_dist(ring, a, b) <= lim.radius) return false;
  return true;
}

/// The map allows lane i, the request does not close it, and it stays clear.
inline bool lane_open(const Map& map, const OracleLimits& lim, LaneIndex i) {
  const Lane& l = map.lane(i);
  if (!l.usable() || (!lim.closed.empty() && lim.closed[i])) return false;
  return clear_of_blocks(lim, l.start, l.end);
}

/// A random request's limits on a garage: some lane features closed and a few
/// small star-shaped polygons, centred on lanes (so they cut routes) or anywhere
/// free (intersections included).
struct RandomLimits {
  std::vector<std::string> closed_ids;
  OracleLimits oracle;
};

/// `where`: where the centres of the polygons not put on lanes are drawn.
inline RandomLimits random_limits(const Map& map, std::uint64_t seed, SampleOptions where) {
  RandomLimits out;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0, 1);
  out.oracle.radius = map.options().robot_radius;
  // Closures: each feature with probability 0..0.2.
  const double share = 0.2 * u01(rng);
  out.oracle.closed.assign(map.lane_count(), 0);
  for (const LaneData& f : map.data().lanes) {
    if (u01(rng) >= share) continue;
    const std::string id = f.id.empty() ? "#" + std::to_string(f.feature_index) : f.id;
    out.closed_ids.push_back(id);
    for (const Lane& l : map.lanes())
      if (&map.data().lanes[l.source] == &f) out.oracle.closed[l.index] = 1;
  }
  // 0-3 polygons.
  const auto centres = sample_free_points(map, 3, seed + 1, where);
  const int n = static_cast<int>(u01(rng) * 4);
  for (int k = 0; k < n && k < static_cast<int>(centres.size()); ++k) {
    Point2 c = centres[k];
    if (u01(rng) < 0.5 && map.lane_count() > 0) {
      const Lane& l = map.lane(static_cast<LaneIndex>(u01(rng) * map.lane_count()));
      const double t = u01(rng);
      c = {l.start.x + t * (l.end.x - l.start.x), l.start.y + t * (l.end.y - l.start.y)};
    }
    const int m = 3 + static_cast<int>(u01(rng) * 5);
    std::vector<double> angles;
    for (int i = 0; i < m; ++i) angles.push_back(u01(rng) * 2 * M_PI);
    std::sort(angles.begin(), angles.end());
    Ring ring;
    for (double a : angles) {
      const double r = 0.2 + 1.3 * u01(rng);
      ring.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
    }
    try {
      validate_blocked({ring});
    } catch (const UsageError&) {
      continue;  // a sliver the generator made: not a polygon
    }
    out.oracle.blocked.push_back(ring);
  }
  return out;
}

}  // namespace laneplan::oracle
