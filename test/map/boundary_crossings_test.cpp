// Boundary crossings of the lanes with the intersection polygons (the rule is in
// src/map/boundary_crossings.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "demo_garage.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"
#include "map/boundary_crossings.hpp"
#include "map/map_impl.hpp"
#include "test_maps.hpp"

namespace laneplan {
namespace {

using test::kDemoGarage;

using detail::BoundaryCrossing;
using detail::CrossingKind;
using detail::IntersectionCrossings;
using test::area;
using test::find_lane;
using test::finish;
using test::lane;
using test::rect;

// One square intersection X (0,0)-(10,10) between two passages W and E.
//
//   y=10  +-----+----------+-----+
//         |  W  |    X     |  E  |
//         |     |          |     |
//   y=0   +-----+----------+-----+
//        x=-6  x=0       x=10   x=16
MapData square_map(std::vector<LaneData> lanes, PolygonData x = rect(0, 0, 10, 10)) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "W", rect(-6, 0, 0, 10)));
  d.areas.push_back(area(AreaKind::kIntersection, "X", std::move(x)));
  d.areas.push_back(area(AreaKind::kPassage, "E", rect(10, 0, 16, 10)));
  d.lanes = std::move(lanes);
  return finish(std::move(d));
}

const IntersectionCrossings& only(const Map& map) {
  const auto& all = detail::impl_of(map).intersections;
  EXPECT_EQ(all.size(), 1U);
  return all.front().crossings;
}

/// The crossings of every intersection, in MapData::areas order.
std::vector<IntersectionCrossings> all_crossings(const Map& map) {
  std::vector<IntersectionCrossings> out;
  for (const detail::Intersection& x : detail::impl_of(map).intersections)
    out.push_back(x.crossings);
  return out;
}

void expect_crossing(const BoundaryCrossing& c, LaneIndex lane, double t, Point2 p,
                     CrossingKind kind) {
  EXPECT_EQ(c.lane, lane);
  EXPECT_NEAR(c.t, t, 1e-12);
  EXPECT_NEAR(c.point.x, p.x, 1e-12);
  EXPECT_NEAR(c.point.y, p.y, 1e-12);
  EXPECT_EQ(c.kind, kind);
}

// Straight through at y = 5: entry at (0,5), exit at (10,5).
//
//   +-----+----------+-----+
//   | L --|---------->|---->|     L: (-5,5) -> (15,5), t = 0.25 and 0.75
//   +-----+----------+-----+
TEST(BoundaryCrossings, StraightThroughHasOneEntryAndOneExit) {
  auto map = test::build(square_map({lane("L", {{-5, 5}, {15, 5}})}));
  const IntersectionCrossings& x = only(*map);
  EXPECT_EQ(x.area, 1U);
  EXPECT_EQ(x.id, "X");
  ASSERT_EQ(x.crossings.size(), 2U);
  const LaneIndex l = find_lane(*map, "L:0");
  expect_crossing(x.crossings[0], l, 0.25, {0, 5}, CrossingKind::kEntry);
  expect_crossing(x.crossings[1], l, 0.75, {10, 5}, CrossingKind::kExit);
  EXPECT_TRUE(x.crossings[0].usable);
  EXPECT_EQ(map->stats().boundary_crossings, 2U);
}

// Against the travel direction the kinds swap; a closed lane is recorded, not usable.
TEST(BoundaryCrossings, DirectionDecidesKindAndClosedLanesAreKept) {
  auto map = test::build(square_map({lane("R", {{15, 3}, {-5, 3}}, /*closed=*/true)}));
  const IntersectionCrossings& x = only(*map);
  ASSERT_EQ(x.crossings.size(), 2U);
  const LaneIndex r = find_lane(*map, "R:0");
  expect_crossing(x.crossings[0], r, 0.25, {10, 3}, CrossingKind::kEntry);
  expect_crossing(x.crossings[1], r, 0.75, {0, 3}, CrossingKind::kExit);
  EXPECT_FALSE(x.crossings[0].usable);
  EXPECT_FALSE(x.crossings[1].usable);
}

// A passage lane ends exactly on the boundary, an intersection lane continues
// inside and ends on the boundary where another passage lane starts:
//
//        |  ^ OUT (5,10)->(5,14)
//   +----+--o-------+        o = (5,10): one exit, on OUT at t = 0
//   |       ^ T     |
//   o------>+       |        T: (0,5) -> (5,5) -> (5,10), inside
//   ^ (0,5): one entry, on IN at t = 1 (IN: (-5,5) -> (0,5))
TEST(BoundaryCrossings, LaneEndingOnBoundaryIsOneEntry) {
  auto map =
      test::build(square_map({lane("IN", {{-5, 5}, {0, 5}}), lane("T", {{0, 5}, {5, 5}, {5, 10}}),
                              lane("OUT", {{5, 10}, {5, 14}})}));
  const IntersectionCrossings& x = only(*map);
  ASSERT_EQ(x.crossings.size(), 2U);
  expect_crossing(x.crossings[0], find_lane(*map, "IN:0"), 1.0, {0, 5}, CrossingKind::kEntry);
  expect_crossing(x.crossings[1], find_lane(*map, "OUT:0"), 0.0, {5, 10}, CrossingKind::kExit);
}

// The same as one polyline: the vertex on the boundary is reported once, the
// entry on the arriving piece (t = 1), the exit on the leaving piece (t = 0).
TEST(BoundaryCrossings, PolylineVertexOnBoundaryIsDeduplicated) {
  auto map = test::build(square_map({lane("P", {{-5, 5}, {0, 5}, {5, 5}, {10, 5}, {15, 5}})}));
  const IntersectionCrossings& x = only(*map);
  ASSERT_EQ(x.crossings.size(), 2U);
  expect_crossing(x.crossings[0], find_lane(*map, "P:0"), 1.0, {0, 5}, CrossingKind::kEntry);
  expect_crossing(x.crossings[1], find_lane(*map, "P:3"), 0.0, {10, 5}, CrossingKind::kExit);
}

// Touching a corner from outside: no crossing, for one segment and for a
// polyline whose vertex is the corner.
//
//     A    |  X         A: (-5,5) -> (5,-5) touches the corner o = (0,0)
//      \   |            B: (-5,-5) -> (0,0) -> (5,-5), its vertex is o
//       \  |
//        \ o------
//       B/ \  (B comes back down to the right)
TEST(BoundaryCrossings, TangentToCornerIsNoCrossing) {
  auto map = test::build(
      square_map({lane("A", {{-5, 5}, {5, -5}}), lane("B", {{-5, -5}, {0, 0}, {5, -5}})}));
  EXPECT_TRUE(only(*map).crossings.empty());
  EXPECT_EQ(map->stats().boundary_crossings, 0U);
}

// A turning lane wholly inside: none.
TEST(BoundaryCrossings, LaneInsideOnlyHasNone) {
  auto map = test::build(square_map({lane("I", {{2, 2}, {8, 2}, {8, 8}})}));
  EXPECT_TRUE(only(*map).crossings.empty());
}

// Points on the boundary count as inside: a lane along an edge enters where it
// reaches the boundary and leaves where it departs from it.
TEST(BoundaryCrossings, AlongAnEdgeCountsAsInside) {
  auto map = test::build(square_map({lane("G", {{-5, 0}, {15, 0}})}));
  const IntersectionCrossings& x = only(*map);
  ASSERT_EQ(x.crossings.size(), 2U);
  const LaneIndex g = find_lane(*map, "G:0");
  expect_crossing(x.crossings[0], g, 0.25, {0, 0}, CrossingKind::kEntry);
  expect_crossing(x.crossings[1], g, 0.75, {10, 0}, CrossingKind::kExit);
}

// An intersection with a hole (4,4)-(6,6): the lane leaves into the hole and
// comes back.
//
//   +----------+
//   |   +--+   |
//   |-->|  |-->|-->   L: (-5,5) -> (15,5): entry 0, exit 4, entry 6, exit 10
//   |   +--+   |
//   +----------+
TEST(BoundaryCrossings, HoleBoundaryCounts) {
  PolygonData x = rect(0, 0, 10, 10);
  x.holes.push_back(rect(4, 4, 6, 6).outer);
  auto map = test::build(square_map({lane("L", {{-5, 5}, {15, 5}})}, x));
  const IntersectionCrossings& c = only(*map);
  ASSERT_EQ(c.crossings.size(), 4U);
  const LaneIndex l = find_lane(*map, "L:0");
  expect_crossing(c.crossings[0], l, 0.25, {0, 5}, CrossingKind::kEntry);
  expect_crossing(c.crossings[1], l, 0.45, {4, 5}, CrossingKind::kExit);
  expect_crossing(c.crossings[2], l, 0.55, {6, 5}, CrossingKind::kEntry);
  expect_crossing(c.crossings[3], l, 0.75, {10, 5}, CrossingKind::kExit);
}

// Through a polygon vertex (reported by two edges): one crossing each side.
TEST(BoundaryCrossings, ThroughAVertexIsOneCrossing) {
  auto map = test::build(square_map({lane("D", {{-5, -5}, {15, 15}})}));
  const IntersectionCrossings& x = only(*map);
  ASSERT_EQ(x.crossings.size(), 2U);
  const LaneIndex d = find_lane(*map, "D:0");
  expect_crossing(x.crossings[0], d, 0.25, {0, 0}, CrossingKind::kEntry);
  expect_crossing(x.crossings[1], d, 0.75, {10, 10}, CrossingKind::kExit);
}

// A polyline that comes to an edge at a vertex and turns back out: no crossing.
TEST(BoundaryCrossings, PolylineTouchingAtAVertexIsNoCrossing) {
  auto map = test::build(square_map({lane("V", {{-5, 5}, {0, 5}, {-5, 8}})}));
  EXPECT_TRUE(only(*map).crossings.empty());
}

// A closed polyline (last vertex = first) touching an edge at its closing
// vertex (0,5) from outside, (0,5)->(-5,8)->(-5,2)->(0,5): no crossing. The same loop starting on
// the boundary and going inside: one exit at (5,10) on the piece (5,5)->(5,12), one entry at the
// closing vertex, on the last piece (t = 1).
//
//   (-3,12) +<------+ (5,12)
//           |   ____|____ y=10
//           v  |    ^   X
//    (-3,5) +->o--->+ (5,5)
//             (0,5)
TEST(BoundaryCrossings, ClosedPolylineWrapsAround) {
  auto touch = test::build(square_map({lane("C", {{0, 5}, {-5, 8}, {-5, 2}, {0, 5}})}));
  EXPECT_TRUE(only(*touch).crossings.empty());
  auto loop =
      test::build(square_map({lane("C", {{0, 5}, {5, 5}, {5, 12}, {-3, 12}, {-3, 5}, {0, 5}})}));
  const IntersectionCrossings& x = only(*loop);
  ASSERT_EQ(x.crossings.size(), 2U);
  expect_crossing(x.crossings[0], find_lane(*loop, "C:1"), 5.0 / 7.0, {5, 10}, CrossingKind::kExit);
  expect_crossing(x.crossings[1], find_lane(*loop, "C:4"), 1.0, {0, 5}, CrossingKind::kEntry);
}

// Two squares of one MultiPolygon sharing the edge x = 5: crossing the shared
// edge stays inside, so only the outer boundary counts.
TEST(BoundaryCrossings, SharedEdgeOfAMultiPolygonIsNoCrossing) {
  MapData d = square_map({lane("L", {{-5, 5}, {15, 5}})}, rect(0, 0, 5, 10));
  d.areas[1].polygons.push_back(rect(5, 0, 10, 10));
  auto map = test::build(d);
  const IntersectionCrossings& x = only(*map);
  ASSERT_EQ(x.crossings.size(), 2U);
  const LaneIndex l = find_lane(*map, "L:0");
  expect_crossing(x.crossings[0], l, 0.25, {0, 5}, CrossingKind::kEntry);
  expect_crossing(x.crossings[1], l, 0.75, {10, 5}, CrossingKind::kExit);
}

/// Distance from p to the boundary of the rectangle (x0,y0)-(x1,y1).
double rect_boundary_distance(Point2 p, double x0, double y0, double x1, double y1) {
  const double cx = std::clamp(p.x, x0, x1), cy = std::clamp(p.y, y0, y1);
  if (cx != p.x || cy != p.y) return std::hypot(p.x - cx, p.y - cy);  // outside
  return std::min({p.x - x0, x1 - p.x, p.y - y0, y1 - p.y});
}

bool inside_square_with_hole(Point2 p) {
  const bool in_outer = p.x >= 0 && p.x <= 10 && p.y >= 0 && p.y <= 10;
  const bool in_hole = p.x > 4 && p.x < 6 && p.y > 4 && p.y < 6;
  return in_outer && !in_hole;
}

// Random polylines on integer points (many exact touches of corners, edges and
// vertices): along each polyline the kinds alternate, the first is an exit iff
// the polyline starts inside (boundary included), the last an entry iff it ends
// inside (for an open polyline), and every crossing lies on the boundary.
TEST(BoundaryCrossings, RandomPolylinesAlternate) {
  PolygonData x = rect(0, 0, 10, 10);
  x.holes.push_back(rect(4, 4, 6, 6).outer);
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> coord(-3, 13);
  std::uniform_int_distribution<int> count(2, 5);
  std::vector<LaneData> lanes;
  for (int i = 0; i < 300; ++i) {
    LaneData l = lane("R" + std::to_string(i), {});
    const int n = count(rng);
    while (static_cast<int>(l.points.size()) < n) {
      const Point2 p{static_cast<double>(coord(rng)), static_cast<double>(coord(rng))};
      if (l.points.empty() || l.points.back() != p) l.points.push_back(p);
    }
    lanes.push_back(l);
  }
  auto map = test::build(square_map(lanes, x));
  const IntersectionCrossings& c = only(*map);
  std::map<std::size_t, std::vector<const BoundaryCrossing*>> by_source;
  for (const BoundaryCrossing& b : c.crossings) {
    by_source[map->lane(b.lane).source].push_back(&b);
    const Point2 p = b.point;
    const double d =
        std::min(rect_boundary_distance(p, 0, 0, 10, 10), rect_boundary_distance(p, 4, 4, 6, 6));
    EXPECT_LT(d, 1e-9) << p.x << "," << p.y;
  }
  EXPECT_GT(c.crossings.size(), 200U);
  for (std::size_t s = 0; s < lanes.size(); ++s) {
    SCOPED_TRACE(lanes[s].id);
    const auto it = by_source.find(s);
    const std::vector<const BoundaryCrossing*> v =
        it == by_source.end() ? std::vector<const BoundaryCrossing*>{} : it->second;
    for (std::size_t k = 1; k < v.size(); ++k) EXPECT_NE(v[k]->kind, v[k - 1]->kind);
    const bool start_in = inside_square_with_hole(lanes[s].points.front());
    const bool end_in = inside_square_with_hole(lanes[s].points.back());
    if (lanes[s].points.front() == lanes[s].points.back()) {
      EXPECT_EQ(v.size() % 2, 0U);  // closed: the ends are one vertex
    } else if (v.empty()) {
      EXPECT_EQ(start_in, end_in);
    } else {
      EXPECT_EQ(v.front()->kind, start_in ? CrossingKind::kExit : CrossingKind::kEntry);
      EXPECT_EQ(v.back()->kind, end_in ? CrossingKind::kEntry : CrossingKind::kExit);
    }
  }
}

// --- the demo garage ---------------------------------------------------------

std::size_t arms(const std::string& id) {
  // X-<long>-<cross>, 4 long passages and 3 cross passages.
  const int i = id[2] - '0', j = id[4] - '0';
  const bool edge_i = i == 1 || i == 4, edge_j = j == 1 || j == 3;
  return 4 - (edge_i ? 1 : 0) - (edge_j ? 1 : 0);
}

TEST(BoundaryCrossingsGarage, EveryArmHasOneEntryAndOneExit) {
  auto map = Map::build(io::load_map(kDemoGarage));
  const auto all = all_crossings(*map);
  ASSERT_EQ(all.size(), 12U);
  std::size_t total = 0;
  for (const IntersectionCrossings& x : all) {
    SCOPED_TRACE(x.id);
    ASSERT_EQ(x.id.size(), 5U);
    EXPECT_EQ(map->data().areas[x.area].id, x.id);
    EXPECT_EQ(x.count(CrossingKind::kEntry), arms(x.id));
    EXPECT_EQ(x.count(CrossingKind::kExit), arms(x.id));
    for (const BoundaryCrossing& c : x.crossings) {
      // Passage lanes end (entry) or start (exit) on the boundary.
      const Lane& l = map->lane(c.lane);
      EXPECT_EQ(c.t, c.kind == CrossingKind::kEntry ? 1.0 : 0.0) << l.name;
      EXPECT_TRUE(c.usable);
      EXPECT_EQ(l.name.rfind("X-", 0), std::string::npos) << l.name;  // not a turn lane
    }
    total += x.crossings.size();
  }
  EXPECT_EQ(total, 2U * (2 * 4 + 6 * 3 + 4 * 2));
  EXPECT_EQ(map->stats().boundary_crossings, total);
  std::size_t four = 0;
  for (const IntersectionCrossings& x : all) four += arms(x.id) == 4 ? 1 : 0;
  EXPECT_EQ(four, 2U);
}

using PointKinds = std::vector<std::tuple<double, double, CrossingKind>>;

std::map<std::string, PointKinds> point_kinds(const Map& map) {
  std::map<std::string, PointKinds> out;
  for (const IntersectionCrossings& x : all_crossings(map)) {
    PointKinds& v = out[x.id];
    for (const BoundaryCrossing& c : x.crossings) v.emplace_back(c.point.x, c.point.y, c.kind);
    std::sort(v.begin(), v.end());
  }
  return out;
}

TEST(BoundaryCrossingsGarage, FeatureOrderDoesNotMatter) {
  const MapData data = io::load_map(kDemoGarage);
  const auto expected = point_kinds(*Map::build(data));
  MapData shuffled = data;
  std::mt19937 rng(7);
  std::shuffle(shuffled.areas.begin(), shuffled.areas.end(), rng);
  std::shuffle(shuffled.lanes.begin(), shuffled.lanes.end(), rng);
  const auto got = point_kinds(*Map::build(shuffled));
  EXPECT_EQ(got, expected);
}

}  // namespace
}  // namespace laneplan
