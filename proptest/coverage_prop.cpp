// Properties of lane tours on random generated garages (some lanes closed,
// some turns missing):
//  * every required lane is driven (or listed as unreachable), in its direction,
//    each lane of the tour a successor of the one before, the path closed;
//  * the balancing bound equals the oracle's: required costs + the least-cost assignment
//    of required ends to required starts (dynamic programming over subsets, on
//    drive costs from its own Dijkstra over the Map's public successors);
//  * the tour is at least the exact optimum (Held-Karp over the same costs), at
//    most 3 % above it, and equals the bound when the balanced graph is one part;
//  * on garages of up to 60 required lanes, turned, moved far and mirrored: the
//    tour within 1 % of the exact optimum of an integer program (CBC, in
//    test/rpp_exact_oracle.hpp), the bound between the balancing bound and the
//    optimum, and from a random start the same closed tour with its legs.
// RapidCheck prints the failing case.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "garage_gen.hpp"
#include "laneplan/coverage.hpp"
#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/transform.hpp"
#include "laneplan/error.hpp"
#include "laneplan/planner.hpp"
#include "rpp_exact_oracle.hpp"
#include "tour_oracle.hpp"

namespace laneplan {
namespace {

/// Held-Karp is exponential: garages with more required lanes are skipped.
constexpr std::size_t kMaxRequired = 16;

struct TourCase {
  GarageSpec spec;
  bool all = false;
};

/// Small garages without an occupancy image, lanes in pieces of 10 or 100 m.
proptest::GarageRanges garages() {
  proptest::GarageRanges g;
  g.long_max = 3;
  g.cell_width_max = 23;
  g.cell_length_max = 34;
  g.occupancy = false;
  g.pieces = true;
  return g;
}

rc::Gen<TourCase> gen_tour_case() {
  return rc::gen::apply(
      [](GarageSpec spec, bool all) {
        TourCase c;
        c.spec = spec;
        c.all = all;
        return c;
      },
      proptest::gen_garage(garages()), rc::gen::arbitrary<bool>());
}

std::string describe(const TourCase& c) {
  return proptest::describe(c.spec) + " lanes=" + (c.all ? "all" : "passages");
}

RC_GTEST_PROP(CoverageProperty, LaneTourDrivesEveryLaneWithinThreePercentOfTheOptimum, ()) {
  const TourCase c = *gen_tour_case();
  std::shared_ptr<const Map> map;
  try {
    map = Map::build(generate_garage(c.spec));
  } catch (const UsageError&) {
    RC_DISCARD("spec out of range");
  }
  const TourLanes which = c.all ? TourLanes::kAll : TourLanes::kPassages;
  const std::vector<LaneIndex> req = test::tour_required(*map, which);
  RC_PRE(req.size() <= kMaxRequired);
  LaneTourOptions o;
  o.lanes = which;
  const LaneTour t = plan_lane_tour(Planner(map), o);
  if (req.empty()) {
    RC_ASSERT(t.status == PlanStatus::kNoPath);
    return;
  }
  const std::string why = test::check_tour_route(*map, t, req);
  if (!why.empty()) RC_FAIL(describe(c) + ": " + why);
  // The oracle covers the lanes the tour could reach: every unreachable one
  // must indeed fail to lie on a closed route with the others.
  std::vector<LaneIndex> kept;
  for (LaneIndex r : req)
    if (std::find(t.unreachable.begin(), t.unreachable.end(), r) == t.unreachable.end())
      kept.push_back(r);
  const auto d = test::drive_matrix(*map, kept);
  for (std::size_t i = 0; i < kept.size(); ++i)
    for (std::size_t j = 0; j < kept.size(); ++j)
      if (!std::isfinite(d[i][j])) RC_FAIL(describe(c) + ": kept lanes not strongly connected");
  for (LaneIndex u : t.unreachable) {
    const auto du = test::drive_matrix(*map, {u, kept.front()});
    if (std::isfinite(du[0][1]) && std::isfinite(du[1][0]) && std::isfinite(du[0][0]))
      RC_FAIL(describe(c) + ": lane " + map->lane(u).name + " listed unreachable but is not");
  }
  double base = 0;
  for (LaneIndex r : kept) base += map->lane(r).cost;
  const double bound = base + test::assignment_dp(d);
  const double opt = base + test::atsp_held_karp(d);
  const double eps = 1e-6 * std::max(1.0, opt);
  std::ostringstream figures;
  figures << describe(c) << ": tour " << t.tour_cost << " bound " << t.bound << " (oracle " << bound
          << ") optimum " << opt << " parts " << t.parts;
  if (std::abs(t.balance_bound - bound) > eps || t.bound < t.balance_bound - eps ||
      t.bound > opt + eps)
    RC_FAIL(figures.str());
  if (t.tour_cost < opt - eps || t.tour_cost > 1.03 * opt + eps) RC_FAIL(figures.str());
  if (t.parts == 1 && std::abs(t.tour_cost - t.bound) > eps) RC_FAIL(figures.str());
  RC_TAG(t.parts == 1 ? "one part" : "parts joined",
         std::abs(t.tour_cost - opt) <= eps ? "optimal" : "above the optimum");
}

/// The exact oracle's reach: garages with more required lanes are skipped.
constexpr std::size_t kMaxExactRequired = 60;

struct MovedTourCase {
  TourCase tour;
  RigidMotion motion;
  Pose2 start;  ///< in the garage's own frame, moved with it
};

/// Garages of up to 60 required lanes, turned, moved far and mirrored.
proptest::GarageRanges larger_garages() {
  proptest::GarageRanges g = garages();
  g.long_max = 4;
  g.cross_max = 4;
  return g;
}

rc::Gen<MovedTourCase> gen_moved_tour_case() {
  return rc::gen::apply(
      [](GarageSpec spec, bool all, int milli_turn, int sx, int sy, bool mirror, int px, int py) {
        MovedTourCase c;
        c.tour.spec = spec;
        c.tour.all = all;
        c.motion.angle = 2 * std::acos(-1.0) * milli_turn / 100000.0;
        c.motion.shift = {sx * 1000.0 + 0.123, sy * 1000.0 + 0.456};
        c.motion.mirror = mirror;
        c.start = {spec.width * px / 100.0, spec.length * py / 100.0, 0.0};
        return c;
      },
      proptest::gen_garage(larger_garages()), rc::gen::arbitrary<bool>(),
      rc::gen::inRange(0, 100000), rc::gen::oneOf(rc::gen::just(0), rc::gen::inRange(-5000, 5001)),
      rc::gen::oneOf(rc::gen::just(0), rc::gen::inRange(-5000, 5001)), rc::gen::arbitrary<bool>(),
      rc::gen::inRange(5, 96), rc::gen::inRange(5, 96));
}

std::string describe(const MovedTourCase& c) {
  std::ostringstream out;
  out.precision(17);
  out << describe(c.tour) << " motion{angle=" << c.motion.angle << ", shift=(" << c.motion.shift.x
      << ", " << c.motion.shift.y << "), mirror=" << c.motion.mirror << "} start=(" << c.start.x
      << ", " << c.start.y << ")";
  return out.str();
}

std::vector<LaneIndex> reachable(const std::vector<LaneIndex>& req, const LaneTour& t) {
  std::vector<LaneIndex> kept;
  for (LaneIndex r : req)
    if (std::find(t.unreachable.begin(), t.unreachable.end(), r) == t.unreachable.end())
      kept.push_back(r);
  return kept;
}

// The tour within 1 % of the exact optimum (test/rpp_exact_oracle.hpp: CBC on an
// asymmetric TSP over the required lanes, from the public lanes alone) and the
// bound below it, on maps turned, moved and mirrored; from a start, the same
// closed tour, the legs joined.
RC_GTEST_PROP(CoverageProperty, LaneTourWithinOnePercentOfTheExactOptimum, ()) {
  const MovedTourCase c = *gen_moved_tour_case();
  std::shared_ptr<const Map> map;
  try {
    map = Map::build(transformed(generate_garage(c.tour.spec), c.motion));
  } catch (const UsageError&) {
    RC_DISCARD("spec out of range");
  }
  const TourLanes which = c.tour.all ? TourLanes::kAll : TourLanes::kPassages;
  const std::vector<LaneIndex> req = test::tour_required(*map, which);
  RC_PRE(!req.empty() && req.size() <= kMaxExactRequired);
  LaneTourOptions o;
  o.lanes = which;
  const Planner planner(map);
  const LaneTour t = plan_lane_tour(planner, o);
  const std::string why = test::check_tour_route(*map, t, req);
  if (!why.empty()) RC_FAIL(describe(c) + ": " + why);
  const test::ExactTour exact = test::exact_lane_tour(*map, reachable(req, t), 120);
  if (!exact.solved) RC_FAIL(describe(c) + ": the oracle did not solve it");
  const double opt = exact.cost, eps = 1e-6 * std::max(1.0, opt);
  std::ostringstream figures;
  figures << describe(c) << ": tour " << t.tour_cost << " bound " << t.bound << " balance "
          << t.balance_bound << " optimum " << opt << " parts " << t.parts;
  if (t.tour_cost < opt - eps || t.tour_cost > 1.01 * opt + eps) RC_FAIL(figures.str());
  if (t.bound > opt + eps || t.bound < t.balance_bound - eps) RC_FAIL(figures.str());
  if (std::abs(t.gap - (t.tour_cost - t.bound)) > eps) RC_FAIL(figures.str());
  o.start = c.motion.apply(c.start);
  const LaneTour from = plan_lane_tour(planner, o);
  if (from.ok()) {
    const std::string from_why = test::check_tour_route(*map, from, req);
    if (!from_why.empty()) RC_FAIL(describe(c) + " from the start: " + from_why);
    if (std::abs(from.tour_cost - t.tour_cost) > eps || std::abs(from.bound - t.bound) > eps)
      RC_FAIL(figures.str() + "; from the start: tour " + std::to_string(from.tour_cost));
  }
  RC_TAG(t.parts == 1 ? "one part" : "parts joined",
         std::abs(t.tour_cost - opt) <= eps ? "optimal" : "above the optimum",
         req.size() <= 20 ? "<= 20 required"
                          : (req.size() <= 40 ? "21-40 required" : "41-60 required"));
}

}  // namespace
}  // namespace laneplan
