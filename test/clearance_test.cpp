// Exact clearance (docs/design.md §3.15): on the demo garage turned by 30° (its
// raster no longer along the polygons' edges), no swath of an area sweep comes
// closer than robot_radius to an obstacle polygon. Distances by the test's own
// code, to every obstacle edge. (Without the grown obstacles, swaths of 12 parking
// areas came to 0.325 m of a pillar for a radius of 0.35 m.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "cover/area_sweep.hpp"
#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/transform.hpp"
#include "laneplan/map.hpp"

namespace laneplan {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSlack = 1e-5;  // the documented geometry tolerance

double point_to_segment(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

/// Distance from segment pq to the obstacle polygons' edges (those within 1 m;
/// +inf beyond), sampled along pq every 2 mm, exact to each edge from each sample.
double clearance(const MapData& data, Point2 p, Point2 q) {
  double best = std::numeric_limits<double>::infinity();
  const int n = std::max(1, static_cast<int>(std::hypot(q.x - p.x, q.y - p.y) / 0.002));
  for (const AreaData& a : data.areas) {
    if (a.kind != AreaKind::kObstacle) continue;
    for (const PolygonData& poly : a.polygons)
      for (std::size_t i = 0; i < poly.outer.size(); ++i) {
        const Point2 e0 = poly.outer[i], e1 = poly.outer[(i + 1) % poly.outer.size()];
        // Edges whose box is over 1 m from the segment's cannot be the nearest
        // within the radius: skipped, for speed.
        if (std::min(e0.x, e1.x) > std::max(p.x, q.x) + 1 ||
            std::max(e0.x, e1.x) < std::min(p.x, q.x) - 1 ||
            std::min(e0.y, e1.y) > std::max(p.y, q.y) + 1 ||
            std::max(e0.y, e1.y) < std::min(p.y, q.y) - 1)
          continue;
        for (int k = 0; k <= n; ++k) {
          const double t = static_cast<double>(k) / n;
          best = std::min(best,
                          point_to_segment({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)}, e0, e1));
        }
      }
  }
  return best;
}

std::shared_ptr<const Map> turned_demo(double degrees) {
  GarageSpec spec;
  spec.occupancy_resolution = 0.0;
  RigidMotion m;
  m.angle = degrees * kPi / 180;
  return Map::build(transformed(generate_garage(spec), m));
}

TEST(Clearance, SweepsOfATurnedGarageKeepTheRadius) {
  const auto map = turned_demo(30);
  const double r = map->options().robot_radius;
  cover::SweepParams params;
  params.width = 0.7;
  int swept = 0;
  for (std::size_t a = 0; a < map->data().areas.size(); ++a) {
    if (map->data().areas[a].kind != AreaKind::kParking) continue;
    const cover::AreaSweep s = cover::sweep_area(*map, a, params);
    ++swept;
    // The swaths; the joins between them (grid moves over the raster's cells)
    // are not yet exact (docs/design.md §3.15, "Still open").
    for (const std::vector<Point2>& swath : s.swaths)
      for (std::size_t k = 1; k < swath.size(); ++k)
        EXPECT_GE(clearance(map->data(), swath[k - 1], swath[k]), r - kSlack)
            << map->data().areas[a].id << " swath point " << k;
  }
  EXPECT_GT(swept, 10);
}

}  // namespace
}  // namespace laneplan
