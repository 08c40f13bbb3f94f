// Metamorphic properties: a random garage turned by a random angle, moved by up to
// 2e7 m and mirrored plans like the garage as drawn (docs/design.md §3.15):
//   * the same lanes, connections and reverse lanes, lane by lane;
//   * Case 1: the same statuses and costs equal to 1e-9 relative;
//   * Case 2 and mixed: the same statuses, every cost within 5 % and 95 % of them
//     within 2 % (the grid inside intersections does not turn);
//   * the lane tour: the same length and cost to 1e-9 relative.
// The garages have no occupancy image (it cannot be turned): the static layer is
// rasterised from the polygons in each frame. Query points are taken where both
// rasters are free, so the raster's cells decide no status.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "garage_gen.hpp"
#include "laneplan/coverage.hpp"
#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/sampling.hpp"
#include "laneplan/demo/transform.hpp"
#include "laneplan/error.hpp"
#include "laneplan/planner.hpp"
#include "map/map_impl.hpp"

namespace laneplan {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kQueries = 10;
/// Point pairs inside intersections: three queries each (Case 2 or one
/// intersection, and the two mixed ones); enough that the grid paths alone
/// (PlannerOptions::line_of_sight off) fail the 5 % bound on the demo garage.
constexpr int kNearPairs = 250;
/// On each random garage: 60 intersection queries.
constexpr int kRandomNearPairs = 20;

struct Case {
  GarageSpec spec;
  RigidMotion motion;
  std::uint64_t query_seed = 0;
};

std::string describe(const Case& c) {
  std::ostringstream out;
  out.precision(17);
  out << proptest::describe(c.spec) << " motion{angle=" << c.motion.angle << ", shift=("
      << c.motion.shift.x << ", " << c.motion.shift.y << "), mirror=" << c.motion.mirror
      << "} query_seed=" << c.query_seed;
  return out.str();
}

/// Garages without an occupancy image (it cannot be turned).
proptest::GarageRanges garages() {
  proptest::GarageRanges g;
  g.long_max = 3;
  g.cell_length_max = 39;
  g.occupancy = false;
  return g;
}

rc::Gen<Case> gen_case() {
  return rc::gen::apply(
      [](GarageSpec spec, int milli_turn, int sx, int sy, bool mirror, std::uint64_t qseed) {
        Case c;
        c.spec = spec;
        c.motion.angle = 2 * kPi * milli_turn / 100000.0;
        // Up to 2e7 m, with millimetres, so that no shift is a round number.
        c.motion.shift = {sx * 1000.0 + 0.123, sy * 1000.0 + 0.456};
        c.motion.mirror = mirror;
        c.query_seed = qseed;
        return c;
      },
      proptest::gen_garage(garages()), rc::gen::inRange(0, 100000),
      rc::gen::oneOf(rc::gen::just(0), rc::gen::inRange(-20000, 20001)),
      rc::gen::oneOf(rc::gen::just(0), rc::gen::inRange(-20000, 20001)), rc::gen::arbitrary<bool>(),
      rc::gen::arbitrary<std::uint64_t>());
}

bool close(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a)); }

/// Costs equal to 1e-9 relative, plus what moving the coordinates alone rounds:
/// half an ulp of the moved coordinates at each end of each piece (the start's
/// and goal's cuts and every lane), about 4e-16 |shift| a piece (8e-9 m at
/// 2e7 m, which no frame inside the planner can take back).
bool close_moved(const PlanResult& a, const PlanResult& b, const RigidMotion& m) {
  const double scale = std::max(std::abs(m.shift.x), std::abs(m.shift.y));
  const double rounding = 4e-16 * scale * static_cast<double>(a.lanes.size() + 2);
  return std::abs(a.cost - b.cost) <= 1e-9 * std::max(1.0, std::abs(a.cost)) + rounding;
}

std::string same_network(const Map& a, const Map& b) {
  if (a.lane_count() != b.lane_count()) return "lane count differs";
  if (a.stats().connections != b.stats().connections) return "connection count differs";
  if (a.stats().reverse_pairs != b.stats().reverse_pairs) return "reverse pair count differs";
  for (LaneIndex i = 0; i < static_cast<LaneIndex>(a.lane_count()); ++i) {
    if (a.successors(i) != b.successors(i)) return "successors of lane " + a.lane(i).name;
    if (a.reverse_lanes(i) != b.reverse_lanes(i)) return "reverse lanes of " + a.lane(i).name;
    if (a.lane(i).blocked != b.lane(i).blocked) return "blocked flag of " + a.lane(i).name;
  }
  // The lane graph's edges: lanes and the connection gaps that are obstacle-free.
  const auto& ga = detail::impl_of(a).network->graph();
  const auto& gb = detail::impl_of(b).network->graph();
  for (std::size_t v = 0; v < boost::num_vertices(ga); ++v) {
    std::vector<std::size_t> ea, eb;
    for (const auto e : boost::make_iterator_range(boost::out_edges(v, ga)))
      ea.push_back(boost::target(e, ga));
    for (const auto e : boost::make_iterator_range(boost::out_edges(v, gb)))
      eb.push_back(boost::target(e, gb));
    if (ea != eb) return "lane graph edges out of vertex " + std::to_string(v) + " differ";
  }
  return "";
}

/// Starts `why` with the query; false (and the two statuses in `why`) when they differ.
bool same_status(const PlanResult& ra, const PlanResult& rb, Point2 s, Point2 g,
                 std::ostringstream& why) {
  why.precision(17);
  why << "query (" << s.x << ", " << s.y << ") -> (" << g.x << ", " << g.y << "): ";
  if (ra.status == rb.status) return true;
  why << to_string(ra.status) << " as drawn, " << to_string(rb.status) << " moved";
  return false;
}

std::string same_plans(const Case& c, const Planner& pa, const Planner& pb) {
  const auto pts = sample_free_points(pa.map(), 4 * kQueries, c.query_seed);
  std::vector<Point2> both;
  for (const Point2& p : pts)
    if (pb.map().static_cell(c.motion.apply(p)) == StaticCell::kFree) both.push_back(p);
  for (std::size_t i = 0; i + 1 < both.size() && i < 2 * kQueries; i += 2) {
    const Pose2 s{both[i].x, both[i].y, 0}, g{both[i + 1].x, both[i + 1].y, 0};
    const PlanResult ra = pa.plan(s, g), rb = pb.plan(c.motion.apply(s), c.motion.apply(g));
    std::ostringstream why;
    if (!same_status(ra, rb, {s.x, s.y}, {g.x, g.y}, why)) return why.str();
    // A fallback runs on the whole-map grid, which does not turn with the map:
    // held to the grid's bound (5 %), like Case 2 below.
    const bool grid = ra.plan_case == PlanCase::kFallback || rb.plan_case == PlanCase::kFallback;
    if (ra.ok() && grid && std::abs(rb.cost / ra.cost - 1) > 0.05) {
      why << "fallback cost " << ra.cost << " as drawn, " << rb.cost << " moved";
      return why.str();
    }
    if (ra.ok() && !grid && !close_moved(ra, rb, c.motion)) {
      why << "cost " << ra.cost << " as drawn, " << rb.cost << " moved";
      return why.str();
    }
  }
  return "";
}

/// Start, goal or both inside intersections: the grid does not turn with the map,
/// so costs may move, by at most 5 % and on 95 % of the queries by at most 2 %.
std::string near_plans(const Case& c, const Planner& pa, const Planner& pb, int pairs) {
  SampleOptions inside;
  inside.passages = inside.parkings = false;
  inside.intersections = true;
  // Points free on both rasters, so the raster's cells decide no status.
  const auto free_both = [&](std::vector<Point2> pts) {
    pts.erase(std::remove_if(pts.begin(), pts.end(),
                             [&](Point2 p) {
                               return pb.map().static_cell(c.motion.apply(p)) != StaticCell::kFree;
                             }),
              pts.end());
    return pts;
  };
  const auto in = free_both(sample_free_points(pa.map(), 2 * pairs, c.query_seed + 1, inside));
  const auto out = free_both(sample_free_points(pa.map(), 2 * pairs, c.query_seed + 2));
  std::size_t n = 0, within2 = 0;
  for (std::size_t i = 0; i + 1 < in.size() && i < out.size(); i += 2) {
    for (const auto& [s, g] : {std::pair{in[i], in[i + 1]}, std::pair{in[i], out[i]},
                               std::pair{out[i + 1], in[i + 1]}}) {
      const PlanResult ra = pa.plan({s.x, s.y, 0}, {g.x, g.y, 0});
      const Point2 ms = c.motion.apply(s), mg = c.motion.apply(g);
      const PlanResult rb = pb.plan({ms.x, ms.y, 0}, {mg.x, mg.y, 0});
      std::ostringstream why;
      if (!same_status(ra, rb, s, g, why)) return why.str();
      if (!ra.ok()) continue;
      const double dev = std::max(ra.cost / rb.cost, rb.cost / ra.cost);
      if (dev > 1.05) {
        why << "cost " << ra.cost << " as drawn, " << rb.cost << " moved";
        return why.str();
      }
      ++n;
      if (dev <= 1.02) ++within2;
    }
  }
  if (n < static_cast<std::size_t>(pairs))
    return "only " + std::to_string(n) + " intersection queries planned";
  if (within2 < 0.95 * n)
    return std::to_string(within2) + " of " + std::to_string(n) + " intersection costs within 2 %";
  return "";
}

std::string same_tour(const Planner& pa, const Planner& pb) {
  const LaneTour ta = plan_lane_tour(pa), tb = plan_lane_tour(pb);
  if (ta.status != tb.status) return "lane tour status differs";
  if (!close(ta.length, tb.length) || !close(ta.cost, tb.cost)) {
    std::ostringstream why;
    why.precision(17);
    why << "lane tour " << ta.length << " m as drawn (" << ta.required << " required, "
        << ta.required_length << " m), " << tb.length << " m moved (" << tb.required
        << " required, " << tb.required_length << " m); bound " << ta.bound << " / " << tb.bound
        << ", parts " << ta.parts << " / " << tb.parts << ", deadhead " << ta.deadhead << " / "
        << tb.deadhead << "; lanes";
    for (LaneIndex i : ta.lanes) why << " " << i;
    why << " /";
    for (LaneIndex i : tb.lanes) why << " " << i;
    return why.str();
  }
  return "";
}

/// Case 1 plans (same_plans) and `near_pairs` pairs of intersection points
/// (near_plans): every garage keeps its network, statuses and tour, and its
/// costs within the bounds above.
std::string check(const Case& c, int near_pairs, bool* skipped = nullptr) {
  MapData data;
  try {
    data = generate_garage(c.spec);
  } catch (const UsageError&) {
    if (skipped) *skipped = true;
    return "";
  }
  const auto a = Map::build(data);
  const auto b = Map::build(transformed(data, c.motion));
  std::string why = same_network(*a, *b);
  const Planner pa(a), pb(b);
  if (why.empty()) why = same_plans(c, pa, pb);
  if (why.empty()) why = near_plans(c, pa, pb, near_pairs);
  if (why.empty()) why = same_tour(pa, pb);
  return why.empty() ? "" : describe(c) + ": " + why;
}

TEST(MetamorphicProperty, DemoGarageTurnedByThirteenDegrees) {
  Case c;
  c.spec.occupancy_resolution = 0.0;
  c.motion.angle = 13 * kPi / 180;
  c.query_seed = 7;
  EXPECT_EQ(check(c, kNearPairs), "");
  c.motion = {29 * kPi / 180, {512345.678, 5412345.678}, true};
  EXPECT_EQ(check(c, kNearPairs), "");
}

/// A case the random property found, in the words describe() prints it in.
struct Found {
  struct {
    double width, length;
    int long_passages, cross_passages;
    std::uint64_t seed;
  } garage;
  RigidMotion motion;
  std::uint64_t query_seed;

  Case as_case() const {
    Case c;
    c.spec.width = garage.width;
    c.spec.length = garage.length;
    c.spec.long_passages = garage.long_passages;
    c.spec.cross_passages = garage.cross_passages;
    c.spec.seed = garage.seed;
    c.spec.occupancy_resolution = 0.0;
    c.motion = motion;
    c.query_seed = query_seed;
    return c;
  }
};

const Found kRegressions[] = {
    // A point in an intersection exactly clear of a pillar, in a cell kept clear
    // for its square, had no grid access in one frame: 12.7 % dearer.
    {{34, 40, 2, 2, 877586577335}, {0.00075398223686155038, {0.123, 0.456}, false}, 47353662479262},
    // A fallback between an intersection and a passage, costed by its
    // 8-connected staircase: 5.07 % dearer turned (now the driven path's cost).
    {{66, 66, 3, 3, 31512061191889},
     {0.18793007253774144, {-19999999.877, -19999999.544}, true},
     60141936976107},
};

TEST(MetamorphicProperty, Regressions) {
  for (const Found& f : kRegressions) EXPECT_EQ(check(f.as_case(), kRandomNearPairs), "");
}

RC_GTEST_PROP(MetamorphicProperty, TurnedMovedMirroredGaragesKeepNetworkAndTour, ()) {
  const Case c = *gen_case();
  bool skipped = false;
  const std::string why = check(c, kRandomNearPairs, &skipped);
  RC_PRE(!skipped);
  RC_TAG(c.motion.mirror ? "mirrored" : "not mirrored",
         c.motion.shift.x == 0.123 ? "near the origin" : "far");
  RC_ASSERT(why == "");
}

}  // namespace
}  // namespace laneplan
