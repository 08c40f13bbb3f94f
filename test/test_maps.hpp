// Small hand-drawn maps for unit tests, built in code.
#pragma once

#include <initializer_list>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "laneplan/map.hpp"
#include "laneplan/map_data.hpp"

namespace laneplan::test {

inline PolygonData rect(double x0, double y0, double x1, double y1) {
  return PolygonData{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}};
}

inline AreaData area(AreaKind kind, std::string id, PolygonData poly) {
  AreaData a;
  a.kind = kind;
  a.id = std::move(id);
  a.polygons.push_back(std::move(poly));
  return a;
}

/// With an explicit feature index (for maps not numbered by finish()).
inline AreaData area(AreaKind kind, std::string id, long feature_index, PolygonData poly) {
  AreaData a = area(kind, std::move(id), std::move(poly));
  a.feature_index = feature_index;
  return a;
}

inline constexpr double kPi = 3.14159265358979323846;

inline LaneData lane(std::string id, std::initializer_list<Point2> pts, bool closed = false) {
  LaneData l;
  l.id = std::move(id);
  l.points = pts;
  l.closed = closed;
  return l;
}

/// A lane with its feature index set, as a loader would number it.
inline LaneData lane(std::string id, long feature_index, std::vector<Point2> points,
                     bool closed = false) {
  LaneData l;
  l.id = std::move(id);
  l.feature_index = feature_index;
  l.points = std::move(points);
  l.closed = closed;
  return l;
}

/// Numbers features in order (feature_index) and names the file "test.geojson".
inline MapData finish(MapData d) {
  long i = 0;
  for (auto& a : d.areas) a.feature_index = i++;
  for (auto& l : d.lanes) l.feature_index = i++;
  d.semantic_file = "test.geojson";
  return d;
}

/// A loop road in one passage of 20 m x 10 m, with chamfered corners.
///
///   y=10 +--------------------------------------+
///        |    (3,8) <---------------- (17,8)    |
///        |  (2,7)/                       \(18,7) |
///        |     |                           ^     |
///        |     v                           |     |
///        |  (2,3)\                       /(18,3) |
///        |    (3,2) ---->(10,2)-----> (17,2)    |
///   y=0  +--------------------------------------+
///        x=0                                  x=20
///
/// One lane feature "loop" from (10,2) round to (10,2), counter-clockwise.
inline MapData loop_map() {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(0, 0, 20, 10)));
  d.lanes.push_back(
      lane("loop",
           {{10, 2}, {17, 2}, {18, 3}, {18, 7}, {17, 8}, {3, 8}, {2, 7}, {2, 3}, {3, 2}, {10, 2}}));
  return finish(std::move(d));
}

inline std::shared_ptr<const Map> build(MapData d, MapOptions o = {}) {
  return Map::build(std::move(d), o);
}

/// The lane index whose name is `name` ("id:piece"), or kNoLane.
inline LaneIndex find_lane(const Map& map, const std::string& name) {
  for (const Lane& l : map.lanes())
    if (l.name == name) return l.index;
  return kNoLane;
}

/// A square of four lanes in one passage strip (corners joined) and a lane inside
/// it that leads nowhere: a tour of 80 m and one unreachable lane, "dead:0".
inline std::shared_ptr<const Map> square_with_dead_end() {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(0, 0, 40, 20)));
  d.lanes.push_back(lane("a", {{5, 5}, {35, 5}}));
  d.lanes.push_back(lane("b", {{35, 5}, {35, 15}}));
  d.lanes.push_back(lane("c", {{35, 15}, {5, 15}}));
  d.lanes.push_back(lane("d", {{5, 15}, {5, 5}}));
  d.lanes.push_back(lane("dead", {{20, 8}, {20, 12}}));
  MapOptions o;
  o.connect_angle_deg = 95;  // the square's corners connect
  return build(finish(std::move(d)), o);
}

}  // namespace laneplan::test
