// Case 1 planning on hand-drawn maps: the mapping rules of Sec. III-B, the
// exact searches, and the failures that are statuses.
#include <algorithm>
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "laneplan/demo/garage.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"
#include "laneplan/metrics.hpp"
#include "laneplan/planner.hpp"
#include "test_maps.hpp"

namespace laneplan {
namespace {

using test::area;
using test::build;
using test::find_lane;
using test::finish;
using test::lane;
using test::rect;

const double kR2 = std::sqrt(2.0);

double polyline_length(const Path& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i)
    l += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
  return l;
}

void expect_endpoints(const PlanResult& r, Pose2 s, Pose2 g) {
  ASSERT_FALSE(r.path.empty());
  EXPECT_DOUBLE_EQ(r.path.front().x, s.x);
  EXPECT_DOUBLE_EQ(r.path.front().y, s.y);
  EXPECT_DOUBLE_EQ(r.path.back().x, g.x);
  EXPECT_DOUBLE_EQ(r.path.back().y, g.y);
}

PlanResult plan(std::shared_ptr<const Map> map, Pose2 s, Pose2 g,
                SearchMode mode = SearchMode::kHierarchy, bool fallback = true) {
  PlannerOptions o;
  o.mode = mode;
  o.fallback = fallback;
  return Planner(std::move(map), o).plan(s, g);
}

PlanResult plan_no_fallback(std::shared_ptr<const Map> map, Pose2 s, Pose2 g) {
  return plan(std::move(map), s, g, SearchMode::kHierarchy, false);
}

// Every point of a fallback path is in free space, and it runs from s to g.
void expect_fallback(const Map& map, const PlanResult& r, Pose2 s, Pose2 g) {
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.plan_case, PlanCase::kFallback);
  EXPECT_TRUE(r.lanes.empty());
  ASSERT_FALSE(r.path.empty());
  EXPECT_DOUBLE_EQ(r.path.front().x, s.x);
  EXPECT_DOUBLE_EQ(r.path.back().y, g.y);
  for (const PathPoint& p : r.path) EXPECT_EQ(map.static_cell({p.x, p.y}), StaticCell::kFree);
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    EXPECT_TRUE(map.segment_free({r.path[i - 1].x, r.path[i - 1].y}, {r.path[i].x, r.path[i].y}));
  }
  EXPECT_GE(r.length, std::hypot(g.x - s.x, g.y - s.y) - 1e-9);
  EXPECT_GE(r.cost, r.length - 1e-3);  // weighted: never below the metres (up to rounding)
}

// On the loop map (see test_maps.hpp) without reverse lanes, a goal behind the
// start on the same lane makes the robot go round the whole loop.
TEST(Planner, GoalBehindStartGoesRound) {
  MapOptions o;
  o.reverse_distance = 1;  // no reverse pairs: the loop's sides are 6 m apart
  auto map = build(test::loop_map(), o);
  ASSERT_EQ(map->stats().reverse_pairs, 0u);
  const Pose2 s{12, 2.5, 0}, g{8, 2.5, 0};
  const PlanResult r = plan(map, s, g);
  ASSERT_TRUE(r.ok()) << r.message;
  // 0.5 cut + 5 + 4 corners of sqrt2 + 4 + 14 + 4 + 5 + 0.5 cut
  const double expected = 0.5 + 5 + 4 * kR2 + 4 + 14 + 4 + 5 + 0.5;
  EXPECT_NEAR(r.length, expected, 1e-9);
  EXPECT_NEAR(polyline_length(r.path), expected, 1e-9);
  expect_endpoints(r, s, g);
  EXPECT_EQ(r.plan_case, PlanCase::kCase1);
}

// With reverse lanes the start and goal also map onto the opposite lane, so the
// same query cuts across the road instead (paper Fig. 1(b)).
TEST(Planner, GoalBehindStartUsesReverseLane) {
  auto map = build(test::loop_map());
  const Pose2 s{12, 2.5, 0}, g{8, 2.5, 0};
  const PlanResult r = plan(map, s, g);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.length, 5.5 + 4 + 5.5, 1e-9);
  ASSERT_EQ(r.start_cut.size(), 2u);
  EXPECT_DOUBLE_EQ(r.start_cut[1].x, 12);
  EXPECT_DOUBLE_EQ(r.start_cut[1].y, 8);
}

TEST(Planner, GoalAheadOnSameLaneGoesStraight) {
  auto map = build(test::loop_map());
  const Pose2 s{11, 2.3, 0}, g{16, 1.6, 0};
  const PlanResult r = plan(map, s, g);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.length, 0.3 + 5 + 0.4, 1e-9);
  ASSERT_EQ(r.lanes.size(), 1u);
  // Every point between the cuts lies on y = 2 heading east.
  for (const PathPoint& p : r.path) {
    if (p.lane == kNoLane) continue;
    EXPECT_NEAR(p.y, 2.0, 1e-12);
    EXPECT_NEAR(p.theta, 0.0, 1e-12);
  }
  // Spacing: no step longer than 0.1 m.
  for (std::size_t i = 1; i < r.path.size(); ++i)
    EXPECT_LE(std::hypot(r.path[i].x - r.path[i - 1].x, r.path[i].y - r.path[i - 1].y),
              0.1 + 1e-12);
}

TEST(Planner, GoalAheadAcrossPieces) {
  auto map = build(test::loop_map());
  // Start on the bottom lane, goal on the right side: along the chamfer.
  const Pose2 s{15, 2, 0}, g{18, 5, 0};
  const PlanResult r = plan(map, s, g);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.length, 2 + kR2 + 2, 1e-9);
}

TEST(Planner, StartEqualsGoal) {
  auto map = build(test::loop_map());
  const Pose2 p{6, 4, 1.0};
  const PlanResult r = plan(map, p, p);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.path.size(), 1u);
  EXPECT_EQ(r.length, 0.0);
  EXPECT_DOUBLE_EQ(r.path[0].theta, 1.0);
}

// A start exactly on a lane node: t = 1 on the piece before it maps to the
// successor's start (the same point, a zero-length cut); t = 0 on the piece after
// it maps to its start. Either way the cut has length 0.
TEST(Planner, StartAndGoalOnLaneNodes) {
  MapOptions no_reverse;
  no_reverse.reverse_distance = 1;
  auto map = build(test::loop_map(), no_reverse);
  const Pose2 s{17, 2, 0}, g{3, 8, 0};
  const PlanResult r = plan(map, s, g);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.length, kR2 + 4 + kR2 + 14, 1e-9);
  EXPECT_DOUBLE_EQ(r.start_cut[1].x, 17);
  EXPECT_DOUBLE_EQ(r.start_cut[1].y, 2);
  // With reverse lanes the node maps onto the top lane too: a 6 m cut, then 14 m.
  auto with_reverse = build(test::loop_map());
  EXPECT_NEAR(plan(with_reverse, s, g).length, 6 + 14, 1e-9);
  for (auto mode : {SearchMode::kMultiSource, SearchMode::kBranchAndBound, SearchMode::kBruteForce})
    EXPECT_NEAR(plan(map, s, g, mode).length, r.length, 1e-9);
}

//  Mapping rule "before the lane start": p_s behind lane A's start maps to A's
//  start; "past the end": the goal past A's end maps to A's end.
//    (-2,1) s        A: (0,0) -----------> (10,0)        g (12,1)
TEST(Planner, MappingBeforeStartAndPastEnd) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-5, -3, 15, 3)));
  d.lanes.push_back(lane("A", {{0, 0}, {10, 0}}));
  auto map = build(finish(d));
  const Pose2 s{-2, 1, 0}, g{12, 1, 0};
  const PlanResult r = plan(map, s, g);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.length, std::sqrt(5.0) + 10 + std::sqrt(5.0), 1e-9);
  EXPECT_DOUBLE_EQ(r.start_cut[1].x, 0);
  EXPECT_DOUBLE_EQ(r.goal_cut[0].x, 10);
}

//  Mapping rule "past the end" for a start: successors' start nodes.
//  Goal "before the start": predecessors' end nodes (docs/design.md §3).
//            s (4.1,1)
//    A: (0,0) --> (4,0)   B: (4.4,0) ------------> (20,0)
//                  g2 (4.25,-1.5)
TEST(Planner, MappingPastEndUsesSuccessorStart) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-5, -3, 25, 3)));
  d.lanes.push_back(lane("A", {{0, 0}, {4, 0}}));
  d.lanes.push_back(lane("B", {{4.4, 0}, {20, 0}}));
  auto map = build(finish(d));
  ASSERT_EQ(map->successors(0), std::vector<LaneIndex>{1});
  // (4.1, 1) is closest to A (distance to A's end sqrt(0.01+1) < 1.077 to B's start).
  const Pose2 s{4.1, 1, 0}, g{15, 0.5, 0};
  const PlanResult r = plan(map, s, g);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_DOUBLE_EQ(r.start_cut[1].x, 4.4);  // B's start, not A's end
  EXPECT_NEAR(r.length, std::hypot(0.3, 1.0) + 10.6 + 0.5, 1e-9);
  // Goal behind B's start (closest to B, t < 0) maps to its predecessor A's end.
  const Pose2 s2{1, 0.5, 0}, g2{4.25, -1.5, 0};
  ASSERT_EQ(map->closest_lanes({g2.x, g2.y})[0].lane, 1) << "test geometry: B must be closest";
  const PlanResult r2 = plan(map, s2, g2);
  ASSERT_TRUE(r2.ok()) << r2.message;
  EXPECT_DOUBLE_EQ(r2.goal_cut[0].x, 4.0);
  EXPECT_NEAR(r2.length, 0.5 + 3 + std::hypot(0.25, 1.5), 1e-9);
}

//  Parking area beside the passage: start in the parking area maps to the lane.
//    +-------------+  y=6   parking K
//    |   s (5,5)   |
//    +-------------+  y=4
//    | A: (0,2) --> (10,2) |  passage
//    +---------------------+ y=0
TEST(Planner, StartInParkingArea) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-1, 0, 11, 4)));
  d.areas.push_back(area(AreaKind::kParking, "K", rect(-1, 4, 11, 6)));
  d.lanes.push_back(lane("A", {{0, 2}, {10, 2}}));
  auto map = build(finish(d));
  ASSERT_EQ(map->locate({5, 5})->kind, AreaKind::kParking);
  const PlanResult r = plan(map, {5, 5, 0}, {9, 1, 0});
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.length, 3 + 4 + 1, 1e-9);
  EXPECT_EQ(r.plan_case, PlanCase::kCase1);
}

//  A dead-end lane: the goal past its end maps to its end node; a start past its
//  end (no successor) has no candidate on it, and no other lane: not mappable.
TEST(Planner, DeadEndLane) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-5, -3, 15, 3)));
  d.lanes.push_back(lane("A", {{0, 0}, {10, 0}}));
  auto map = build(finish(d));
  const PlanResult ok = plan(map, {2, 1, 0}, {12, 0, 0});
  ASSERT_TRUE(ok.ok()) << ok.message;
  EXPECT_NEAR(ok.length, 1 + 8 + 2, 1e-9);
  const PlanResult bad = plan_no_fallback(map, {12, 0, 0}, {2, 1, 0});
  EXPECT_EQ(bad.status, PlanStatus::kStartNotMappable);
  EXPECT_TRUE(bad.path.empty());
  EXPECT_FALSE(bad.message.empty());
  // The free space connects them: the whole-map grid plans, and says why.
  const PlanResult fb = plan(map, {12, 0, 0}, {2, 1, 0});
  expect_fallback(*map, fb, {12, 0, 0}, {2, 1, 0});
  EXPECT_NE(fb.message.find("no obstacle-free cut"), std::string::npos) << fb.message;
  // Open ground: the weighted path bends towards the lane (y = 0) but no more
  // than the potential pays for: 10.33 m against 10.05 m straight.
  EXPECT_LT(fb.length, 1.05 * std::hypot(10.0, 1.0));
}

TEST(Planner, OutsideMapAndInObstacleAreStatuses) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(0, 0, 20, 10)));
  d.areas.push_back(area(AreaKind::kObstacle, "pillar", rect(9, 4, 11, 6)));
  d.lanes.push_back(lane("A", {{1, 2}, {19, 2}}));
  auto map = build(finish(d));
  EXPECT_EQ(plan(map, {-50, 2, 0}, {5, 2, 0}).status, PlanStatus::kStartOutsideMap);
  EXPECT_EQ(plan(map, {5, 2, 0}, {500, 2, 0}).status, PlanStatus::kGoalOutsideMap);
  EXPECT_EQ(plan(map, {10, 5, 0}, {5, 2, 0}).status, PlanStatus::kStartInObstacle);
  // Within robot_radius (0.35 m) of the pillar: inflated.
  EXPECT_EQ(plan(map, {5, 2, 0}, {11.2, 5, 0}).status, PlanStatus::kGoalInObstacle);
  EXPECT_EQ(plan(map, {NAN, 2, 0}, {5, 2, 0}).status, PlanStatus::kStartOutsideMap);
  // Outside the passage but on the grid: the union of areas is the free space.
  const PlanResult r = plan(map, {5, 2, 0}, {5, 10.2, 0});
  EXPECT_NE(r.status, PlanStatus::kOk);
}

//  Two disconnected lanes: no path, as a status.
//    A: (0,0) --> (10,0)        B: (10,5) --> (0,5)  (too far apart for reverse)
TEST(Planner, NotConnectedIsNoPath) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-2, -2, 12, 16)));
  d.lanes.push_back(lane("A", {{0, 0}, {10, 0}}));
  d.lanes.push_back(lane("B", {{10, 14}, {0, 14}}));
  auto map = build(finish(d));
  const PlanResult r = plan_no_fallback(map, {5, 0.5, 0}, {5, 13.5, 0});
  EXPECT_EQ(r.status, PlanStatus::kNoPath);
  EXPECT_TRUE(r.path.empty());
  EXPECT_NE(r.message.find("not reachable"), std::string::npos);
  const PlanResult fb = plan(map, {5, 0.5, 0}, {5, 13.5, 0});
  expect_fallback(*map, fb, {5, 0.5, 0}, {5, 13.5, 0});
}

//  The same two lanes with a wall across the passage: the free space does not
//  connect them either, so even the fallback finds nothing.
TEST(Planner, WallAcrossThePassageIsNoPathEvenWithFallback) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-2, -2, 12, 16)));
  d.areas.push_back(area(AreaKind::kObstacle, "wall", rect(-3, 6, 13, 7)));
  d.lanes.push_back(lane("A", {{0, 0}, {10, 0}}));
  d.lanes.push_back(lane("B", {{10, 14}, {0, 14}}));
  auto map = build(finish(d));
  const PlanResult r = plan(map, {5, 0.5, 0}, {5, 13.5, 0});
  EXPECT_EQ(r.status, PlanStatus::kNoPath);
  EXPECT_TRUE(r.path.empty());
  EXPECT_NE(r.message.find("not connected in the inflated free space"), std::string::npos)
      << r.message;
}

//  A cut that crosses an obstacle is not a candidate: the start's closest lane
//  A lies behind a wall, so the planner widens Psi to the next lanes.
//    B: (0,6) ------------> (20,6)
//        s (10,3.9)
//    ===== wall y in [3.2, 3.6] =====
//    A: (0,2.9) -----------> (20,2.9)
TEST(Planner, CutThroughObstacleIsNotACandidate) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-1, 0, 21, 8)));
  d.areas.push_back(area(AreaKind::kObstacle, "wall", rect(-1, 3.2, 21, 3.6)));
  d.lanes.push_back(lane("A", {{0, 2.4}, {20, 2.4}}));
  d.lanes.push_back(lane("B", {{0, 6}, {20, 6}}));
  MapOptions o;
  o.robot_radius = 0.2;
  auto map = build(finish(d), o);
  ASSERT_EQ(map->lane(map->closest_lanes({10, 3.9})[0].lane).name, "A:0");
  const PlanResult r = plan(map, {10, 3.9, 0}, {15, 5.5, 0});
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.length, 2.1 + 5 + 0.5, 1e-9);
  for (const PathPoint& p : r.path) EXPECT_EQ(map->static_cell({p.x, p.y}), StaticCell::kFree);
}

//  A reverse lane maps a point only where the point projects onto it, so the
//  cut crosses the road instead of running diagonally to a node.
//    S: (20,3) <---- (10,3) <---- (0,3)          g (13,1.5) is 1.5 m from N:1 and S:0
//    N: (0,0)  ----> (10,0) ----> (20,0)         S:0's reverse lanes: N:0 and N:1 (tie)
//          s (2,0.5)
//  With the paper's rules N:0 (g past its end) would give the cut (10,0) -> g,
//  3.35 m diagonally across the passage.
// Two opposite two-piece lanes: N eastbound at y = 0, S westbound at y = 3. The
// goal (13, 1.5) is tied between N:1 and S:0; S:0's reverse lanes are N:0 and N:1,
// and the goal lies past the end of N:0.
std::shared_ptr<const Map> opposite_lanes_map() {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-1, -1.5, 21, 4.5)));
  d.lanes.push_back(lane("N", {{0, 0}, {10, 0}, {20, 0}}));
  d.lanes.push_back(lane("S", {{20, 3}, {10, 3}, {0, 3}}));
  return build(finish(d));
}

TEST(Planner, ReverseLanesMapByEveryRule) {
  auto map = opposite_lanes_map();
  ASSERT_EQ(map->reverse_lanes(find_lane(*map, "S:0")).size(), 2u);
  // The paper's rules: past the end of N:0 the goal maps to N:0's end (10, 0), a
  // diagonal cut that is shorter than driving on to the foot on N:1.
  const PlanResult r = plan(map, {2, 0.5, 0}, {13, 1.5, 0});
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.length, 0.5 + 8 + std::hypot(3, 1.5), 1e-9);
  EXPECT_DOUBLE_EQ(r.goal_cut[0].x, 10);
  EXPECT_DOUBLE_EQ(r.goal_cut[0].y, 0);
}

TEST(Planner, ProjectionOnlyReverseMappingKeepsCutsOnTheFoot) {
  auto map = opposite_lanes_map();
  PlannerOptions o;
  o.reverse_mapping = ReverseMapping::kProjectionOnly;
  const PlanResult r = Planner(map, o).plan({2, 0.5, 0}, {13, 1.5, 0});
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.length, 0.5 + 8 + 3 + 1.5, 1e-9);
  EXPECT_DOUBLE_EQ(r.goal_cut[0].x, 13);
  EXPECT_DOUBLE_EQ(r.goal_cut[0].y, 0);
}

// A start just before the start of the opposite lane: the paper's rule maps it to
// that lane's start. Without it the only way out is the wrong direction, round
// the loop.
TEST(Planner, StartBeforeTheOppositeLaneMapsToItsStart) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-5, -11, 21, 5)));
  // W westbound at y = 3 (x 20 -> 0), on round a loop D whose last piece D:4 runs
  // east at y = 0 from x = 5: it starts east of the start point.
  d.lanes.push_back(lane("W", {{20, 3}, {0, 3}}));
  d.lanes.push_back(lane("D", {{0, 3}, {-4, 3}, {-4, -10}, {5, -10}, {5, 0}, {20, 0}}));
  auto map = build(finish(d));
  const LaneIndex w = find_lane(*map, "W:0"), e = find_lane(*map, "D:4");
  ASSERT_EQ(map->reverse_lanes(w), std::vector<LaneIndex>{e});
  // Start (2, 4): closest is W (foot (2, 3)); it lies before the start of W's
  // reverse lane D:4. Goal 0.5 m south of D:4 at x = 10.
  const Pose2 s{2, 4, 0}, g{10, -0.5, 0};
  const PlanResult r = plan_no_fallback(map, s, g);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.length, 5 + 5 + 0.5, 1e-9);  // cut to (5, 0), 5 m east, goal cut
  PlannerOptions o;
  o.fallback = false;
  o.reverse_mapping = ReverseMapping::kProjectionOnly;
  const PlanResult old = Planner(map, o).plan(s, g);
  ASSERT_TRUE(old.ok()) << old.message;
  EXPECT_NEAR(old.length, 1 + 2 + 36 + 5 + 0.5, 1e-9);  // round the loop
}

// A westbound lane A at y = 0 and a northbound lane B at x = 12 that starts at
// y = 1, not connected: from (10, 0.5) only B leads to the goal, and B is not in
// Psi (not closest, not a reverse lane of A). cut_radius brings it in.
TEST(Planner, CutRadiusAddsEveryLaneWithinIt) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-1, -1, 21, 21)));
  d.lanes.push_back(lane("A", {{20, 0}, {0, 0}}));
  d.lanes.push_back(lane("B", {{12, 1}, {12, 20}}));
  auto map = build(finish(d));
  const Pose2 s{10, 0.5, 0}, g{12, 15, 0};
  PlannerOptions o;
  o.fallback = false;
  EXPECT_EQ(Planner(map, o).plan(s, g).status, PlanStatus::kNoPath);
  o.cut_radius = 2.0;  // B is 2.06 m away
  EXPECT_EQ(Planner(map, o).plan(s, g).status, PlanStatus::kNoPath);
  for (SearchMode m : {SearchMode::kHierarchy, SearchMode::kMultiSource,
                       SearchMode::kBranchAndBound, SearchMode::kBruteForce}) {
    o.cut_radius = 4.0;
    o.mode = m;
    const PlanResult r = Planner(map, o).plan(s, g);
    ASSERT_TRUE(r.ok()) << r.message;
    // The start lies before B's start: the cut goes to (12, 1).
    EXPECT_NEAR(r.length, std::hypot(2, 0.5) + 14, 1e-9);
    EXPECT_DOUBLE_EQ(r.start_cut.back().x, 12);
    EXPECT_DOUBLE_EQ(r.start_cut.back().y, 1);
  }
  o.cut_radius = -1;
  EXPECT_THROW(Planner(map, o), UsageError);
  o.cut_radius = 101;
  EXPECT_THROW(Planner(map, o), UsageError);
}

TEST(Map, LanesOfAFeatureIdInPieceOrder) {
  auto map = opposite_lanes_map();
  const std::vector<LaneIndex> n = map->lanes_of("N");
  ASSERT_EQ(n.size(), 2u);
  EXPECT_EQ(map->lane(n[0]).name, "N:0");
  EXPECT_EQ(map->lane(n[1]).name, "N:1");
  EXPECT_EQ(map->lanes_of("S").size(), 2u);
  EXPECT_TRUE(map->lanes_of("nope").empty());
  EXPECT_TRUE(map->lanes_of("").empty());
}

TEST(Planner, EnumsHaveNames) {
  EXPECT_STREQ(to_string(SearchMode::kHierarchy), "hierarchy");
  EXPECT_STREQ(to_string(SearchMode::kMultiSource), "multi_source");
  EXPECT_STREQ(to_string(SearchMode::kBranchAndBound), "branch_and_bound");
  EXPECT_STREQ(to_string(SearchMode::kBruteForce), "brute_force");
  EXPECT_STREQ(to_string(ReverseMapping::kPaperRules), "paper_rules");
  EXPECT_STREQ(to_string(ReverseMapping::kProjectionOnly), "projection_only");
  EXPECT_STREQ(to_string(StaticCell::kFree), "free");
  EXPECT_STREQ(to_string(StaticCell::kInflated), "inflated");
  EXPECT_STREQ(to_string(StaticCell::kObstacle), "obstacle");
  EXPECT_STREQ(io::to_string(io::Severity::kError), "error");
  EXPECT_STREQ(io::to_string(io::Severity::kWarning), "warning");
}

TEST(Map, LanesWithinAreSortedAndExact) {
  auto map = build(test::loop_map());
  const Point2 p{10, 5};
  for (double radius : {0.0, 1.0, 4.0, 8.0, 100.0}) {
    const auto got = map->lanes_within(p, radius);
    std::vector<LaneIndex> want;
    for (const Lane& l : map->lanes()) {
      const double dx = l.end.x - l.start.x, dy = l.end.y - l.start.y;
      const double t = std::clamp(
          ((p.x - l.start.x) * dx + (p.y - l.start.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
      if (std::hypot(p.x - l.start.x - t * dx, p.y - l.start.y - t * dy) <= radius)
        want.push_back(l.index);
    }
    std::vector<LaneIndex> idx;
    for (const LaneDistance& d : got) idx.push_back(d.lane);
    EXPECT_EQ(idx, want) << radius;
  }
}

// Starts in parking bays of the demo garage that the projection-only rule sent
// round a block (the three worst-looking trips): the paper's rules give
// the short trip, and no mode of the search disagrees.
TEST(Planner, DemoGarageStartsNextToTheOppositeLaneTakeTheShortTrip) {
  auto map =
      Map::build(io::load_map(std::string(LANEPLAN_SOURCE_DIR) + "/data/garage/garage.yaml"));
  struct Trip {
    Pose2 s, g;
    double paper, projection;  // metres, as measured by hand from the rules
  };
  const Trip trips[] = {{{8.682, 125.345, 0}, {32.204, 121.194, 0}, 30.40, 144.06},
                        {{47.770, 2.406, 0}, {55.579, 24.777, 0}, 30.01, 140.68},
                        {{23.299, 23.509, 0}, {4.520, 3.907, 0}, 40.70, 129.81}};
  for (const Trip& t : trips) {
    for (SearchMode m :
         {SearchMode::kHierarchy, SearchMode::kMultiSource, SearchMode::kBruteForce}) {
      const PlanResult r = plan(map, t.s, t.g, m);
      ASSERT_TRUE(r.ok()) << r.message;
      EXPECT_EQ(r.plan_case, PlanCase::kCase1);
      EXPECT_NEAR(r.length, t.paper, 0.01) << t.s.x << ", " << t.s.y;
    }
    PlannerOptions o;
    o.reverse_mapping = ReverseMapping::kProjectionOnly;
    EXPECT_NEAR(Planner(map, o).plan(t.s, t.g).length, t.projection, 0.01);
  }
}

// A turning lane of pieces shorter than d_min: Eq. (2) also links each piece to
// the one after next, by a gap as long as the piece between. The graph leaves such
// gaps out, so the route lists every piece driven, in every search mode.
TEST(Planner, DemoGarageRouteListsEveryPieceOfATurningLane) {
  auto map =
      Map::build(io::load_map(std::string(LANEPLAN_SOURCE_DIR) + "/data/garage/garage.yaml"));
  for (SearchMode m : {SearchMode::kHierarchy, SearchMode::kMultiSource,
                       SearchMode::kBranchAndBound, SearchMode::kBruteForce}) {
    const PlanResult r = plan(map, {8.3, 20, 0}, {66.7, 105, 0}, m);
    ASSERT_TRUE(r.ok()) << r.message;
    std::vector<int> pieces;
    for (LaneIndex i : r.lanes)
      if (map->data().lanes[map->lane(i).source].id == "X-1-2-N-E")
        pieces.push_back(map->lane(i).piece);
    EXPECT_EQ(pieces, (std::vector<int>{0, 1, 2, 3, 4, 5})) << to_string(m);
    for (std::size_t k = 1; k < r.lanes.size(); ++k) {
      const auto& next = map->successors(r.lanes[k - 1]);
      EXPECT_NE(std::find(next.begin(), next.end(), r.lanes[k]), next.end())
          << map->lane(r.lanes[k - 1]).name << " -> " << map->lane(r.lanes[k]).name;
    }
  }
}

TEST(Planner, SearchModesAgree) {
  auto map = build(test::loop_map());
  const Pose2 queries[][2] = {{{12, 2.5, 0}, {8, 2.5, 0}}, {{3, 4, 0}, {17, 6, 0}},
                              {{15, 9, 0}, {16, 1, 0}},    {{10, 5, 0}, {10, 5.01, 0}},
                              {{1, 1, 0}, {19, 9, 0}},     {{17, 2, 0}, {3, 8, 0}}};
  for (const auto& q : queries) {
    const double h = plan(map, q[0], q[1], SearchMode::kHierarchy).length;
    const double a = plan(map, q[0], q[1], SearchMode::kMultiSource).length;
    const double b = plan(map, q[0], q[1], SearchMode::kBranchAndBound).length;
    const double c = plan(map, q[0], q[1], SearchMode::kBruteForce).length;
    EXPECT_NEAR(h, c, 1e-9);
    EXPECT_NEAR(a, c, 1e-9);
    EXPECT_NEAR(b, c, 1e-9);
  }
}

// --- lane costs -----------------------------------------------------------------------

// Joined by nodes: in -> {short, detour} -> out.
//
//   (2,9) +------ detour, 24 m -------+ (18,9)
//         |                           |
//   (0,5) in (2,5) ---- short, 16 m ---- (18,5) out (20,5)
MapData cost_map(std::optional<double> short_cost, std::optional<double> detour_cost) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-1, 3, 21, 11)));
  auto add = [&](std::string id, std::initializer_list<Point2> pts, std::string from,
                 std::string to, std::optional<double> cost) {
    LaneData l = lane(std::move(id), pts);
    l.from = std::move(from);
    l.to = std::move(to);
    l.cost = cost;
    d.lanes.push_back(std::move(l));
  };
  add("in", {{0, 5}, {2, 5}}, "a", "b", std::nullopt);
  add("short", {{2, 5}, {18, 5}}, "b", "c", short_cost);
  add("detour", {{2, 5}, {2, 9}, {18, 9}, {18, 5}}, "b", "c", detour_cost);
  add("out", {{18, 5}, {20, 5}}, "c", "d", std::nullopt);
  MapOptions o;
  o.connect = ConnectMode::kNodes;
  d.parameters = o;
  return finish(std::move(d));
}

bool uses(const Map& map, const PlanResult& r, const std::string& feature) {
  for (LaneIndex i : r.lanes)
    if (map.lane(i).name.rfind(feature + ":", 0) == 0) return true;
  return false;
}

TEST(Planner, LaneCostsChooseTheRoute) {
  const Pose2 s{1, 5.2, 0}, g{19, 5.2, 0};
  {  // every lane costs its length: the short lane
    const auto map = Map::build(cost_map(std::nullopt, std::nullopt));
    const PlanResult r = plan_no_fallback(map, s, g);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_TRUE(uses(*map, r, "short"));
    EXPECT_NEAR(r.length, 0.2 + 1 + 16 + 1 + 0.2, 1e-9);
    EXPECT_NEAR(r.cost, r.length, 1e-9);
  }
  {  // the short lane is dear: the long way round
    const auto map = Map::build(cost_map(100.0, std::nullopt));
    const PlanResult r = plan_no_fallback(map, s, g);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_TRUE(uses(*map, r, "detour"));
    EXPECT_FALSE(uses(*map, r, "short"));
    EXPECT_NEAR(r.length, 0.2 + 1 + 24 + 1 + 0.2, 1e-9);
    EXPECT_NEAR(r.cost, r.length, 1e-9);
    EXPECT_NEAR(polyline_length(r.path), r.length, 1e-9);
  }
  {  // the detour is cheap (0.5 per metre): taken, cost below its metres
    const auto map = Map::build(cost_map(std::nullopt, 12.0));
    const PlanResult r = plan_no_fallback(map, s, g);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_TRUE(uses(*map, r, "detour"));
    EXPECT_NEAR(r.length, 26.4, 1e-9);
    EXPECT_NEAR(r.cost, 0.2 + 1 + 12 + 1 + 0.2, 1e-9);
  }
}

// The part of a lane that is travelled costs its share: (1 - t) cost from a start,
// t cost to a goal, (t_g - t_s) cost on one lane.
TEST(Planner, PartOfALaneCostsItsShare) {
  const auto map = Map::build(cost_map(100.0, 1000.0));  // 6.25 per m
  const PlanResult direct = plan_no_fallback(map, {4, 5.1, 0}, {10, 5.1, 0});
  ASSERT_TRUE(direct.ok()) << direct.message;
  EXPECT_NEAR(direct.length, 6.2, 1e-9);
  EXPECT_NEAR(direct.cost, 0.1 + 6 * 6.25 + 0.1, 1e-9);
  const PlanResult onward = plan_no_fallback(map, {4, 5.1, 0}, {19, 5.2, 0});
  ASSERT_TRUE(onward.ok()) << onward.message;
  EXPECT_NEAR(onward.cost, 0.1 + 14 * 6.25 + 1 + 0.2, 1e-9);
  const PlanResult inward = plan_no_fallback(map, {1, 5.2, 0}, {10, 5.1, 0});
  ASSERT_TRUE(inward.ok()) << inward.message;
  EXPECT_NEAR(inward.cost, 0.2 + 1 + 8 * 6.25 + 0.1, 1e-9);
}

// With lanes cheaper than a metre per metre the A* heuristic is scaled down; it
// must still find the optimum the brute force finds, from and to anywhere.
TEST(Planner, SearchModesAgreeWithCostsBelowOnePerMetre) {
  for (const double detour : {3.0, 7.2, 12.0, 30.0}) {
    const auto map = Map::build(cost_map(5.0, detour));
    for (double xs = -0.5; xs <= 20.5; xs += 3.5) {
      for (double xg = -0.5; xg <= 20.5; xg += 2.5) {
        for (const double y : {4.0, 7.0, 10.0}) {
          const Pose2 s{xs, y, 0}, g{xg, 14 - y, 0};
          const PlanResult h = plan(map, s, g, SearchMode::kHierarchy, false);
          const PlanResult a = plan(map, s, g, SearchMode::kMultiSource, false);
          const PlanResult b = plan(map, s, g, SearchMode::kBranchAndBound, false);
          const PlanResult c = plan(map, s, g, SearchMode::kBruteForce, false);
          ASSERT_EQ(h.ok(), c.ok()) << xs << " " << xg << " " << y;
          ASSERT_EQ(a.ok(), c.ok()) << xs << " " << xg << " " << y;
          ASSERT_EQ(b.ok(), c.ok());
          if (!c.ok()) continue;
          EXPECT_NEAR(h.cost, c.cost, 1e-9) << xs << " " << xg << " " << y << " " << detour;
          EXPECT_NEAR(a.cost, c.cost, 1e-9) << xs << " " << xg << " " << y << " " << detour;
          EXPECT_NEAR(b.cost, c.cost, 1e-9) << xs << " " << xg << " " << y << " " << detour;
        }
      }
    }
  }
}

TEST(Planner, PathPointsCarryHeadingAndLane) {
  auto map = build(test::loop_map());
  const PlanResult r = plan(map, {15, 9, 0}, {16, 1, 0});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.path.front().lane, kNoLane);  // on the start cut
  bool on_lane = false;
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i) {
    const PathPoint& p = r.path[i];
    const PathPoint& q = r.path[i + 1];
    EXPECT_NEAR(p.theta, std::atan2(q.y - p.y, q.x - p.x), 1e-9);
    if (p.lane != kNoLane) {
      on_lane = true;
      // Along a lane, the heading is the lane's (the loop has no connection gaps).
      EXPECT_LT(angle_difference(p.theta, map->lane(p.lane).heading), 1e-9);
    }
  }
  EXPECT_TRUE(on_lane);
}

TEST(Planner, BadOptionsThrowUsageError) {
  auto map = build(test::loop_map());
  PlannerOptions o;
  o.spacing = 0;
  EXPECT_THROW(Planner(map, o), UsageError);
  EXPECT_THROW(Planner(nullptr), UsageError);
}

// fuzz/regressions/plan/branch_and_bound_cut_radius_100_timeout: with cut_radius
// 100 on the demo garage every lane is a candidate at both ends, and the pair loop
// ran a bounded search for each of the |S| x |G| pairs (3.5 s in Release, over
// libFuzzer's 10 s under ASan). A pair whose seed + tail already reaches the best
// total cannot win, so it is skipped now: the same route, in milliseconds.
TEST(Planner, BranchAndBoundSkipsPairsThatCannotWin) {
  const auto map = Map::build(generate_garage(GarageSpec{}));
  PlannerOptions o;
  o.cut_radius = 100;
  const Pose2 s{7.4053886826975175, 56.594494981185491, 0}, g{37.5, 64, 0};
  const PlanResult multi = Planner(map, o).plan(s, g);
  o.mode = SearchMode::kBranchAndBound;
  const PlanResult bb = Planner(map, o).plan(s, g);
  ASSERT_TRUE(multi.ok()) << multi.message;
  ASSERT_TRUE(bb.ok()) << bb.message;
  EXPECT_NEAR(bb.cost, multi.cost, 1e-9 * multi.cost);
  EXPECT_NEAR(bb.length, multi.length, 1e-9 * multi.length);
}

// fuzz/regressions/plan/spacing_1e-9_int_overflow: spacing was (0, 100], and a
// spacing of 1e-9 m made densify's step count (length / spacing) overflow an int
// (billions of points had it not). Now [0.001, 100].
TEST(Planner, SpacingBelowAMillimetreIsAUsageError) {
  auto map = build(test::loop_map());
  PlannerOptions o;
  for (double bad : {1e-9, 1e-300, 0.000999}) {
    o.spacing = bad;
    EXPECT_THROW(Planner(map, o), UsageError) << bad;
  }
  o.spacing = 0.001;
  const PlanResult r = Planner(map, o).plan({11, 2.3, 0}, {16, 1.6, 0});
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.length, 0.3 + 5 + 0.4, 1e-9);
  EXPECT_NEAR(polyline_length(r.path), r.length, 1e-9);
  EXPECT_GE(r.path.size(), 5700u);  // a point every millimetre
}

}  // namespace
}  // namespace laneplan
