// Metrics of docs/design.md §3.12 against hand-computed values.
#include <cmath>

#include <gtest/gtest.h>

#include "laneplan/metrics.hpp"
#include "laneplan/planner.hpp"
#include "test_maps.hpp"

namespace laneplan {
namespace {

using test::area;
using test::build;
using test::finish;
using test::lane;
using test::rect;

//   B: (10,4) <---------- (0,4)
//   A: (0,0)  ----------> (10,0)
std::shared_ptr<const Map> two_way() {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-2, -2, 12, 6)));
  d.lanes.push_back(lane("A", {{0, 0}, {10, 0}}));
  d.lanes.push_back(lane("B", {{10, 4}, {0, 4}}));
  return build(finish(d));
}

TEST(Metrics, HandComputed) {
  auto map = two_way();
  // Points at y = 1 heading east (along A), y = 3 heading east (against B).
  const std::vector<Pose2> path = {{2, 1, 0}, {5, 1, 0}, {5, 3, 0}, {8, 3, 0}};
  const PathMetrics m = compute_metrics(*map, path);
  EXPECT_NEAR(m.length, 3 + 2 + 3, 1e-12);
  EXPECT_NEAR(m.d_e, 1.0, 1e-12);
  EXPECT_NEAR(m.theta_e, M_PI / 2, 1e-12);  // two points at 0, two at pi
  EXPECT_EQ(m.points, 4u);
}

// With PlannerOptions::metrics, Planner::plan fills PlanResult::metrics with
// compute_metrics of its path; a failure, with those of the empty path. Without
// it, none.
TEST(Metrics, PlanResultCarriesThemWithTheOption) {
  auto map = two_way();
  EXPECT_FALSE(Planner(map).plan({1, 0.5, 0}, {9, 0.5, 0}).metrics);
  PlannerOptions o;
  o.metrics = true;
  const Planner planner(map, o);
  const PlanResult r = planner.plan({1, 0.5, 0}, {9, 0.5, 0});
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_TRUE(r.metrics);
  const PathMetrics m = compute_metrics(*map, r.path);
  EXPECT_EQ(r.metrics->length, m.length);
  EXPECT_EQ(r.metrics->d_e, m.d_e);
  EXPECT_EQ(r.metrics->theta_e, m.theta_e);
  EXPECT_EQ(r.metrics->points, r.path.size());
  EXPECT_GT(r.metrics->length, 7.9);
  const PlanResult off = planner.plan({1, 0.5, 0}, {100, 0.5, 0});
  ASSERT_FALSE(off.ok());
  ASSERT_TRUE(off.metrics);
  EXPECT_EQ(off.metrics->points, 0u);
  EXPECT_EQ(off.metrics->length, 0.0);
}

// A point equidistant from A and B (y = 2) takes the smaller angle, whatever the
// order of the lanes.
TEST(Metrics, TiesTakeTheSmallestAngle) {
  auto map = two_way();
  const PathMetrics m = compute_metrics(*map, std::vector<Pose2>{{5, 2, M_PI}});
  EXPECT_NEAR(m.d_e, 2.0, 1e-12);
  EXPECT_NEAR(m.theta_e, 0.0, 1e-12);
}

TEST(Metrics, AngleDifferenceWraps) {
  EXPECT_NEAR(angle_difference(3.1, -3.1), 2 * M_PI - 6.2, 1e-12);
  EXPECT_NEAR(angle_difference(0, 3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(angle_difference(-M_PI / 2, M_PI / 2), M_PI, 1e-12);
}

TEST(Metrics, EmptyPathAndNoLanes) {
  auto map = two_way();
  EXPECT_EQ(compute_metrics(*map, std::vector<Pose2>{}).length, 0.0);
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(0, 0, 1, 1)));
  auto empty = build(finish(d));
  const PathMetrics m = compute_metrics(*empty, std::vector<Pose2>{{0.5, 0.5, 0}, {0.6, 0.5, 0}});
  EXPECT_NEAR(m.length, 0.1, 1e-12);
  // No lane: the lane errors are not defined, not 0.
  EXPECT_TRUE(std::isnan(m.d_e));
  EXPECT_TRUE(std::isnan(m.theta_e));
}

}  // namespace
}  // namespace laneplan
