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

RC_GTEST_PROP(DrivableProperty, DrivableLinesKeepEveryPromise, ()) {
  const Case c = *gen_case();
  std::shared_ptr<const Map> map;
  try {
    map = Map::build(transformed(generate_garage(c.spec), c.motion));
  } catch (const UsageError&) {
    RC_DISCARD("the garage does not build");
  }
  PlannerOptions o;
  o.min_turn_radius = c.radius;
  const Planner plain(map), drive(map, o);
  SampleOptions where;
  where.intersections = c.seed % 2 == 0;  // Case 2 and the mixed cases in half
  const auto pts = sample_free_points(*map, 3 * kQueries, c.seed, where);
  std::mt19937_64 rng(c.seed);
  std::uniform_real_distribution<double> th(-kPi, kPi);
  int warned = 0, planned = 0;
  for (std::size_t i = 0; i + 2 < pts.size(); i += 3) {
    PlanRequest q;
    q.start = {pts[i].x, pts[i].y, th(rng)};
    q.goal = {pts[i + 1].x, pts[i + 1].y, th(rng)};
    q.start_heading = q.goal_heading = true;
    if (i % 2 == 1) q.via.push_back({pts[i + 2].x, pts[i + 2].y, 0});
    const PlanResult a = plain.plan(q), b = drive.plan(q);
    const std::string why = drivable_check::broken(*map, q, b, a, c.radius);
    if (!why.empty()) {
      std::ostringstream at;
      at.precision(17);
      at << describe(c) << " query " << i / 3 << " (" << q.start.x << ", " << q.start.y << ", "
         << q.start.theta << ") -> (" << q.goal.x << ", " << q.goal.y << ", " << q.goal.theta
         << "): " << why;
      RC_FAIL(at.str());
    }
    planned += b.ok() ? 1 : 0;
    warned += b.warnings.empty() ? 0 : 1;
  }
  RC_TAG(warned == 0 ? "no warning" : "some warned");
}

}  // namespace
}  // namespace laneplan
