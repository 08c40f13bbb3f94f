// The reference line (src/plan/smoothing.cpp): discrete curvature of known
// shapes, and smoothed legs checked against every hard limit with geometry
// written here, not the smoother's own helpers.
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "laneplan/demo/garage.hpp"
#include "laneplan/planner.hpp"
#include "plan/smoothing.hpp"
#include "smooth_check.hpp"
#include "test_maps.hpp"

namespace laneplan {
namespace {

using detail::curvature_of;
using detail::smooth_leg;

using smooth_check::angle_diff;
using smooth_check::broken_limit;
using smooth_check::kPi;
using smooth_check::length;
using smooth_check::max_curvature;
using smooth_check::seg_dist;
using smooth_check::to_polyline;
using smooth_check::travel;

double largest_move(const Path& a, const Path& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    m = std::max(m, std::hypot(a[i].x - b[i].x, a[i].y - b[i].y));
  return m;
}

/// Points from a to b every `step` (a included, b not), on `lane`.
void add_run(Path& p, Point2 a, Point2 b, LaneIndex lane, double step = 0.1) {
  const double len = std::hypot(b.x - a.x, b.y - a.y), theta = std::atan2(b.y - a.y, b.x - a.x);
  const int n = static_cast<int>(std::ceil(len / step - 1e-9));
  for (int s = 0; s < n; ++s)
    p.push_back({a.x + (b.x - a.x) * s / n, a.y + (b.y - a.y) * s / n, theta, lane});
}

Path polyline(const std::vector<Point2>& v, double step = 0.1) {
  Path p;
  for (std::size_t i = 0; i + 1 < v.size(); ++i) add_run(p, v[i], v[i + 1], kNoLane, step);
  p.push_back({v.back().x, v.back().y, p.empty() ? 0.0 : p.back().theta, kNoLane});
  return p;
}

// --- curvature of known shapes ---------------------------------------------------

TEST(CurvatureTest, StraightLineIsZero) {
  const PathCurvature c = curvature_of(polyline({{0, 1}, {3, 1}}));  // exactly collinear
  EXPECT_EQ(c.max, 0.0);
  EXPECT_EQ(c.rms, 0.0);
  const PathCurvature d = curvature_of(polyline({{0, 0}, {3, 4}}));  // up to rounding
  EXPECT_LT(d.max, 1e-9);
  EXPECT_LT(d.rms, 1e-9);
}

TEST(CurvatureTest, RightAngleCornerIsQuarterTurnOverSpacing) {
  const Path p = polyline({{0, 0}, {1, 0}, {1, 1}});  // 21 points, one corner
  ASSERT_EQ(p.size(), 21u);
  const PathCurvature c = curvature_of(p);
  EXPECT_NEAR(c.max, (kPi / 2) / 0.1, 1e-9);
  EXPECT_NEAR(c.rms, (kPi / 2) / 0.1 / std::sqrt(19.0), 1e-9);
}

TEST(CurvatureTest, FinelySampledCircleIsOneOverRadius) {
  const double r = 5;
  Path p;
  for (int i = 0; i <= 2000; ++i) {
    const double a = 1.5 * kPi * i / 2000;  // three quarters, 0.0118 m apart
    p.push_back({3 + r * std::cos(a), -2 + r * std::sin(a), 0, kNoLane});
  }
  const PathCurvature c = curvature_of(p);
  EXPECT_NEAR(c.max, 1 / r, 1e-5);
  EXPECT_NEAR(c.rms, 1 / r, 1e-5);
}

TEST(CurvatureTest, UTurnIsPiOverSpacing) {
  const PathCurvature c = curvature_of(polyline({{0, 0}, {0.1, 0}, {0, 0}}));
  EXPECT_NEAR(c.max, kPi / 0.1, 1e-9);
}

TEST(CurvatureTest, FewOrDuplicatePointsCountNothing) {
  for (const Path& p :
       {Path{}, Path{{1, 2, 0, kNoLane}}, Path{{0, 0, 0, kNoLane}, {1, 0, 0, kNoLane}},
        // every interior point touches a zero-length segment
        Path{{0, 0, 0, kNoLane}, {1, 0, 0, kNoLane}, {1, 0, 0, kNoLane}, {1, 1, 0, kNoLane}}}) {
    const PathCurvature c = curvature_of(p);
    EXPECT_EQ(c.max, 0.0);
    EXPECT_EQ(c.rms, 0.0);
  }
}

// --- smoothing on a hand-made map: a cut onto lane L, which turns left ------------

/// Passage 30 x 30 m, lane "L" from (2,10) east to x = 15, then north: at a right
/// angle, or chamfered into two 45 degree turns like the garage's turning lanes.
std::shared_ptr<const Map> corner_map(bool chamfer) {
  MapData d;
  d.areas.push_back(test::area(AreaKind::kPassage, "P", test::rect(0, 0, 30, 30)));
  d.lanes.push_back(chamfer ? test::lane("L", {{2, 10}, {14, 10}, {15, 11}, {15, 25}})
                            : test::lane("L", {{2, 10}, {15, 10}, {15, 25}}));
  return test::build(test::finish(std::move(d)));
}

/// A start cut (5,6) -> (5,10) at a right angle onto L, then L to (15,20).
Path corner_raw(const Map& map) {
  Path p;
  add_run(p, {5, 6}, {5, 10}, kNoLane);
  Point2 from{5, 10};
  for (LaneIndex i = 0; i < static_cast<LaneIndex>(map.lane_count()); ++i) {
    const Point2 to =
        i + 1 < static_cast<LaneIndex>(map.lane_count()) ? map.lane(i).end : Point2{15, 20};
    add_run(p, from, to, i);
    from = to;
  }
  p.push_back({from.x, from.y, kPi / 2, static_cast<LaneIndex>(map.lane_count()) - 1});
  return p;
}

const detail::SegmentTest kAnyFree = [](Point2, Point2) { return true; };

TEST(SmoothTest, CornersMeetEveryLimitAndGetRounder) {
  const auto map = corner_map(true);
  const Path raw = corner_raw(*map);
  const PlannerOptions o;
  const Path out = smooth_leg(*map, raw, o, kAnyFree);
  EXPECT_EQ(broken_limit(*map, raw, out, o, kAnyFree), "");
  EXPECT_GT(largest_move(raw, out), 0.05);
  EXPECT_LT(max_curvature(out), 0.5 * max_curvature(raw));
  // At a joint with another leg the end's neighbour stays too (the turn there
  // spans both legs); at a plain start or goal it may move.
  const Path joined = smooth_leg(*map, raw, o, kAnyFree, detail::LegJoints{true, true});
  EXPECT_EQ(broken_limit(*map, raw, joined, o, kAnyFree), "");
  for (const std::size_t i : {std::size_t{1}, raw.size() - 2}) {
    EXPECT_EQ(joined[i].x, raw[i].x);
    EXPECT_EQ(joined[i].y, raw[i].y);
  }
  EXPECT_TRUE(out[1].x != raw[1].x || out[1].y != raw[1].y ||
              out[raw.size() - 2].x != raw[raw.size() - 2].x ||
              out[raw.size() - 2].y != raw[raw.size() - 2].y);
}

// A right-angle turn between lanes: within 30 degrees of both lanes it can only
// be rounded by a kink of 30 degrees, so the heading limit decides the result.
TEST(SmoothTest, HeadingLimitBinds) {
  const auto map = corner_map(false);
  const Path raw = corner_raw(*map);
  PlannerOptions loose;
  loose.smooth_max_heading = kPi / 2;
  PlannerOptions tight = loose;
  tight.smooth_max_heading = kPi / 12;
  const Path a = smooth_leg(*map, raw, loose, kAnyFree), b = smooth_leg(*map, raw, tight, kAnyFree);
  EXPECT_EQ(broken_limit(*map, raw, a, loose, kAnyFree), "");
  EXPECT_EQ(broken_limit(*map, raw, b, tight, kAnyFree), "");
  // Without the tight limit a lane point turns further off its lane.
  EXPECT_NE(broken_limit(*map, raw, a, tight, kAnyFree), "");
  EXPECT_GT(largest_move(raw, b), 0.02);
}

TEST(SmoothTest, OffsetLimitBinds) {
  const auto map = corner_map(true);
  const Path raw = corner_raw(*map);
  PlannerOptions loose;
  loose.smooth_max_offset = 2.0;
  PlannerOptions tight = loose;
  tight.smooth_max_offset = 0.05;
  const Path a = smooth_leg(*map, raw, loose, kAnyFree), b = smooth_leg(*map, raw, tight, kAnyFree);
  EXPECT_EQ(broken_limit(*map, raw, a, loose, kAnyFree), "");
  EXPECT_EQ(broken_limit(*map, raw, b, tight, kAnyFree), "");
  EXPECT_GT(largest_move(raw, a), 0.05);
  EXPECT_GT(largest_move(raw, b), 0.01);
}

TEST(SmoothTest, FreeTestIsHonoured) {
  const auto map = corner_map(true);
  const Path raw = corner_raw(*map);
  const PlannerOptions o;
  const Path plain = smooth_leg(*map, raw, o, kAnyFree);
  // A post where the plain result cuts the lane's first turn at (14, 10) furthest.
  std::size_t cut = 0;
  for (std::size_t i = 0; i < plain.size(); ++i)
    if (std::abs(plain[i].x - 14) < 0.7 && std::abs(plain[i].y - 10) < 0.7 &&
        to_polyline(plain[i], raw) > to_polyline(plain[cut], raw))
      cut = i;
  const PathPoint post = plain[cut];
  ASSERT_GT(to_polyline(post, raw), 0.1);  // clear of the raw leg
  const detail::SegmentTest free = [post](Point2 a, Point2 b) {
    return seg_dist(post.x, post.y, {a.x, a.y, 0, kNoLane}, {b.x, b.y, 0, kNoLane}) > 0.05;
  };
  ASSERT_NE(broken_limit(*map, raw, plain, o, free), "");
  const Path out = smooth_leg(*map, raw, o, free);
  EXPECT_EQ(broken_limit(*map, raw, out, o, free), "");
  EXPECT_GT(largest_move(raw, out), 0.05);  // the rest is still smoothed
  EXPECT_LT(max_curvature(out), max_curvature(raw));
}

TEST(SmoothTest, RefusingEverythingReturnsRaw) {
  const auto map = corner_map(true);
  const Path raw = corner_raw(*map);
  const Path out = smooth_leg(*map, raw, PlannerOptions{}, [](Point2, Point2) { return false; });
  ASSERT_EQ(out.size(), raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    EXPECT_EQ(out[i].x, raw[i].x);
    EXPECT_EQ(out[i].y, raw[i].y);
    EXPECT_EQ(out[i].theta, raw[i].theta);
    EXPECT_EQ(out[i].lane, raw[i].lane);
  }
}

TEST(SmoothTest, StraightLegStaysStraight) {
  const auto map = corner_map(true);
  const Path raw = polyline({{1, 1}, {9, 7}});
  const Path out = smooth_leg(*map, raw, PlannerOptions{}, kAnyFree);
  EXPECT_EQ(broken_limit(*map, raw, out, PlannerOptions{}, kAnyFree), "");
  EXPECT_LT(largest_move(raw, out), 1e-9);
}

TEST(SmoothTest, DegenerateInputs) {
  const auto map = corner_map(true);
  const PlannerOptions o;
  for (const Path& raw :
       {Path{}, Path{{1, 1, 0.3, kNoLane}}, Path{{1, 1, 0.3, kNoLane}, {2, 1, 0, kNoLane}}}) {
    const Path out = smooth_leg(*map, raw, o, kAnyFree);
    ASSERT_EQ(out.size(), raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) EXPECT_EQ(out[i].x, raw[i].x);
  }
  // Repeated points (the corner twice, the end three times, a leg of one spot).
  Path dup = polyline({{0, 0}, {2, 0}, {2, 2}});
  dup.insert(dup.begin() + 20, dup[20]);
  dup.push_back(dup.back());
  dup.push_back(dup.back());
  const Path out = smooth_leg(*map, dup, o, kAnyFree);
  EXPECT_EQ(broken_limit(*map, dup, out, o, kAnyFree), "");
  EXPECT_EQ(out[20].x, out[21].x);  // still one spot
  EXPECT_EQ(out[20].y, out[21].y);
  const Path spot(5, PathPoint{3, 3, 1.0, kNoLane});
  const Path still = smooth_leg(*map, spot, o, kAnyFree);
  ASSERT_EQ(still.size(), 5u);
  for (const PathPoint& q : still) EXPECT_TRUE(q.x == 3 && q.y == 3 && q.theta == 1.0);
  // A point that is not finite: nothing invented, nothing thrown.
  Path bad = polyline({{0, 0}, {1, 0}, {1, 1}});
  bad[5].x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NO_THROW(smooth_leg(*map, bad, o, kAnyFree));
  EXPECT_EQ(smooth_leg(*map, bad, o, kAnyFree).size(), bad.size());
}

TEST(SmoothTest, OptionsAtTheirBoundsAndBeyond) {
  const auto map = corner_map(true);
  const Path raw = corner_raw(*map);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [offset, heading, pull] :
       std::vector<std::tuple<double, double, double>>{{10, kPi / 2, 1e-6},
                                                       {0.3, 0, 1e6},
                                                       {1e-9, 0.5, 0.001},
                                                       {0, 0.5, 0.001},
                                                       {nan, 0.5, 0.001},
                                                       {0.3, nan, 0.001},
                                                       {0.3, 0.5, nan},
                                                       {0.3, 0.5, -1}}) {
    PlannerOptions o;
    o.smooth_max_offset = offset;
    o.smooth_max_heading = heading;
    o.smooth_pull = pull;
    const Path out = smooth_leg(*map, raw, o, kAnyFree);
    if (std::isnan(offset + heading + pull) || !(offset > 0) || !(pull > 0)) {
      EXPECT_EQ(largest_move(raw, out), 0.0);  // nothing to go by: raw
      continue;
    }
    EXPECT_EQ(broken_limit(*map, raw, out, o, kAnyFree), "")
        << offset << " " << heading << " " << pull;
  }
  // A lane index the map does not have counts as no lane.
  Path odd = raw;
  odd[10].lane = 12345;
  EXPECT_EQ(smooth_leg(*map, odd, PlannerOptions{}, kAnyFree).size(), odd.size());
}

// --- a planned leg on the demo garage ---------------------------------------------

TEST(SmoothTest, GarageLegWithCutCornersMeetsEveryLimit) {
  const auto map = Map::build(generate_garage(GarageSpec{}));
  // From a parking area onto L2-S1, turning right in X-2-2 and left in X-3-2
  // (turning lanes), into another parking area: cuts at right angles at both ends.
  const PlanResult r = Planner(map).plan({20.0, 30.0, 0}, {38.0, 75.0, 0});
  ASSERT_TRUE(r.ok()) << r.message;
  const PlannerOptions o;
  const detail::SegmentTest free = [&](Point2 a, Point2 b) { return map->segment_free(a, b); };
  const Path out = smooth_leg(*map, r.path, o, free);
  // The raw leg itself meets the option's heading limit everywhere.
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    if (r.path[i].lane == kNoLane) continue;
    ASSERT_LE(angle_diff(travel(r.path, i), map->lane(r.path[i].lane).heading),
              o.smooth_max_heading + 1e-9);
  }
  EXPECT_EQ(broken_limit(*map, r.path, out, o, free), "");
  EXPECT_LT(max_curvature(out), 0.5 * max_curvature(r.path));
  EXPECT_LT(curvature_of(out).rms, curvature_of(r.path).rms);
  EXPECT_NEAR(curvature_of(out).max, max_curvature(out), 1e-9);
}

// Found by proptest/smooth_prop.cpp: with a heading limit of 0 the lane points
// stay put and a tiny offset or pull leaves kinks or a detour beside the cut,
// which only the curvature (first query) and length (second) limits catch; the
// second query's leg ends up raw.
TEST(SmoothTest, TightLimitsOnASmallGarage) {
  GarageSpec spec;
  spec.width = 34;
  spec.length = 40;
  spec.long_passages = spec.cross_passages = 2;
  spec.occupancy_resolution = 0;
  const auto map = Map::build(generate_garage(spec));
  const detail::SegmentTest free = [&](Point2 a, Point2 b) { return map->segment_free(a, b); };
  struct Query {
    Pose2 s, g;
    double offset, pull;
  };
  for (const Query& q : {Query{{16.123889, 37.977629, 0}, {4.250947, 9.472522, 0}, 0.01, 1e-4},
                         Query{{27.304732, 16.645334, 0}, {24.218917, 13.953747, 0}, 0.11, 1e-4}}) {
    const PlanResult r = Planner(map).plan(q.s, q.g);
    ASSERT_TRUE(r.ok()) << r.message;
    PlannerOptions o;
    o.smooth_max_heading = 0;
    o.smooth_max_offset = q.offset;
    o.smooth_pull = q.pull;
    const Path out = smooth_leg(*map, r.path, o, free);
    EXPECT_EQ(broken_limit(*map, r.path, out, o, free), "");
  }
}

}  // namespace
}  // namespace laneplan
