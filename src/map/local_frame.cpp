#include "map/local_frame.hpp"

#include <algorithm>
#include <cmath>

namespace laneplan::detail {

namespace {

/// The bounds of every coordinate the data holds.
Bounds2 data_bounds(const MapData& data) {
  Bounds2 b;
  for (const AreaData& a : data.areas)
    for (const PolygonData& poly : a.polygons) {
      for (const Point2& p : poly.outer) b.extend(p);
      for (const Ring& h : poly.holes)
        for (const Point2& p : h) b.extend(p);
    }
  for (const LaneData& l : data.lanes)
    for (const Point2& p : l.points) b.extend(p);
  if (data.occupancy) {
    const GridFrame& o = data.occupancy->frame;
    b.extend(o.origin);
    b.extend({o.origin.x + o.width * o.resolution, o.origin.y + o.height * o.resolution});
  }
  return b;
}

}  // namespace

Point2 moved(Point2 p, Point2 by) { return {p.x + by.x, p.y + by.y}; }

void move(Ring& ring, Point2 by) {
  for (Point2& p : ring) p = moved(p, by);
}

Point2 frame_offset(const MapData& data) {
  const Bounds2 b = data_bounds(data);
  if (b.empty()) return {0.0, 0.0};
  const double reach =
      std::max({std::abs(b.min_x), std::abs(b.max_x), std::abs(b.min_y), std::abs(b.max_y)});
  if (!std::isfinite(reach) || reach <= kLocalFrameReach) return {0.0, 0.0};
  const auto km = [](double lo, double hi) { return std::round((lo / 2 + hi / 2) / 1000) * 1000; };
  return {km(b.min_x, b.max_x), km(b.min_y, b.max_y)};
}

MapData moved(MapData data, Point2 by) {
  for (AreaData& a : data.areas)
    for (PolygonData& poly : a.polygons) {
      move(poly.outer, by);
      for (Ring& h : poly.holes) move(h, by);
    }
  for (LaneData& l : data.lanes) move(l.points, by);
  if (data.occupancy) data.occupancy->frame.origin = moved(data.occupancy->frame.origin, by);
  return data;
}

Bounds2 moved(Bounds2 b, Point2 by) {
  if (b.empty()) return b;
  return {b.min_x + by.x, b.min_y + by.y, b.max_x + by.x, b.max_y + by.y};
}

}  // namespace laneplan::detail
