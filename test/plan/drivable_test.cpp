// The drivable line (PlannerOptions::min_turn_radius) and the headings of a
// request: Dubins words against a construction by circle tangents written here,
// drivable plans on turned, mirrored and far-moved copies of the demo garage
// (drivable_check.hpp), via-points passed through, a start facing a wall,
// turns in place without the radius, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "demo_garage.hpp"
#include "drivable_check.hpp"
#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/sampling.hpp"
#include "laneplan/demo/transform.hpp"
#include "laneplan/error.hpp"
#include "plan/dubins.hpp"
#include "test_maps.hpp"

namespace laneplan::drivable_test {
namespace {

using test::kPi;

double mod2pi(double a) {
  const double m = std::fmod(a, 2 * kPi);
  return m < 0 ? m + 2 * kPi : m;
}

/// The four arc-straight-arc paths by their circles' tangents: centres left
/// (s = +1) or right (s = -1) of each pose, the straight's heading from the
/// centres' offset. NaN where an inner tangent does not exist.
std::vector<double> tangent_lengths(Pose2 a, Pose2 b, double r) {
  std::vector<double> out;
  for (const int s1 : {1, -1}) {
    for (const int s2 : {1, -1}) {
      const double c1x = a.x - s1 * r * std::sin(a.theta), c1y = a.y + s1 * r * std::cos(a.theta);
      const double c2x = b.x - s2 * r * std::sin(b.theta), c2y = b.y + s2 * r * std::cos(b.theta);
      const double vx = c2x - c1x, vy = c2y - c1y, d = std::hypot(vx, vy), psi = std::atan2(vy, vx);
      double h = psi, straight = d;
      if (s1 != s2) {
        if (d < 2 * r) {
          out.push_back(std::nan(""));
          continue;
        }
        straight = std::sqrt(d * d - 4 * r * r);
        h = psi + s1 * std::atan2(2 * r, straight);  // LSR: +, RSL: -
      }
      const double arc1 = s1 > 0 ? mod2pi(h - a.theta) : mod2pi(a.theta - h);
      const double arc2 = s2 > 0 ? mod2pi(b.theta - h) : mod2pi(h - b.theta);
      out.push_back(r * (arc1 + arc2) + straight);
    }
  }
  return out;
}

TEST(Dubins, EveryArcStraightArcWordMatchesTheTangentConstruction) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> xy(-5, 5), th(-kPi, kPi);
  int compared = 0;
  for (int k = 0; k < 2000; ++k) {
    const double r = k % 2 == 0 ? 0.3 : 1.0;
    const Pose2 a{xy(rng), xy(rng), th(rng)}, b{xy(rng), xy(rng), th(rng)};
    const std::vector<detail::DubinsPath> words = detail::dubins_words(a, b, r);
    ASSERT_FALSE(words.empty());
    for (const double want : tangent_lengths(a, b, r)) {
      if (std::isnan(want)) continue;
      bool found = false;
      for (const detail::DubinsPath& w : words) found = found || std::abs(w.length - want) <= 1e-7;
      EXPECT_TRUE(found) << "k=" << k << " tangent length " << want;
      EXPECT_LE(words.front().length, want + 1e-9) << "k=" << k;
      ++compared;
    }
  }
  EXPECT_GT(compared, 6000);
}

TEST(Dubins, SamplesLieOnTheCurveAndEndOnTheGoal) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> xy(-3, 3), th(-kPi, kPi);
  for (int k = 0; k < 500; ++k) {
    const double r = 0.5;
    const Pose2 a{xy(rng), xy(rng), th(rng)}, b{xy(rng), xy(rng), th(rng)};
    for (const detail::DubinsPath& w : detail::dubins_words(a, b, r)) {
      const std::vector<Pose2> pts = detail::sample_dubins(w, 0.1, 0.1);
      ASSERT_GE(pts.size(), 2u);
      EXPECT_NEAR(pts.back().x, b.x, 1e-9);
      EXPECT_NEAR(pts.back().y, b.y, 1e-9);
      EXPECT_LE(smooth_check::angle_diff(pts.back().theta, b.theta), 1e-9);
      Path p;
      for (const Pose2& q : pts) p.push_back({q.x, q.y, q.theta, kNoLane});
      // Chords of 0.2 r on an arc: (0.1 / sin 0.1) / r = 1.00167 / r.
      EXPECT_LE(smooth_check::max_curvature(p), 1.0017 / r) << "k=" << k;
      for (std::size_t m = 1; m < p.size(); ++m)
        EXPECT_LE(std::hypot(p[m].x - p[m - 1].x, p[m].y - p[m - 1].y), 0.1 + 1e-9);
    }
  }
  // Poses on one line, the same way: the straight between them.
  const auto d = detail::shortest_dubins({1, 1, 0.3},
                                         {1 + 4 * std::cos(0.3), 1 + 4 * std::sin(0.3), 0.3}, 0.5);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->length, 4.0, 1e-9);
}

const test::GarageCopy kCopies[] = {{"turned13", 13, {0, 0}, false},
                                    {"mirrored29", 29, {0, 0}, true},
                                    {"utm31", 31, {500000, 5400000}, false}};

PlannerOptions radius(double r) {
  PlannerOptions o;
  o.min_turn_radius = r;
  return o;
}

class DrivableCopies : public ::testing::TestWithParam<test::GarageCopy> {};

TEST_P(DrivableCopies, RandomHeadingsMeetEveryPromise) {
  const auto map = test::garage_copy(GetParam());
  const auto pts = sample_free_points(*map, 3 * 24, 5);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> th(-kPi, kPi);
  const Planner plain(map);
  int planned = 0, warned = 0;
  for (const double r : {0.3, 0.5, 1.0}) {
    const Planner drive(map, radius(r));
    for (std::size_t i = 0; i + 2 < pts.size(); i += 3) {
      PlanRequest q;
      q.start = {pts[i].x, pts[i].y, th(rng)};
      q.goal = {pts[i + 1].x, pts[i + 1].y, th(rng)};
      q.start_heading = q.goal_heading = true;
      if (i % 2 == 0) q.via.push_back({pts[i + 2].x, pts[i + 2].y, 0});
      const PlanResult a = plain.plan(q), b = drive.plan(q);
      const std::string why = drivable_check::broken(*map, q, b, a, r);
      EXPECT_EQ(why, "") << GetParam().name << " R=" << r << " query " << i / 3;
      planned += b.ok() ? 1 : 0;
      warned += b.warnings.empty() ? 0 : 1;
    }
  }
  EXPECT_GT(planned, 60);
  EXPECT_LE(warned * 10, planned) << "warnings on more than a tenth of the plans";
}

INSTANTIATE_TEST_SUITE_P(Copies, DrivableCopies, ::testing::ValuesIn(kCopies),
                         [](const ::testing::TestParamInfo<test::GarageCopy>& p) {
                           return std::string(p.param.name);
                         });

TEST(Drivable, ViaPointIsPassedThroughNotVisitedBySpur) {
  const auto map = test::demo_garage();
  PlanRequest q;
  q.start = {8.3, 20, 0};
  q.goal = {40, 60, 0};
  q.via = {{30, 60, 0}};
  const PlanResult raw = Planner(map).plan(q), b = Planner(map, radius(0.5)).plan(q);
  ASSERT_TRUE(b.ok()) << b.message;
  EXPECT_EQ(drivable_check::broken(*map, q, b, raw, 0.5), "");
  EXPECT_TRUE(b.warnings.empty());
  // The raw path turns back at the via-point (a spur); the drivable one does not.
  EXPECT_GT(raw.curvature.max, 10.0);
  EXPECT_LE(b.curvature.max, 1.01 / 0.5);
  ASSERT_EQ(b.legs.size(), 2u);
  const PathPoint& joint = b.path[b.legs[0].last_point];
  EXPECT_NEAR(joint.x, 30, 1e-9);
  EXPECT_NEAR(joint.y, 60, 1e-9);
  EXPECT_EQ(b.legs[1].first_point, b.legs[0].last_point);
  EXPECT_NEAR(b.legs[0].length + b.legs[1].length, b.length, 1e-9);
}

TEST(Drivable, StartFacingAWallTurnsInPlaceWithAWarning) {
  // 1 m from the wall, facing it: any turn of radius 1 m comes within 0 m of it.
  const auto map = test::build(test::loop_map());
  PlanRequest q;
  q.start = {10, 1, -kPi / 2};
  q.goal = {10, 8, kPi};
  q.start_heading = q.goal_heading = true;
  const PlanResult raw = Planner(map).plan(q), b = Planner(map, radius(1.0)).plan(q);
  ASSERT_TRUE(b.ok()) << b.message;
  ASSERT_EQ(b.warnings.size(), 1u);
  EXPECT_NE(b.warnings[0].message.find("start"), std::string::npos) << b.warnings[0].message;
  EXPECT_NEAR(b.warnings[0].where.x, 10, 1e-9);
  EXPECT_NEAR(std::abs(b.turn_in_place.start), kPi, 1e-6);
  EXPECT_EQ(b.turn_in_place.goal, 0.0);
  ASSERT_GE(b.path.size(), 2u);
  EXPECT_EQ(b.path[0].x, b.path[1].x);
  EXPECT_NEAR(b.path[0].theta, -kPi / 2, 1e-12);
  // Past the turn in place the line is drivable.
  const Path rest(b.path.begin() + 1, b.path.end());
  EXPECT_LE(smooth_check::max_curvature(rest), 1.01);
  EXPECT_EQ(drivable_check::broken(*map, q, b, raw, 1.0), "");
}

TEST(Headings, WithoutRadiusTheEndsTurnInPlace) {
  const auto map = test::demo_garage();
  PlanRequest q;
  q.start = {8.3, 20, 3.0};
  q.goal = {40, 60, 1.0};
  const PlanResult free = Planner(map).plan(q);
  q.start_heading = q.goal_heading = true;
  const PlanResult r = Planner(map).plan(q);
  ASSERT_TRUE(free.ok() && r.ok());
  EXPECT_EQ(free.turn_in_place.start, 0.0);
  EXPECT_EQ(free.turn_in_place.goal, 0.0);
  ASSERT_EQ(r.path.size(), free.path.size() + 2);
  EXPECT_EQ(r.path.front().theta, 3.0);
  EXPECT_EQ(r.path.back().theta, 1.0);
  const double out = drivable_check::end_chord(free.path, false);
  const double in = drivable_check::end_chord(free.path, true);
  EXPECT_NEAR(r.turn_in_place.start, std::remainder(out - 3.0, 2 * kPi), 1e-12);
  EXPECT_NEAR(r.turn_in_place.goal, std::remainder(1.0 - in, 2 * kPi), 1e-12);
  EXPECT_EQ(r.cost, free.cost);  // turn_weight 0
  EXPECT_EQ(r.length, free.length);
  PlannerOptions weighed;
  weighed.turn_weight = 2.0;
  const PlanResult w = Planner(map, weighed).plan(q);
  const double turns = std::abs(w.turn_in_place.start) + std::abs(w.turn_in_place.goal);
  EXPECT_LE(
      w.cost,
      r.cost + 2.0 * (std::abs(r.turn_in_place.start) + std::abs(r.turn_in_place.goal)) + 1e-9);
  EXPECT_GE(w.cost, free.cost + 2.0 * turns - 1e-9);
}

TEST(Headings, StartOnTheGoalTurnsOnceOrNotAtAll) {
  const auto map = test::demo_garage();
  PlanRequest q;
  q.start = {8.3, 20, 0.5};
  q.goal = {8.3, 20, 2.0};
  q.start_heading = q.goal_heading = true;
  PlannerOptions weighed;
  weighed.turn_weight = 1.0;
  const PlanResult both = Planner(map, weighed).plan(q);
  ASSERT_TRUE(both.ok());
  EXPECT_EQ(both.turn_in_place.start, 0.0);
  EXPECT_NEAR(both.turn_in_place.goal, 1.5, 1e-12);
  EXPECT_NEAR(both.cost, 1.5, 1e-12);
  q.start.theta = std::nan("");  // free, so not read
  q.start_heading = false;
  const PlanResult one = Planner(map, weighed).plan(q);
  ASSERT_TRUE(one.ok());
  EXPECT_EQ(one.turn_in_place.goal, 0.0);
  EXPECT_EQ(one.cost, 0.0);
}

TEST(Headings, BadRadiusOrHeadingIsAUsageErrorNamingIt) {
  const auto map = test::demo_garage();
  for (const double bad : {-0.5, std::nan(""), std::numeric_limits<double>::infinity()}) {
    try {
      Planner p(map, radius(bad));
      ADD_FAILURE() << "accepted " << bad;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("min_turn_radius"), std::string::npos) << e.what();
    }
  }
  PlanRequest q;
  q.start = {8.3, 20, std::nan("")};
  q.goal = {40, 60, 0};
  q.start_heading = true;
  try {
    Planner(map).plan(q);
    ADD_FAILURE() << "accepted a NaN heading";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("start heading"), std::string::npos) << e.what();
  }
  q.start_heading = false;  // a free heading is not read
  EXPECT_TRUE(Planner(map).plan(q).ok());
}

TEST(Headings, CliReportsTurnsAndRefusesANegativeRadius) {
  const std::string map = test::q(test::kDemoGarage);
  const auto ok =
      test::laneplan("plan " + map + " --start 8.3,20,3.14159 --goal 40,60 --format json");
  ASSERT_EQ(ok.code, 0) << test::describe(ok);
  EXPECT_NE(ok.out.find("\"turn_in_place\": {\"start\":-2.45"), std::string::npos)
      << ok.out.substr(0, 3000);
  EXPECT_NE(ok.out.find("\"warnings\": []"), std::string::npos);
  const auto bad =
      test::laneplan("plan " + map + " --start 8.3,20 --goal 40,60 --min-turn-radius -1");
  EXPECT_EQ(bad.code, 2) << test::describe(bad);
  EXPECT_NE(bad.err.find("--min-turn-radius"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace laneplan::drivable_test
