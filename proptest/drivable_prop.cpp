// Properties of the drivable line (PlannerOptions::min_turn_radius) on random
// garages, each turned, moved far from the origin or mirrored, with random
// headings at both ends, points in intersections in half the garages, a
// via-point in some queries and R in {0.3, 0.5, 1.0}:
// where the plan has no warning its discrete curvature is within 1/R + 1 %;
// always the given headings within 1 degree, exact clearance of robot_radius,
// every point in a passable area, via-points on the path and the cost never
// below the plan without the radius (test/drivable_check.hpp, geometry written
// there). A plan whose map makes the radius impossible must say so: no warning
// means the bound holds.
//
// Reproduce a RapidCheck run with RC_PARAMS="reproduce=..." as printed.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "drivable_check.hpp"
#include "garage_gen.hpp"
#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/sampling.hpp"
#include "laneplan/demo/transform.hpp"
#include "laneplan/error.hpp"
#include "laneplan/planner.hpp"

namespace laneplan {
namespace {

constexpr int kQueries = 6;
constexpr double kPi = 3.14159265358979323846;

struct Case {
  GarageSpec spec;
  RigidMotion motion;
  double radius = 0.5;
  std::uint64_t seed = 0;
};

std::string describe(const Case& c) {
  std::ostringstream out;
  out.precision(17);
  out << proptest::describe(c.spec) << " angle=" << c.motion.angle << " shift=(" << c.motion.shift.x
      << ", " << c.motion.shift.y << ") mirror=" << c.motion.mirror << " R=" << c.radius
      << " seed=" << c.seed;
  return out.str();
}

rc::Gen<Case> gen_case() {
  proptest::GarageRanges g;
  g.occupancy = false;  // an image cannot be turned
  return rc::gen::apply(
      [](GarageSpec spec, int degrees, int far, bool mirror, int r, std::uint64_t seed) {
        Case c;
        c.spec = spec;
        c.motion.angle = degrees * kPi / 180;
        c.motion.shift = far == 0 ? Point2{0, 0} : Point2{far * 1e5 + 0.37, far * 3e5 - 0.11};
        c.motion.mirror = mirror;
        c.radius = r == 0 ? 0.3 : (r == 1 ? 0.5 : 1.0);
        c.seed = seed;
        return c;
      },
      proptest::gen_garage(g), rc::gen::inRange(0, 360), rc::gen::inRange(0, 3),
      rc::gen::arbitrary<bool>(), rc::gen::inRange(0, 3), rc::gen::arbitrary<std::uint64_t>());
}

/// "" when every query of the case keeps every promise, else the first broken;
/// `warned` counts the plans with a warning.
std::string broken_in(const Case& c, const Map& map, int& warned) {
  PlannerOptions o;
  o.min_turn_radius = c.radius;
  std::shared_ptr<const Map> shared(&map, [](const Map*) {});
  const Planner plain(shared), drive(shared, o);
  SampleOptions where;
  where.intersections = c.seed % 2 == 0;  // Case 2 and the mixed cases in half
  const auto pts = sample_free_points(map, 3 * kQueries, c.seed, where);
  std::mt19937_64 rng(c.seed);
  std::uniform_real_distribution<double> th(-kPi, kPi);
  for (std::size_t i = 0; i + 2 < pts.size(); i += 3) {
    PlanRequest q;
    q.start = {pts[i].x, pts[i].y, th(rng)};
    q.goal = {pts[i + 1].x, pts[i + 1].y, th(rng)};
    q.start_heading = q.goal_heading = true;
    if (i % 2 == 1) q.via.push_back({pts[i + 2].x, pts[i + 2].y, 0});
    const PlanResult a = plain.plan(q), b = drive.plan(q);
    warned += b.warnings.empty() ? 0 : 1;
    const std::string why = drivable_check::broken(map, q, b, a, c.radius);
    if (why.empty()) continue;
    std::ostringstream at;
    at.precision(17);
    at << describe(c) << " query " << i / 3 << " (" << q.start.x << ", " << q.start.y << ", "
       << q.start.theta << ") -> (" << q.goal.x << ", " << q.goal.y << ", " << q.goal.theta
       << "): " << why;
    return at.str();
  }
  return "";
}

std::shared_ptr<const Map> map_of(const Case& c) {
  try {
    return Map::build(transformed(generate_garage(c.spec), c.motion));
  } catch (const UsageError&) {
    return nullptr;
  }
}

RC_GTEST_PROP(DrivableProperty, DrivableLinesKeepEveryPromise, ()) {
  const Case c = *gen_case();
  const auto map = map_of(c);
  RC_PRE(map != nullptr);
  int warned = 0;
  const std::string why = broken_in(c, *map, warned);
  if (!why.empty()) RC_FAIL(why);
  RC_TAG(warned == 0 ? "no warning" : "some warned");
}

// Cases that failed once, kept. 1: a Dubins word with a last arc of 1.8e-9 m
// sampled as a point of its own, on a garage moved to (2e5, 6e5): its segment's
// direction was rounding, a discrete curvature of 3.26 1/m for R = 1 m.
TEST(DrivableProperty, Regressions) {
  Case c;
  c.spec.width = 40;
  c.spec.length = 68;
  c.spec.long_passages = 2;
  c.spec.cross_passages = 2;
  c.spec.occupancy_resolution = 0;
  c.spec.lane_piece_length = 10;
  c.spec.seed = 0;
  c.motion.angle = 3.6826447217080354;
  c.motion.shift = {200000.37, 599999.89000000001};
  c.motion.mirror = true;
  c.radius = 1;
  c.seed = 455859858512306;
  const auto map = map_of(c);
  ASSERT_NE(map, nullptr);
  int warned = 0;
  EXPECT_EQ(broken_in(c, *map, warned), "");
}

}  // namespace
}  // namespace laneplan
