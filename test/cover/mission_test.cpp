// Missions (plan_mission) on the demo garage: the order against every order the
// test enumerates itself, transits equal to plan() between the same points, no
// lethal point, the parts and the figures; bad input; `laneplan cover` on the
// command line.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "demo_garage.hpp"
#include "laneplan/coverage.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"
#include "laneplan/planner.hpp"

namespace laneplan {
namespace {

using test::demo_garage;
using test::kDemoGarage;

using json = nlohmann::json;
using test::CliRun;
using test::q;

std::vector<std::string> parking_ids(const Map& map) {
  std::vector<std::string> ids;
  for (const AreaData& a : map.data().areas)
    if (a.kind == AreaKind::kParking) ids.push_back(a.id);
  return ids;
}

Point2 at(const Path& path, std::size_t i) { return {path[i].x, path[i].y}; }

/// "" when the parts tile the path in order, sweeps and transits alternate as
/// planned, every transit is plan() between its ends, and no point or sweep step
/// is lethal.
std::string check_mission(const Planner& planner, const Mission& m) {
  const Map& map = planner.map();
  if (!m.ok()) return std::string("status ") + to_string(m.status) + ": " + m.message;
  std::size_t next = 0;
  for (const MissionPart& p : m.parts) {
    if (p.first_point != next && !(next > 0 && p.first_point == next - 1))
      return "parts leave a gap";
    next = p.last_point + 1;
    if (p.kind == PartKind::kSweep) {
      for (std::size_t i = p.first_point + 1; i <= p.last_point; ++i)
        if (!map.segment_free(at(m.path, i - 1), at(m.path, i))) return "a sweep step is lethal";
      continue;
    }
    const PlanResult again =
        planner.plan(Pose2{m.path[p.first_point].x, m.path[p.first_point].y, 0},
                     Pose2{m.path[p.last_point].x, m.path[p.last_point].y, 0});
    if (!again.ok() || std::abs(again.cost - p.transit->cost) > 1e-9 * std::max(1.0, again.cost))
      return "a transit differs from plan() between its ends";
  }
  if (next != m.path.size()) return "the parts do not end with the path";
  for (const PathPoint& p : m.path)
    if (map.static_cell({p.x, p.y}) != StaticCell::kFree) return "a path point is not free";
  return "";
}

TEST(Mission, FiveAreasInTheOrderOfLeastTransit) {
  const Planner planner(demo_garage());
  MissionOptions o;
  o.areas = {"K-1-1", "K-3-3-W", "K-5-5-E", "K-9-2", "K-1-7"};
  const Mission m = plan_mission(planner, o);
  ASSERT_EQ(check_mission(planner, m), "");
  EXPECT_TRUE(m.order_exact);
  ASSERT_EQ(m.areas.size(), 5u);
  // The oracle: the sweep ends from the mission, every order and direction
  // enumerated, each transit a plan() of the test's own.
  std::vector<std::pair<Point2, Point2>> ends;  // per area as given: first, last sweep point
  for (const std::string& id : o.areas) {
    for (const MissionPart& p : m.parts) {
      if (p.kind != PartKind::kSweep || m.areas[p.area].id != id) continue;
      Point2 a = at(m.path, p.first_point), b = at(m.path, p.last_point);
      if (m.areas[p.area].reversed) std::swap(a, b);
      ends.push_back({a, b});
    }
  }
  ASSERT_EQ(ends.size(), 5u);
  auto cost = [&](Point2 a, Point2 b) {
    if (a == b) return 0.0;
    const PlanResult r = planner.plan(Pose2{a.x, a.y, 0}, Pose2{b.x, b.y, 0});
    return r.ok() ? r.cost : 1e18;
  };
  std::vector<int> perm(5);
  std::iota(perm.begin(), perm.end(), 0);
  double best = 1e18;
  do {
    for (int dirs = 0; dirs < 32; ++dirs) {
      double total = 0;
      for (int k = 1; k < 5; ++k) {
        const auto& p = ends[perm[k - 1]];
        const auto& n = ends[perm[k]];
        const Point2 exit = (dirs >> (k - 1) & 1) ? p.first : p.second;
        const Point2 entry = (dirs >> k & 1) ? n.second : n.first;
        total += cost(exit, entry);
      }
      best = std::min(best, total);
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  EXPECT_NEAR(m.transit_cost, best, 1e-6 * std::max(1.0, best));
}

TEST(Mission, EveryParkingAreaOfTheDemoWithAStart) {
  const Planner planner(demo_garage());
  MissionOptions o;
  o.areas = parking_ids(*demo_garage());
  o.start = Pose2{8.3, 20.0, 0};
  const Mission m = plan_mission(planner, o);
  ASSERT_EQ(check_mission(planner, m), "");
  EXPECT_FALSE(m.order_exact);  // 40 areas: beyond the exact limit
  EXPECT_EQ(m.areas.size(), o.areas.size());
  EXPECT_DOUBLE_EQ(m.path.front().x, 8.3);
  EXPECT_DOUBLE_EQ(m.path.back().x, 8.3);
  for (const AreaCoverage& a : m.areas) EXPECT_GE(a.coverage, 0.95) << a.id;
  EXPECT_GE(m.coverage, 0.95);
  EXPECT_NEAR(m.length, m.sweep_length + m.transit_length, 1e-3 * m.length);
}

TEST(Mission, InsertionOrderAgainstTheExactOrder) {
  // Beyond exact_limit the order is a heuristic: measured against the DP on
  // random sets of 11 parking areas (docs/coverage.md quotes the figures).
  const Planner planner(demo_garage());
  std::vector<std::string> ids = parking_ids(*demo_garage());
  std::mt19937_64 rng(11);
  double worst = 1, sum = 0;
  const int sets = 8;
  for (int k = 0; k < sets; ++k) {
    std::shuffle(ids.begin(), ids.end(), rng);
    MissionOptions o;
    o.areas.assign(ids.begin(), ids.begin() + 11);
    o.start = Pose2{8.3, 20.0, 0};
    const Mission exact = plan_mission(planner, o);
    o.exact_limit = 1;
    const Mission heuristic = plan_mission(planner, o);
    ASSERT_TRUE(exact.ok() && heuristic.ok());
    EXPECT_TRUE(exact.order_exact);
    EXPECT_FALSE(heuristic.order_exact);
    EXPECT_GE(heuristic.transit_cost, exact.transit_cost - 1e-6);
    const double ratio = heuristic.transit_cost / exact.transit_cost;
    worst = std::max(worst, ratio);
    sum += ratio;
  }
  std::printf(
      "insertion order / exact order, transit cost, %d sets of 11 areas: mean %.4f, "
      "worst %.4f\n",
      sets, sum / sets, worst);
  EXPECT_LE(worst, 1.05);
}

TEST(Mission, BadInputIsAnErrorOrAStatus) {
  const Planner planner(demo_garage());
  MissionOptions o;
  o.areas = {"K-1-1", "no-such-area"};
  EXPECT_THROW(plan_mission(planner, o), UsageError);
  o.areas = {};
  EXPECT_THROW(plan_mission(planner, o), UsageError);
  std::string obstacle;
  for (const AreaData& a : demo_garage()->data().areas)
    if (a.kind == AreaKind::kObstacle) obstacle = a.id;
  o.areas = {obstacle};
  EXPECT_THROW(plan_mission(planner, o), UsageError);
  o.areas = {"K-1-1", "K-1-1"};
  EXPECT_THROW(plan_mission(planner, o), UsageError);
  o.areas = {"K-1-1"};
  for (double w : {0.0, -1.0, std::nan(""), 1e9}) {
    o.width = w;
    EXPECT_THROW(plan_mission(planner, o), UsageError) << w;
  }
  o.width = 0.7;
  o.start = Pose2{0.1, 0.1, 0};  // in the wall
  EXPECT_EQ(plan_mission(planner, o).status, PlanStatus::kStartInObstacle);
  o.start = Pose2{-40, 0, 0};
  EXPECT_EQ(plan_mission(planner, o).status, PlanStatus::kStartOutsideMap);
}

// --- the command line ------------------------------------------------------------------------

TEST(CliCover, LanesTourJson) {
  const CliRun r = test::laneplan("cover " + q(kDemoGarage) + " --lanes");
  ASSERT_EQ(r.code, 0) << test::describe(r);
  const json j = json::parse(r.out);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_GE(j["length"].get<double>(), j["required_length"].get<double>());
  EXPECT_NEAR(j["gap"].get<double>(), j["tour_cost"].get<double>() - j["bound"].get<double>(),
              1e-6);
  EXPECT_GT(j["route"].size(), 100u);
  EXPECT_TRUE(j["route"][0]["lane"].is_string());
  EXPECT_EQ(j["path"][0].size(), 3u);
  const CliRun all = test::laneplan("cover " + q(kDemoGarage) + " --lanes all --start 8.3,20");
  ASSERT_EQ(all.code, 0) << test::describe(all);
  EXPECT_GT(json::parse(all.out)["required"].get<int>(), j["required"].get<int>());
}

TEST(CliCover, AreasMissionJsonAndSvg) {
  const std::string svg = (test::scratch() / "mission.svg").string();
  const CliRun r = test::laneplan("cover " + q(kDemoGarage) +
                                  " --areas K-1-1,K-9-7 --width 0.7 --angle auto --svg " + q(svg));
  ASSERT_EQ(r.code, 0) << test::describe(r);
  const json j = json::parse(r.out);
  EXPECT_EQ(j["areas"].size(), 2u);
  EXPECT_GE(j["coverage"].get<double>(), 0.95);
  bool transit = false;
  for (const json& p : j["path"]) transit |= p[3] == "transit";
  EXPECT_TRUE(transit);
  EXPECT_NE(test::slurp(svg).find("swath"), std::string::npos);
  const CliRun deg = test::laneplan("cover " + q(kDemoGarage) + " --areas K-1-1 --angle 30");
  ASSERT_EQ(deg.code, 0) << test::describe(deg);
  EXPECT_NEAR(json::parse(deg.out)["areas"][0]["angle_deg"].get<double>(), 30.0, 1e-6);
}

TEST(CliCover, BadArgumentsExitTwoAndFailuresOne) {
  for (const std::string& args :
       {std::string(" --areas nope"), std::string(" --areas K-1-1 --width 0"),
        std::string(" --areas K-1-1 --width 1e9"), std::string(" --lanes --areas K-1-1"),
        std::string(""), std::string(" --lanes sideways"), std::string(" --areas K-1-1 --angle x"),
        std::string(" --lanes --start 1,nan")}) {
    const CliRun r = test::laneplan("cover " + q(kDemoGarage) + args);
    EXPECT_EQ(r.code, 2) << args << "\n" << test::describe(r);
    EXPECT_NE(r.err.find("laneplan: "), std::string::npos) << args;
  }
  const CliRun wall = test::laneplan("cover " + q(kDemoGarage) + " --areas K-1-1 --start 0.1,0.1");
  EXPECT_EQ(wall.code, 1) << test::describe(wall);
  EXPECT_NE(wall.err.find("start_in_obstacle"), std::string::npos);
  const CliRun tour = test::laneplan("cover " + q(kDemoGarage) + " --lanes --start 0.1,0.1");
  EXPECT_EQ(tour.code, 1) << test::describe(tour);
}

}  // namespace
}  // namespace laneplan
