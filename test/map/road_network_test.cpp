// Road network: Eq. (2) connections and Alg. 1 reverse lanes, with every
// correction of docs/design.md §3, on hand-drawn maps.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <boost/range/iterator_range.hpp>

#include "laneplan/error.hpp"
#include "map/lane_graph.hpp"
#include "map/map_impl.hpp"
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

// --- connections by nodes (properties.from / to) -----------------------------------

LaneData node_lane(std::string id, std::initializer_list<Point2> pts, std::string from,
                   std::string to) {
  LaneData l = lane(std::move(id), pts);
  l.from = std::move(from);
  l.to = std::move(to);
  return l;
}

//   B (90 deg), C (135 deg) and D (3.6 m away) start at node n1, where A ends;
//   E continues A by Eq. (2) only (0.1 m, 0 deg). A pillar sits between A's end
//   and D's start.
//
//        C        B
//         \       |          D: (12,3) ---> (20,3)
//          \      |   [pillar at (11, 1.5)]
//   A: (0,0) ---> (10,0)     E: (10,0.1) ---> (20,0.1)
MapData node_map(bool pillar) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-5, -5, 25, 15)));
  if (pillar) d.areas.push_back(area(AreaKind::kObstacle, "pillar", rect(10.8, 1.3, 11.2, 1.7)));
  d.lanes.push_back(node_lane("A", {{0, 0}, {10, 0}}, "n0", "n1"));
  d.lanes.push_back(node_lane("B", {{10, 0}, {10, 10}}, "n1", "n2"));
  d.lanes.push_back(node_lane("C", {{10, 0}, {3, 7}}, "n1", "n3"));
  d.lanes.push_back(node_lane("D", {{12, 3}, {20, 3}}, "n1", "n4"));
  d.lanes.push_back(node_lane("E", {{10, 0.1}, {20, 0.1}}, "n5", "n6"));
  return finish(std::move(d));
}

MapOptions connect_by(ConnectMode mode) {
  MapOptions o;
  o.connect = mode;
  return o;
}

TEST(RoadNetwork, ConnectModesChooseGeometryNodesOrBoth) {
  const auto geometry = build(node_map(false));
  EXPECT_EQ(geometry->options().connect, ConnectMode::kGeometry);  // the default
  EXPECT_EQ(names(*geometry, geometry->successors(find_lane(*geometry, "A:0"))),
            std::vector<std::string>{"E:0"});
  const auto nodes = build(node_map(false), connect_by(ConnectMode::kNodes));
  EXPECT_EQ(names(*nodes, nodes->successors(find_lane(*nodes, "A:0"))),
            (std::vector<std::string>{"B:0", "C:0", "D:0"}));
  EXPECT_EQ(names(*nodes, nodes->predecessors(find_lane(*nodes, "C:0"))),
            std::vector<std::string>{"A:0"});
  EXPECT_TRUE(nodes->predecessors(find_lane(*nodes, "E:0")).empty());
  const auto both = build(node_map(false), connect_by(ConnectMode::kBoth));
  EXPECT_EQ(names(*both, both->successors(find_lane(*both, "A:0"))),
            (std::vector<std::string>{"B:0", "C:0", "D:0", "E:0"}));
  EXPECT_EQ(both->stats().connections, 4u);
}

// A node connection is a gap edge of the gap's length (0 where the points
// coincide), and like an Eq. (2) gap it is left out when the gap crosses an obstacle.
TEST(RoadNetwork, NodeConnectionsAreObstacleCheckedGapEdges) {
  for (const bool pillar : {false, true}) {
    const auto map = build(node_map(pillar), connect_by(ConnectMode::kNodes));
    const detail::RoadNetwork& net = *detail::impl_of(*map).network;
    const detail::LaneGraph& g = net.graph();
    const LaneIndex a = find_lane(*map, "A:0");
    std::vector<std::pair<std::string, double>> gaps;
    for (const auto e : boost::make_iterator_range(boost::out_edges(detail::end_vertex(a), g))) {
      EXPECT_EQ(g[e].kind, detail::EdgeKind::kGap);
      gaps.emplace_back(map->lane(detail::lane_of(boost::target(e, g))).name, g[e].weight);
    }
    std::sort(gaps.begin(), gaps.end());
    ASSERT_EQ(gaps.size(), pillar ? 2u : 3u) << "pillar " << pillar;
    EXPECT_EQ(gaps[0].first, "B:0");
    EXPECT_EQ(gaps[0].second, 0.0);
    EXPECT_EQ(gaps[1].first, "C:0");
    EXPECT_EQ(gaps[1].second, 0.0);
    if (!pillar) {
      EXPECT_EQ(gaps[2].first, "D:0");
      EXPECT_NEAR(gaps[2].second, std::sqrt(13.0), 1e-12);
    }
    // The connection itself stays (validate sees it), only the edge goes.
    EXPECT_EQ(map->successors(a).size(), 3u);
  }
}

// A feature's last piece leads into the first piece of the next; pieces stay chained.
TEST(RoadNetwork, NodesJoinLastPieceToFirstPieceAndKeepPiecesChained) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-5, -5, 25, 25)));
  d.lanes.push_back(node_lane("A", {{0, 0}, {5, 0}, {10, 0}}, "1", "2"));
  d.lanes.push_back(node_lane("B", {{10, 0}, {10, 5}, {5, 10}}, "2", "1"));
  const auto map = build(finish(d), connect_by(ConnectMode::kNodes));
  EXPECT_EQ(names(*map, map->successors(find_lane(*map, "A:0"))), std::vector<std::string>{"A:1"});
  EXPECT_EQ(names(*map, map->successors(find_lane(*map, "A:1"))), std::vector<std::string>{"B:0"});
  EXPECT_EQ(names(*map, map->successors(find_lane(*map, "B:0"))), std::vector<std::string>{"B:1"});
  // B ends 11 m away from A's start at 135 deg: joined anyway.
  EXPECT_EQ(names(*map, map->successors(find_lane(*map, "B:1"))), std::vector<std::string>{"A:0"});
}

TEST(RoadNetwork, NodesModeRefusesALaneWithoutFromOrTo) {
  for (const bool no_from : {true, false}) {
    MapData d = node_map(false);
    (no_from ? d.lanes[2].from : d.lanes[2].to).clear();
    EXPECT_NO_THROW(build(d));  // geometry ignores the nodes
    EXPECT_NO_THROW(build(d, connect_by(ConnectMode::kBoth)));
    try {
      build(d, connect_by(ConnectMode::kNodes));
      FAIL() << "expected MapError";
    } catch (const MapError& e) {
      EXPECT_EQ(e.file(), "test.geojson");
      EXPECT_EQ(e.feature_id(), "C");
      EXPECT_EQ(e.feature_index(), 3);
      EXPECT_NE(std::string(e.what()).find(no_from ? "no from node" : "no to node"),
                std::string::npos)
          << e.what();
    }
  }
}

// --- lane costs ---------------------------------------------------------------------

TEST(RoadNetwork, FeatureCostIsSpreadOverItsPiecesByLength) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-5, -5, 25, 25)));
  d.lanes.push_back(lane("A", {{0, 0}, {3, 0}, {3, 4}, {3, 5}}));  // 3 + 4 + 1 = 8 m
  d.lanes[0].cost = 4.0;
  d.lanes.push_back(lane("B", {{0, 10}, {6, 10}}));  // no cost: its length
  const auto map = build(finish(d));
  const std::vector<double> expected = {1.5, 2.0, 0.5};
  for (int k = 0; k < 3; ++k) {
    const Lane& l = map->lane(find_lane(*map, "A:" + std::to_string(k)));
    EXPECT_NEAR(l.cost, expected[k], 1e-12);
    EXPECT_NEAR(l.cost, 0.5 * l.length, 1e-12);  // length stays geometric
  }
  EXPECT_DOUBLE_EQ(map->lane(find_lane(*map, "B:0")).cost, 6.0);
  const detail::RoadNetwork& net = *detail::impl_of(*map).network;
  EXPECT_NEAR(net.min_cost_per_metre(), 0.5, 1e-12);
  for (const auto e : boost::make_iterator_range(boost::edges(net.graph()))) {
    const auto& edge = net.graph()[e];
    if (edge.kind != detail::EdgeKind::kLane) continue;
    EXPECT_DOUBLE_EQ(edge.weight, map->lane(detail::lane_of(boost::source(e, net.graph()))).cost);
  }
}

TEST(RoadNetwork, MinCostPerMetreIsCappedAtOneAndSkipsUnusableLanes) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-5, -5, 25, 25)));
  d.lanes.push_back(lane("dear", {{0, 0}, {10, 0}}));
  d.lanes[0].cost = 30.0;
  d.lanes.push_back(lane("shut", {{0, 5}, {10, 5}}, /*closed=*/true));
  d.lanes[1].cost = 1.0;  // 0.1 per metre, but never travelled
  const auto map = build(finish(d));
  EXPECT_DOUBLE_EQ(detail::impl_of(*map).network->min_cost_per_metre(), 1.0);
}

TEST(RoadNetwork, CostThatIsNotFiniteAndPositiveIsRefused) {
  for (const double bad : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
    MapData d = node_map(false);
    d.lanes[1].cost = bad;
    try {
      build(d);
      FAIL() << "expected MapError for cost " << bad;
    } catch (const MapError& e) {
      EXPECT_EQ(e.feature_id(), "B");
      EXPECT_NE(std::string(e.what()).find("cost must be a finite number > 0"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace laneplan
