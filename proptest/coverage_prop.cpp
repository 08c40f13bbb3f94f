// Properties of lane tours on random generated garages (some lanes closed,
// some turns missing):
//  * every required lane is driven (or listed as unreachable), in its direction,
//    each lane of the tour a successor of the one before, the path closed;
//  * the bound equals the oracle's: required costs + the least-cost assignment
//    of required ends to required starts (dynamic programming over subsets, on
//    drive costs from its own Dijkstra over the Map's public successors);
//  * the tour is at least the exact optimum (Held-Karp over the same costs), at
//    most 3 % above it, and equals the bound when the balanced graph is one part.
// RapidCheck prints the failing case.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "garage_gen.hpp"
#include "laneplan/coverage.hpp"
#include "laneplan/demo/garage.hpp"
#include "laneplan/error.hpp"
#include "laneplan/planner.hpp"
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
  if (std::abs(t.bound - bound) > eps) RC_FAIL(figures.str());
  if (t.tour_cost < opt - eps || t.tour_cost > 1.03 * opt + eps) RC_FAIL(figures.str());
  if (t.parts == 1 && std::abs(t.tour_cost - t.bound) > eps) RC_FAIL(figures.str());
  RC_TAG(t.parts == 1 ? "one part" : "parts joined",
         std::abs(t.tour_cost - opt) <= eps ? "optimal" : "above the optimum");
}

}  // namespace
}  // namespace laneplan
