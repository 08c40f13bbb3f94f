#include "laneplan/demo/transform.hpp"

#include <cmath>

#include "laneplan/error.hpp"

namespace laneplan {

Point2 RigidMotion::apply(Point2 p) const {
  const double x = mirror ? -p.x : p.x;
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * x - s * p.y + shift.x, s * x + c * p.y + shift.y};
}

Pose2 RigidMotion::apply(const Pose2& p) const {
  const Point2 q = apply(Point2{p.x, p.y});
  const double theta = (mirror ? 3.14159265358979323846 - p.theta : p.theta) + angle;
  return {q.x, q.y, std::remainder(theta, 2 * 3.14159265358979323846)};
}

namespace {

void move_ring(Ring& ring, const RigidMotion& m) {
  for (Point2& p : ring) p = m.apply(p);
}

}  // namespace

MapData transformed(const MapData& data, const RigidMotion& m) {
  if (data.occupancy)
    throw UsageError("transformed: the map has an occupancy image (" + data.occupancy->file +
                     "), which a rigid motion cannot move without resampling");
  MapData out = data;
  for (LaneData& l : out.lanes)
    for (Point2& p : l.points) p = m.apply(p);
  for (AreaData& a : out.areas) {
    for (PolygonData& poly : a.polygons) {
      move_ring(poly.outer, m);
      for (Ring& h : poly.holes) move_ring(h, m);
    }
  }
  return out;
}

PlanRequest transformed(const PlanRequest& request, const RigidMotion& m) {
  PlanRequest out = request;
  out.start = m.apply(request.start);
  out.goal = m.apply(request.goal);
  for (Pose2& v : out.via) v = m.apply(v);
  for (Ring& r : out.blocked) move_ring(r, m);
  return out;
}

}  // namespace laneplan
