// Lane tours (plan_lane_tour): the postman solver on small graphs against
// exhaustive answers, the demo garage's tour, tours from a start, and the lanes
// that no closed route can drive.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "cover/postman.hpp"
#include "demo_garage.hpp"
#include "laneplan/coverage.hpp"
#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/transform.hpp"
#include "laneplan/io.hpp"
#include "laneplan/planner.hpp"
#include "laneplan/route.hpp"
#include "test_maps.hpp"
#include "tour_oracle.hpp"

namespace laneplan {
namespace {

using test::demo_garage;

using detail::Arc;

// --- the solver on random small graphs ---------------------------------------------------

/// Floyd-Warshall over the arcs (an oracle that shares nothing with the solver).
std::vector<std::vector<double>> all_pairs(std::size_t n, const std::vector<Arc>& arcs) {
  std::vector<std::vector<double>> d(n, std::vector<double>(n, test::kTourInf));
  for (std::size_t v = 0; v < n; ++v) d[v][v] = 0;
  for (const Arc& a : arcs) d[a.from][a.to] = std::min(d[a.from][a.to], a.weight);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
  return d;
}

TEST(Postman, BoundAndOptimumOnRandomStronglyConnectedGraphs) {
  std::mt19937_64 rng(7);
  int optimal = 0, joined = 0;
  double worst = 1;
  for (int round = 0; round < 300; ++round) {
    const std::size_t n = 4 + rng() % 6;
    std::vector<Arc> arcs;
    for (std::size_t v = 0; v < n; ++v)  // a ring keeps it strongly connected
      arcs.push_back({v, (v + 1) % n, static_cast<double>(1 + rng() % 9)});
    for (int extra = 0; extra < static_cast<int>(n); ++extra)
      arcs.push_back({rng() % n, rng() % n, static_cast<double>(1 + rng() % 9)});
    std::vector<std::size_t> req;
    for (std::size_t k = 0; k < arcs.size(); ++k)
      if (rng() % 3 == 0 && req.size() < 9) req.push_back(k);
    if (req.empty()) req.push_back(0);
    const detail::PostmanTour t = detail::solve_postman(n, arcs, req);
    ASSERT_TRUE(t.unreachable.empty());
    // The walk is closed, follows the arcs and drives every required arc.
    ASSERT_FALSE(t.walk.empty());
    double cost = 0;
    for (std::size_t i = 0; i < t.walk.size(); ++i) {
      EXPECT_EQ(arcs[t.walk[i]].to, arcs[t.walk[(i + 1) % t.walk.size()]].from);
      cost += arcs[t.walk[i]].weight;
    }
    EXPECT_NEAR(cost, t.cost, 1e-9);
    for (std::size_t k : req) EXPECT_NE(std::find(t.walk.begin(), t.walk.end(), k), t.walk.end());
    // Oracle: d between required arcs' heads and tails, assignment and ATSP.
    const auto d = all_pairs(n, arcs);
    std::vector<std::vector<double>> m(req.size(), std::vector<double>(req.size()));
    double base = 0;
    for (std::size_t i = 0; i < req.size(); ++i) {
      base += arcs[req[i]].weight;
      for (std::size_t j = 0; j < req.size(); ++j) m[i][j] = d[arcs[req[i]].to][arcs[req[j]].from];
    }
    const double bound = base + test::assignment_dp(m);
    const double opt = base + test::atsp_held_karp(m);
    EXPECT_NEAR(t.balance_bound, bound, 1e-9) << "round " << round;
    EXPECT_GE(t.bound, t.balance_bound - 1e-9) << "round " << round;
    EXPECT_LE(t.bound, opt + 1e-9) << "round " << round;
    // Nine required arcs at most: the exact order (an integer program) is found.
    EXPECT_NEAR(t.cost, opt, 1e-9) << "round " << round;
    EXPECT_NEAR(t.cost, t.bound, 1e-9) << "round " << round;
    optimal += std::abs(t.cost - opt) < 1e-9;
    joined += t.parts > 1;
    worst = std::max(worst, t.cost / opt);
  }
  std::printf("postman on 300 random graphs: %d optimal, %d joined, worst %.4f\n", optimal, joined,
              worst);
  EXPECT_GT(joined, 10);  // the joining was exercised
  EXPECT_EQ(optimal, 300);
}

TEST(Postman, RequiredArcsOffTheMainComponentAreListed) {
  // 0 -> 1 -> 0 (a cycle), 1 -> 2 (a dead end), 3 -> 4 -> 3 (a smaller cycle).
  const std::vector<Arc> arcs = {{0, 1, 1}, {1, 0, 1}, {1, 2, 1}, {3, 4, 0.5}, {4, 3, 0.5}};
  const detail::PostmanTour t = detail::solve_postman(5, arcs, {0, 2, 3});
  EXPECT_EQ(t.unreachable, (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(t.walk, (std::vector<std::size_t>{0, 1}));
  EXPECT_DOUBLE_EQ(t.bound, 2.0);
  EXPECT_THROW(detail::solve_postman(2, arcs, {0}), std::invalid_argument);
  EXPECT_TRUE(detail::solve_postman(5, arcs, {}).walk.empty());
}

// --- the demo garage ----------------------------------------------------------------------

TEST(LaneTour, DemoDrivesEveryPassageLaneInItsDirection) {
  const Planner planner(demo_garage());
  const LaneTour t = plan_lane_tour(planner);
  const auto req = test::tour_required(*demo_garage(), TourLanes::kPassages);
  EXPECT_EQ(test::check_tour_route(*demo_garage(), t, req), "");
  EXPECT_TRUE(t.unreachable.empty());
  EXPECT_EQ(t.required, req.size());
  EXPECT_GE(t.tour_cost, t.bound - 1e-6);
  EXPECT_NEAR(t.gap, t.tour_cost - t.bound, 1e-6);
  EXPECT_NEAR(t.length, t.required_length + t.deadhead, 1e-6);
  // Joining parts costs little here (docs/coverage.md has the figures).
  EXPECT_LT(t.gap, 0.06 * t.bound);
  for (const PathPoint& p : t.path)
    ASSERT_EQ(demo_garage()->static_cell({p.x, p.y}), StaticCell::kFree);
}

// The tour's lanes, in order, are the road it drives: each the previous one's
// successor (round to the first), and their lengths with the gaps between them add
// up to the tour's length; the same on a garage of 3 x 4 blocks turned by 30°.
/// The route as written (laneplan/route.hpp): the tour's lanes in order, each
/// whole, gaps between them only, and the steps add up to the length.
void expect_route_is_driven(const Map& map, const LaneTour& t) {
  const std::vector<RouteStep> steps = driven_route(map, t);
  double sum = 0;
  std::vector<LaneIndex> lanes;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    sum += steps[i].length;
    if (steps[i].kind == RouteStepKind::kLane) lanes.push_back(steps[i].lane);
    if (steps[i].kind == RouteStepKind::kGap) {
      EXPECT_TRUE(i > 0 && steps[i - 1].kind == RouteStepKind::kLane) << i;
    }
  }
  EXPECT_NEAR(sum, t.length, 1e-6 * t.length);
  if (!t.leg_out) {
    EXPECT_EQ(lanes, t.lanes);
  }
}

void expect_lanes_add_up(const Map& map, const LaneTour& t) {
  ASSERT_TRUE(t.ok()) << t.message;
  double sum = 0;
  for (std::size_t k = 0; k < t.lanes.size(); ++k) {
    const Lane& a = map.lane(t.lanes[k]);
    const Lane& b = map.lane(t.lanes[(k + 1) % t.lanes.size()]);
    const auto& next = map.successors(a.index);
    EXPECT_NE(std::find(next.begin(), next.end(), b.index), next.end())
        << a.name << " -> " << b.name;
    sum += a.length + std::hypot(b.start.x - a.end.x, b.start.y - a.end.y);
  }
  EXPECT_NEAR(sum, t.length, 1e-6 * t.length);
  expect_route_is_driven(map, t);
}

TEST(LaneTour, LanesAddUpToTheLength) {
  expect_lanes_add_up(*demo_garage(), plan_lane_tour(Planner(demo_garage())));
  GarageSpec spec;
  spec.long_passages = 4;
  spec.cross_passages = 5;
  spec.width = 4 * 19.0;
  spec.length = 5 * 24.0;
  spec.occupancy_resolution = 0;
  RigidMotion turn;
  turn.angle = 30 * 3.14159265358979323846 / 180;
  const auto turned = Map::build(transformed(generate_garage(spec), turn));
  expect_lanes_add_up(*turned, plan_lane_tour(Planner(turned)));
}

TEST(LaneTour, AllLanesIncludesTheTurns) {
  const Planner planner(demo_garage());
  const LaneTour passages = plan_lane_tour(planner);
  LaneTourOptions o;
  o.lanes = TourLanes::kAll;
  const LaneTour all = plan_lane_tour(planner, o);
  const auto req = test::tour_required(*demo_garage(), TourLanes::kAll);
  EXPECT_EQ(test::check_tour_route(*demo_garage(), all, req), "");
  EXPECT_GT(all.required, passages.required);
  EXPECT_GE(all.bound, passages.bound);
}

TEST(LaneTour, FromAStartLeavesAndReturnsThere) {
  const Planner planner(demo_garage());
  LaneTourOptions o;
  o.start = Pose2{8.3, 20.0, 0};
  const LaneTour t = plan_lane_tour(planner, o);
  const auto req = test::tour_required(*demo_garage(), TourLanes::kPassages);
  ASSERT_EQ(test::check_tour_route(*demo_garage(), t, req), "");
  EXPECT_DOUBLE_EQ(t.path.front().x, 8.3);
  EXPECT_DOUBLE_EQ(t.path.front().y, 20.0);
  ASSERT_TRUE(t.leg_out && t.leg_back);
  EXPECT_TRUE(t.leg_out->ok() && t.leg_back->ok());
  expect_route_is_driven(*demo_garage(), t);
  // The legs replace one connection of the closed tour.
  EXPECT_GE(t.cost, t.tour_cost - 0.5);
  EXPECT_LE(t.cost, t.tour_cost + t.leg_out->cost + t.leg_back->cost);
}

TEST(LaneTour, BadStartsAreStatuses) {
  const Planner planner(demo_garage());
  LaneTourOptions o;
  o.start = Pose2{-50, -50, 0};
  EXPECT_EQ(plan_lane_tour(planner, o).status, PlanStatus::kStartOutsideMap);
  o.start = Pose2{0.1, 0.1, 0};  // in the wall
  EXPECT_EQ(plan_lane_tour(planner, o).status, PlanStatus::kStartInObstacle);
}

TEST(LaneTour, ADeadEndLaneIsListedNotDriven) {
  const auto map = test::square_with_dead_end();
  const LaneTour t = plan_lane_tour(Planner(map));
  ASSERT_TRUE(t.ok()) << t.message;
  ASSERT_EQ(t.unreachable.size(), 1u);
  EXPECT_EQ(map->lane(t.unreachable[0]).name, "dead:0");
  EXPECT_EQ(t.lanes.size(), 4u);
  EXPECT_NEAR(t.tour_cost, 80.0, 1e-9);
  EXPECT_EQ(t.parts, 1u);
  EXPECT_NEAR(t.gap, 0.0, 1e-9);
}

TEST(LaneTour, NoLaneIsNoPath) {
  MapData d;
  d.areas.push_back(test::area(AreaKind::kPassage, "P", test::rect(0, 0, 10, 10)));
  const LaneTour t = plan_lane_tour(Planner(test::build(test::finish(std::move(d)))));
  EXPECT_EQ(t.status, PlanStatus::kNoPath);
  EXPECT_FALSE(t.message.empty());
}

}  // namespace
}  // namespace laneplan
