// Exact clearance (docs/design.md §3.15, "Clearance"): on copies of the demo garage
// turned, mirrored and moved far from the origin (the raster no longer along the
// polygons' edges), no point of any output comes closer than robot_radius to an
// obstacle polygon: plans (Case 1, Case 2, mixed, via legs, smoothed, the
// fallback round a closure), area sweeps with their joins, the mission's
// transits and the lane tour. Distances by the test's own code, exact between
// each output segment and each obstacle edge. (Before the static layer kept its
// cells clear of the polygons, sweep joins came to 0.306 m of a pillar for a
// radius of 0.35 m on the copy turned by 30°.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "clearance_check.hpp"
#include "cover/area_sweep.hpp"
#include "demo_garage.hpp"
#include "laneplan/coverage.hpp"
#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/sampling.hpp"
#include "laneplan/demo/transform.hpp"
#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"
#include "test_maps.hpp"

namespace laneplan {
namespace {

using test::kPi;
using test::path_clearance;
using test::points_clearance;

constexpr double kSlack = 1e-5;  // the documented geometry tolerance

const test::GarageCopy kCopies[] = {{"turned30", 30, {0, 0}, false},
                                    {"mirrored29", 29, {0, 0}, true},
                                    {"utm13", 13, {500000, 5400000}, false}};

class Clearance : public ::testing::TestWithParam<test::GarageCopy> {
 protected:
  std::shared_ptr<const Map> map = test::garage_copy(GetParam());
  double r = map->options().robot_radius;
};

TEST_P(Clearance, SweepsAndTheirJoinsKeepTheRadius) {
  detail::SweepParams params;
  params.width = 0.7;
  int swept = 0;
  for (std::size_t a = 0; a < map->data().areas.size(); ++a) {
    const AreaKind kind = map->data().areas[a].kind;
    if (kind != AreaKind::kParking && kind != AreaKind::kIntersection) continue;
    const detail::AreaSweep s = detail::sweep_area(*map, a, params);
    ++swept;
    EXPECT_GE(points_clearance(map->data(), s.path), r - kSlack) << map->data().areas[a].id;
    for (const std::vector<Point2>& swath : s.swaths)
      EXPECT_GE(points_clearance(map->data(), swath), r - kSlack) << map->data().areas[a].id;
  }
  EXPECT_GT(swept, 20);
}

// Random starts and goals in passages, parking areas and intersections: every
// case of the planner, raw and smoothed, and requests through a via-point.
TEST_P(Clearance, PlansKeepTheRadius) {
  SampleOptions so;
  so.intersections = true;
  const std::vector<Point2> pts = sample_free_points(*map, 120, 11, so);
  PlannerOptions smooth;
  smooth.smooth = true;
  const Planner raw(map), smoothed(map, smooth);
  int ok = 0;
  for (std::size_t k = 0; k + 2 < pts.size(); k += 3) {
    PlanRequest req;
    req.start = {pts[k].x, pts[k].y, 0};
    req.goal = {pts[k + 1].x, pts[k + 1].y, 0};
    if (k % 2 == 1) req.via = {{pts[k + 2].x, pts[k + 2].y, 0}};
    for (const Planner* p : {&raw, &smoothed}) {
      const PlanResult res = p->plan(req);
      if (!res.ok()) continue;
      ++ok;
      EXPECT_GE(path_clearance(map->data(), res.path), r - kSlack)
          << "query " << k << (p == &smoothed ? " smoothed" : "");
    }
  }
  EXPECT_GT(ok, 60);
}

// Every lane closed: each plan runs on the whole-map grid (the fallback).
TEST_P(Clearance, FallbackKeepsTheRadius) {
  PlanRequest req;
  for (const LaneData& l : map->data().lanes) req.closed_lanes.push_back(l.id);
  const std::vector<Point2> pts = sample_free_points(*map, 16, 5);
  const Planner planner(map);
  int fallback = 0;
  for (std::size_t k = 0; k + 1 < pts.size(); k += 2) {
    req.start = {pts[k].x, pts[k].y, 0};
    req.goal = {pts[k + 1].x, pts[k + 1].y, 0};
    const PlanResult res = planner.plan(req);
    if (!res.ok()) continue;
    fallback += res.plan_case == PlanCase::kFallback;
    EXPECT_GE(path_clearance(map->data(), res.path), r - kSlack) << "query " << k;
  }
  EXPECT_GT(fallback, 4);
}

TEST_P(Clearance, MissionTransitsAndTheLaneTourKeepTheRadius) {
  const Planner planner(map);
  MissionOptions mo;
  for (const AreaData& a : map->data().areas)
    if (a.kind == AreaKind::kParking && mo.areas.size() < 5) mo.areas.push_back(a.id);
  const Point2 s = sample_free_points(*map, 1, 3).front();
  mo.start = Pose2{s.x, s.y, 0};
  const Mission m = plan_mission(planner, mo);
  ASSERT_TRUE(m.ok()) << m.message;
  EXPECT_GE(path_clearance(map->data(), m.path), r - kSlack);
  const LaneTour t = plan_lane_tour(planner);
  ASSERT_EQ(t.status, PlanStatus::kOk);
  EXPECT_GE(path_clearance(map->data(), t.path), r - kSlack);
}

#ifdef LANEPLAN_SANITIZED
// Under the sanitizers, which look for memory and UB errors, one copy: turned and
// far from the origin (test/CMakeLists.txt); the release run has all three.
INSTANTIATE_TEST_SUITE_P(Demo, Clearance, ::testing::Values(kCopies[2]),
                         [](const ::testing::TestParamInfo<test::GarageCopy>& i) {
                           return i.param.name;
                         });
#else
INSTANTIATE_TEST_SUITE_P(Demo, Clearance, ::testing::ValuesIn(kCopies),
                         [](const ::testing::TestParamInfo<test::GarageCopy>& i) {
                           return i.param.name;
                         });
#endif

}  // namespace
}  // namespace laneplan
