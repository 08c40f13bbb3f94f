// Road network: Eq. (2) connections and Alg. 1 reverse lanes, with every
// correction of docs/design.md §3, on hand-drawn maps.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "laneplan/error.hpp"
#include "test_maps.hpp"

namespace laneplan {
namespace {

using test::area;
using test::build;
using test::find_lane;
using test::finish;
using test::lane;
using test::rect;

std::vector<std::string> names(const Map& map, const std::vector<LaneIndex>& v) {
  std::vector<std::string> out;
  for (LaneIndex i : v) out.push_back(map.lane(i).name);
  std::sort(out.begin(), out.end());
  return out;
}

MapData two_lanes(std::initializer_list<Point2> a, std::initializer_list<Point2> b) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-20, -20, 40, 40)));
  d.lanes.push_back(lane("A", a));
  d.lanes.push_back(lane("B", b));
  return finish(std::move(d));
}

TEST(RoadNetwork, PolylineGivesTwoNodeLanesConnectedInOrder) {
  auto map = build(test::loop_map());
  ASSERT_EQ(map->lane_count(), 9u);
  for (LaneIndex i = 0; i + 1 < 9; ++i) {
    EXPECT_TRUE(std::count(map->successors(i).begin(), map->successors(i).end(), i + 1))
        << "piece " << i << " must connect to piece " << i + 1;
  }
  // The closing piece (3,2)->(10,2) meets the first (10,2)->(17,2) by Eq. (2).
  EXPECT_EQ(map->successors(8), std::vector<LaneIndex>{0});
  EXPECT_EQ(map->predecessors(0), std::vector<LaneIndex>{8});
  EXPECT_EQ(map->stats().connections, 9u);
}

//   A: (0,0) ---> (10,0)     B: (10.3, 0.1) ---> (20, 0.1)   gap 0.316 < 0.5, angle 0
//   C: (10.3,0) ---> (10.3,10)                                angle 90 > 30: no link
TEST(RoadNetwork, Eq2UsesDistanceAndAngleThresholds) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-1, -1, 21, 11)));
  d.lanes.push_back(lane("A", {{0, 0}, {10, 0}}));
  d.lanes.push_back(lane("B", {{10.3, 0.1}, {20, 0.1}}));
  d.lanes.push_back(lane("C", {{10.3, 0}, {10.3, 10}}));
  d.lanes.push_back(lane("D", {{10.6, 0}, {20, 0.5}}));  // gap 0.6 > 0.5: no link
  auto map = build(finish(d));
  EXPECT_EQ(names(*map, map->successors(find_lane(*map, "A:0"))), std::vector<std::string>{"B:0"});
  MapOptions wide;
  wide.connect_angle_deg = 91;
  wide.connect_distance = 0.7;
  auto map2 = build(finish(d), wide);
  EXPECT_EQ(names(*map2, map2->successors(find_lane(*map2, "A:0"))),
            (std::vector<std::string>{"B:0", "C:0", "D:0"}));
}

// Angles are compared modulo 2 pi: headings 179 deg and -179 deg differ by 2 deg.
TEST(RoadNetwork, Eq2ComparesAnglesModulo2Pi) {
  const double a = 179.0 * M_PI / 180, b = -179.0 * M_PI / 180;
  auto map = build(
      two_lanes({{10, 0}, {10 + 10 * std::cos(a), 10 * std::sin(a)}},
                {{10 + 10 * std::cos(a), 10 * std::sin(a)},
                 {10 + 10 * std::cos(a) + 10 * std::cos(b), 10 * std::sin(a) + 10 * std::sin(b)}}));
  EXPECT_EQ(map->successors(0), std::vector<LaneIndex>{1});
}

//   B: (10,3) <--------- (0,3)
//   A: (0,0)  ---------> (10,0)
// Equal extent: each node projects exactly onto the other lane's end. With the
// paper's strict test they are never paired; the closed interval pairs them.
TEST(RoadNetwork, ReverseOfEqualExtentLanesUsesClosedInterval) {
  auto map = build(two_lanes({{0, 0}, {10, 0}}, {{10, 3}, {0, 3}}));
  EXPECT_EQ(map->reverse_lanes(0), std::vector<LaneIndex>{1});
  EXPECT_EQ(map->reverse_lanes(1), std::vector<LaneIndex>{0});
  EXPECT_EQ(map->stats().reverse_pairs, 1u);
}

// The paper's final test `id > 0` drops lane 0; ours keeps it. Lane 0 is B here,
// and it is found as the reverse of A (lane 1) from A's nodes.
TEST(RoadNetwork, ReverseKeepsLaneZero) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-5, -5, 15, 10)));
  d.lanes.push_back(lane("B", {{12, 3}, {-2, 3}}));  // index 0, longer than A
  d.lanes.push_back(lane("A", {{0, 0}, {10, 0}}));
  auto map = build(finish(d));
  EXPECT_EQ(map->reverse_lanes(1), std::vector<LaneIndex>{0});
  EXPECT_EQ(map->reverse_lanes(0), std::vector<LaneIndex>{1});
}

// The cross product is signed: with signed d the most negative one (a lane on
// the left) would win; with |d| the nearer lane on the right does.
//   M: (0,5)  -------> (10,5)     L's own reverse lane (1 m away)
//   L: (10,4) <------- (0,4)      d = -4 from A's nodes
//   A: (0,0)  -------> (10,0)
//   R: (10,-2) <------ (0,-2)     d = +2
TEST(RoadNetwork, ReverseUsesAbsoluteDistance) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-5, -5, 15, 10)));
  d.lanes.push_back(lane("A", {{0, 0}, {10, 0}}));
  d.lanes.push_back(lane("L", {{10, 4}, {0, 4}}));
  d.lanes.push_back(lane("R", {{10, -2}, {0, -2}}));
  d.lanes.push_back(lane("M", {{0, 5}, {10, 5}}));
  auto map = build(finish(d));
  EXPECT_EQ(names(*map, map->reverse_lanes(0)), std::vector<std::string>{"R:0"});
  EXPECT_EQ(names(*map, map->reverse_lanes(1)), std::vector<std::string>{"M:0"});
}

// Delta theta is normalised to [0, pi]: headings 10 deg and -170 deg are opposite
// (raw difference 180 deg), headings 170 deg and -170 deg are not (20 deg apart).
TEST(RoadNetwork, ReverseNormalisesAngleDifference) {
  auto dir = [](double deg, double len) {
    return Point2{len * std::cos(deg * M_PI / 180), len * std::sin(deg * M_PI / 180)};
  };
  const Point2 a1 = dir(10, 10), b0 = {a1.x, a1.y + 3},
               b1 = {b0.x + dir(-170, 10).x, b0.y + dir(-170, 10).y};
  auto opposite = build(two_lanes({{0, 0}, a1}, {b0, b1}));
  EXPECT_EQ(opposite->reverse_lanes(0), std::vector<LaneIndex>{1});

  const Point2 c1 = dir(170, 10), d0 = {0, 3}, d1 = {dir(-170, 10).x, 3 + dir(-170, 10).y};
  auto same = build(two_lanes({{0, 0}, c1}, {d0, d1}));
  EXPECT_TRUE(same->reverse_lanes(0).empty());
}

// A lane that intersects L_i, or that connects to it, is never its reverse lane.
//   P: (10,3) <----------- (0,3)                 |d| = 3
//   A: (0,0) -------------> (10,0)
//   X: (11,0.5) -> (-1,-0.5) crosses A, opposite, |d| < 0.1: excluded.
TEST(RoadNetwork, ReverseExcludesIntersectingLanes) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-5, -5, 15, 10)));
  d.lanes.push_back(lane("A", {{0, 0}, {10, 0}}));
  d.lanes.push_back(lane("X", {{11, 0.5}, {-1, -0.5}}));
  d.lanes.push_back(lane("P", {{10, 3}, {0, 3}}));
  auto map = build(finish(d));
  EXPECT_EQ(names(*map, map->reverse_lanes(0)), std::vector<std::string>{"P:0"});
}

// Ties keep every tied lane: the passage lane S ends where the intersection lane
// T begins, both 3 m from A's node (10,0). Both are reverse lanes of A, in any
// feature order.
//   T: (14,3) <-- (10,3)   S: (10,3) <-- (0,3)      (S then T, westbound)
//   A: (0,0) ---------> (10,0)
TEST(RoadNetwork, ReverseTiesKeepEveryTiedLaneInAnyOrder) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-5, -5, 20, 10)));
  d.lanes.push_back(lane("A", {{0, 0}, {10, 0}}));
  d.lanes.push_back(lane("S", {{10, 3}, {0, 3}}));
  d.lanes.push_back(lane("T", {{14, 3}, {10, 3}}));
  std::mt19937 rng(7);
  for (int round = 0; round < 6; ++round) {
    MapData shuffled = d;
    std::shuffle(shuffled.lanes.begin(), shuffled.lanes.end(), rng);
    auto map = build(finish(shuffled));
    const LaneIndex a = find_lane(*map, "A:0");
    EXPECT_EQ(names(*map, map->reverse_lanes(a)), (std::vector<std::string>{"S:0", "T:0"}));
  }
}

TEST(RoadNetwork, ReverseRespectsThresholds) {
  MapOptions o;
  o.reverse_distance = 2.5;  // the lanes are 3 m apart
  auto map = build(two_lanes({{0, 0}, {10, 0}}, {{10, 3}, {0, 3}}), o);
  EXPECT_TRUE(map->reverse_lanes(0).empty());
}

TEST(RoadNetwork, ClosestLanesKeepsTiesAndIsExact) {
  // (5, 1.5) is 1.5 m from A and from S; T is farther.
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-5, -5, 20, 10)));
  d.lanes.push_back(lane("A", {{0, 0}, {10, 0}}));
  d.lanes.push_back(lane("S", {{10, 3}, {0, 3}}));
  d.lanes.push_back(lane("T", {{14, 3}, {10, 3}}));
  auto map = build(finish(d));
  auto c = map->closest_lanes({5, 1.5});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_DOUBLE_EQ(c[0].distance, 1.5);
  EXPECT_DOUBLE_EQ(c[1].distance, 1.5);
  auto n = map->nearest_lanes({5, 1.5}, 3);
  ASSERT_EQ(n.size(), 3u);
  EXPECT_EQ(map->lane(n[2].lane).name, "T:0");
  EXPECT_NEAR(map->distance_to_network({12, 5}), 2.0, 1e-12);
}

TEST(RoadNetwork, ClosedAndBlockedLanesAreNotTravelled) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-5, -5, 20, 10)));
  d.areas.push_back(area(AreaKind::kObstacle, "pillar", rect(4.8, 2.8, 5.2, 3.2)));
  d.lanes.push_back(lane("A", {{0, 0}, {10, 0}}, /*closed=*/true));
  d.lanes.push_back(lane("S", {{10, 3}, {0, 3}}));  // passes through the pillar
  auto map = build(finish(d));
  EXPECT_FALSE(map->lane(0).usable());
  EXPECT_TRUE(map->lane(0).closed);
  EXPECT_TRUE(map->lane(1).blocked);
  EXPECT_EQ(map->stats().closed_lanes, 1u);
  EXPECT_EQ(map->stats().blocked_lanes, 1u);
}

TEST(RoadNetwork, LaneWithOneDistinctVertexIsRefused) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-5, -5, 20, 10)));
  d.lanes.push_back(lane("dot", {{1, 1}, {1, 1.0000001}}));
  try {
    build(finish(d));
    FAIL() << "expected MapError";
  } catch (const MapError& e) {
    EXPECT_EQ(e.file(), "test.geojson");
    EXPECT_EQ(e.feature_id(), "dot");
    EXPECT_NE(std::string(e.what()).find("fewer than 2 distinct vertices"), std::string::npos);
  }
}

}  // namespace
}  // namespace laneplan
