// The exact rural-postman oracle (rpp_exact_oracle.hpp, CBC) against Held-Karp on
// small generated garages, and the demo garage's optimum next to plan_lane_tour's
// tour. RppExact.DISABLED_MapFromEnvironment measures a map by hand.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <random>

#include <gtest/gtest.h>

#include "demo_garage.hpp"
#include "laneplan/coverage.hpp"
#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/transform.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"
#include "laneplan/planner.hpp"
#include "rpp_exact_oracle.hpp"
#include "test_maps.hpp"
#include "tour_oracle.hpp"

namespace laneplan {
namespace {

/// The required lanes strongly connected to the first (drive costs both ways).
std::vector<LaneIndex> rpp_strong_part(const Map& map, const std::vector<LaneIndex>& req) {
  if (req.empty()) return req;
  const std::vector<double> from = test::drive_costs(map, req.front());
  std::vector<LaneIndex> out;
  for (LaneIndex r : req)
    if (std::isfinite(from[r]) && std::isfinite(test::drive_costs(map, r)[req.front()]))
      out.push_back(r);
  return out;
}

/// Required costs plus the ATSP over drives between required lanes: a closed
/// route is the required lanes, each first driven once, joined by shortest drives.
double rpp_held_karp(const Map& map, const std::vector<LaneIndex>& req) {
  double base = 0;
  for (LaneIndex r : req) base += map.lane(r).cost;
  return base + test::atsp_held_karp(test::drive_matrix(map, req));
}

GarageSpec rpp_spec(int nlong, int ncross, std::uint64_t seed) {
  GarageSpec s;
  s.long_passages = nlong;
  s.cross_passages = ncross;
  s.width = nlong * 19.0;
  s.length = ncross * 26.0;
  s.occupancy_resolution = 0;
  s.lane_piece_length = 100;  // one piece a passage: few required lanes
  s.seed = seed;
  return s;
}

TEST(RppExact, MatchesHeldKarpOnSmallGarages) {
  int cases = 0, with_cuts = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed)
    for (TourLanes which : {TourLanes::kPassages, TourLanes::kAll}) {
      std::shared_ptr<const Map> map;
      try {
        map = Map::build(generate_garage(rpp_spec(2 + seed % 2, 2 + seed / 2 % 2, seed)));
      } catch (const UsageError&) {
        continue;
      }
      const auto req = rpp_strong_part(*map, test::tour_required(*map, which));
      if (req.empty() || req.size() > 12) continue;
      const double hk = rpp_held_karp(*map, req);
      const test::ExactTour ex = test::exact_lane_tour(*map, req);
      ASSERT_TRUE(ex.solved) << "seed " << seed;
      EXPECT_NEAR(ex.cost, hk, 1e-6 * hk) << "seed " << seed << " lanes " << to_string(which);
      ++cases;
      with_cuts += ex.cut_rounds > 0;
    }
  std::printf("RppExact: %d garages, %d needed subtour cuts\n", cases, with_cuts);
  EXPECT_GE(cases, 20);
  EXPECT_GE(with_cuts, 1);
}

TEST(RppExact, MatchesHeldKarpOnRandomLanesOfTheDemo) {
  const auto map = test::demo_garage();
  const auto all = test::tour_required(*map, TourLanes::kAll);
  std::mt19937_64 rng(11);
  for (int round = 0; round < 12; ++round) {
    std::vector<LaneIndex> req;
    std::sample(all.begin(), all.end(), std::back_inserter(req), 4 + round % 9, rng);
    const double hk = rpp_held_karp(*map, req);
    const test::ExactTour ex = test::exact_lane_tour(*map, req);
    ASSERT_TRUE(ex.solved) << "round " << round;
    EXPECT_NEAR(ex.cost, hk, 1e-6 * hk) << "round " << round;
  }
}

TEST(RppExact, ALaneOffTheStrongPartIsNotSolved) {
  const auto map = test::square_with_dead_end();
  const LaneIndex a = test::find_lane(*map, "a:0"), c = test::find_lane(*map, "c:0");
  const test::ExactTour one = test::exact_lane_tour(*map, {a});
  ASSERT_TRUE(one.solved);
  EXPECT_NEAR(one.cost, 80.0, 1e-9);
  EXPECT_NEAR(test::exact_lane_tour(*map, {a, c}).cost, 80.0, 1e-9);
  EXPECT_FALSE(test::exact_lane_tour(*map, {a, test::find_lane(*map, "dead:0")}).solved);
  EXPECT_TRUE(test::exact_lane_tour(*map, {}).solved);
}

/// Prints the exact optimum of `map`'s passage lanes (those the tour can reach)
/// next to plan_lane_tour's tour; returns the oracle's answer.
test::ExactTour rpp_measure(const std::shared_ptr<const Map>& map, double seconds) {
  const LaneTour tour = plan_lane_tour(Planner(map));
  std::vector<LaneIndex> req;
  for (LaneIndex r : test::tour_required(*map, TourLanes::kPassages))
    if (std::find(tour.unreachable.begin(), tour.unreachable.end(), r) == tour.unreachable.end())
      req.push_back(r);
  const auto t0 = std::chrono::steady_clock::now();
  const test::ExactTour ex = test::exact_lane_tour(*map, req, seconds);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "RppExact: %zu required lanes: optimum %.4f m (%s, %.2f s, %d cut rounds, %d MIPs), tour "
      "%.4f m (%+.2f %%)\n",
      req.size(), ex.cost, ex.solved ? "proven" : "NOT solved", s, ex.cut_rounds, ex.mip_solves,
      tour.tour_cost, 100 * (tour.tour_cost / ex.cost - 1));
  return ex;
}

TEST(RppExact, DemoGarageOptimum) {
  const test::ExactTour ex = rpp_measure(test::demo_garage(), 120);
  ASSERT_TRUE(ex.solved);
  EXPECT_NEAR(ex.cost, 1186.47, 0.01);  // measured independently with HiGHS
}

// The library's tour (its heuristic joins: 116 required lanes are past its exact
// limit) within 1 % of the optimum, and its bound below it.
void expect_within_one_percent(const std::shared_ptr<const Map>& map) {
  const LaneTour t = plan_lane_tour(Planner(map));
  const test::ExactTour ex =
      test::exact_lane_tour(*map, test::tour_required(*map, TourLanes::kPassages), 300);
  ASSERT_TRUE(ex.solved);
  EXPECT_LE(t.tour_cost, 1.01 * ex.cost + 1e-6);
  EXPECT_GE(t.tour_cost, ex.cost - 1e-6);
  EXPECT_LE(t.bound, ex.cost + 1e-6);
  EXPECT_GE(t.bound, t.balance_bound - 1e-6);
}

TEST(RppExact, LaneToursWithinOnePercent) { expect_within_one_percent(test::demo_garage()); }

// The second map, for docs/coverage.md (the oracle takes minutes):
//   build/release/test/laneplan_tests --gtest_also_run_disabled_tests
//     --gtest_filter='RppExact.DISABLED_TurnedThreeByFourBlocks'
TEST(RppExact, DISABLED_TurnedThreeByFourBlocks) {
  GarageSpec spec;
  spec.long_passages = 4, spec.cross_passages = 5, spec.length = 170;
  spec.occupancy_resolution = 0;
  RigidMotion turn;
  turn.angle = 30.0 * std::acos(-1.0) / 180.0;
  turn.shift = {3.0e5 + 0.25, -2.0e5 + 0.5};
  const auto map = Map::build(transformed(generate_garage(spec), turn));
  rpp_measure(map, 3600);
  expect_within_one_percent(map);
}

// LANEPLAN_TOUR_MAP=<map.yaml> build/oracle/test/laneplan_tests
//   --gtest_also_run_disabled_tests --gtest_filter='RppExact.DISABLED_*'
TEST(RppExact, DISABLED_MapFromEnvironment) {
  const char* path = std::getenv("LANEPLAN_TOUR_MAP");
  if (path == nullptr) GTEST_SKIP() << "LANEPLAN_TOUR_MAP is not set";
  EXPECT_TRUE(rpp_measure(Map::build(io::load_map(path)), 3600).solved);
}

}  // namespace
}  // namespace laneplan
