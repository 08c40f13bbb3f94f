// Metamorphic properties: a random garage turned by a random angle, moved by up to
// 2e7 m and mirrored plans like the garage as drawn (docs/design.md §3.15):
//   * the same lanes, connections and reverse lanes, lane by lane;
//   * Case 1 and the lane tour: the same statuses; far from the origin the costs
//     near it (the moved copy moved back), to 1e-9 relative; the drawn ones to
//     1e-9 relative plus what rounding the moved coordinates can do;
//   * Case 2 and mixed: the same statuses, every cost within 5 % and 95 % of them
//     within 2 % (the grid inside intersections does not turn).
// The garages have no occupancy image (it cannot be turned): the static layer is
// rasterised from the polygons in each frame. Query points are taken where all
// rasters are free, so the raster's cells decide no status.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "garage_gen.hpp"
#include "laneplan/coverage.hpp"
#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/sampling.hpp"
#include "laneplan/demo/transform.hpp"
#include "laneplan/error.hpp"
#include "laneplan/planner.hpp"
#include "map/lane_graph.hpp"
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

/// The moved map's shift taken off again: exact where the shift is far (a moved
/// coordinate lies within a factor of two of it) and rounding at 1e-16 of the
/// garage's size near the origin. The result is the moved geometry, turned and
/// rounded as the moved coordinates rounded, near the origin: a map far from the
/// origin must plan exactly like it (docs/design.md §3.15, the local frame).
RigidMotion unshift(const RigidMotion& m) { return {0.0, {-m.shift.x, -m.shift.y}, false}; }

/// What rounding the moved coordinates alone can do to a cost: every point is
/// moved by at most eps (an ulp of |shift|, more than half an ulp in each
/// coordinate); a piece's cost moves by 2 eps for its ends and by 2 eps d / L
/// where a cut is the foot of a point d away on a lane of length L (its
/// direction turns by eps / L). With d the map's diagonal and L its shortest
/// lane, for each piece (the lanes and the two cuts).
double rounding_bound(const Map& m, const RigidMotion& motion, std::size_t pieces) {
  const double scale = std::max(std::abs(motion.shift.x), std::abs(motion.shift.y));
  const double eps = 2.3e-16 * scale;
  double shortest = std::numeric_limits<double>::infinity();
  for (const Lane& l : m.lanes()) shortest = std::min(shortest, l.length);
  const Bounds2 b = m.bounds();
  const double diagonal = std::hypot(b.max_x - b.min_x, b.max_y - b.min_y);
  return 2 * eps * (1 + diagonal / shortest) * static_cast<double>(pieces + 2);
}

/// Drawn against moved: equal to 1e-9 relative plus the moved coordinates' rounding.
bool close_rounded(double drawn, double moved, double bound) {
  return std::abs(drawn - moved) <= 1e-9 * std::max(1.0, std::abs(drawn)) + bound;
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

/// One garage three times: as drawn, moved, and the moved copy near the origin.
struct Copies {
  const Case& c;
  const Planner& drawn;
  const Planner& moved;
  const Planner& near;  ///< moved, then unshift(): the same rounded geometry
  RigidMotion back;     ///< unshift(c.motion)

  /// Free on the three static layers, so that the raster's cells decide no status.
  bool free(Point2 p) const {
    const Point2 m = c.motion.apply(p);
    return moved.map().static_cell(m) == StaticCell::kFree &&
           near.map().static_cell(back.apply(m)) == StaticCell::kFree;
  }
};

/// The query planned in each copy: its points moved, and brought back.
struct Plans {
  PlanResult drawn, moved, near;
};

Plans plan_all(const Copies& k, Point2 s, Point2 g) {
  const Point2 ms = k.c.motion.apply(s), mg = k.c.motion.apply(g);
  const Point2 ns = k.back.apply(ms), ng = k.back.apply(mg);
  return {k.drawn.plan({s.x, s.y, 0}, {g.x, g.y, 0}),
          k.moved.plan({ms.x, ms.y, 0}, {mg.x, mg.y, 0}),
          k.near.plan({ns.x, ns.y, 0}, {ng.x, ng.y, 0})};
}

/// Starts `why` with the query; false (and the statuses in `why`) when they differ.
bool same_status(const Plans& r, Point2 s, Point2 g, std::ostringstream& why) {
  why.precision(17);
  why << "query (" << s.x << ", " << s.y << ") -> (" << g.x << ", " << g.y << "): ";
  if (r.drawn.status == r.moved.status && r.moved.status == r.near.status) return true;
  why << to_string(r.drawn.status) << " as drawn, " << to_string(r.moved.status) << " moved, "
      << to_string(r.near.status) << " moved back near the origin";
  return false;
}

/// Far from the origin plans like near it: the same cost to 1e-9 relative.
bool far_like_near(const Plans& r, std::ostringstream& why) {
  if (close(r.near.cost, r.moved.cost)) return true;
  why << "cost " << r.moved.cost << " moved, " << r.near.cost << " moved back near the origin";
  return false;
}

std::string same_plans(const Copies& k) {
  const auto pts = sample_free_points(k.drawn.map(), 4 * kQueries, k.c.query_seed);
  std::vector<Point2> both;
  for (const Point2& p : pts)
    if (k.free(p)) both.push_back(p);
  for (std::size_t i = 0; i + 1 < both.size() && i < 2 * kQueries; i += 2) {
    const Plans r = plan_all(k, both[i], both[i + 1]);
    std::ostringstream why;
    if (!same_status(r, both[i], both[i + 1], why)) return why.str();
    if (!r.drawn.ok()) continue;
    if (!far_like_near(r, why)) return why.str();
    // A fallback runs on the whole-map grid, which does not turn with the map:
    // held to the grid's bound (5 %), like Case 2 below.
    const auto is = [&r](PlanCase pc) {
      return r.drawn.plan_case == pc || r.moved.plan_case == pc;
    };
    if (is(PlanCase::kFallback) && std::abs(r.moved.cost / r.drawn.cost - 1) > 0.05) {
      why << "fallback cost " << r.drawn.cost << " as drawn, " << r.moved.cost << " moved";
      return why.str();
    }
    // A point on a passage's side may plan from the intersection beside it: a
    // grid plan, which near_plans holds to its bounds on points drawn for them.
    if (r.drawn.plan_case != PlanCase::kCase1 || r.moved.plan_case != PlanCase::kCase1) continue;
    const double bound = rounding_bound(k.drawn.map(), k.c.motion, r.drawn.lanes.size());
    if (!close_rounded(r.drawn.cost, r.moved.cost, bound)) {
      why << "cost " << r.drawn.cost << " as drawn, " << r.moved.cost << " moved (rounding bound "
          << bound << ")";
      return why.str();
    }
  }
  return "";
}

/// Start, goal or both inside intersections: the grid does not turn with the map,
/// so costs may move, by at most 5 % and on 95 % of the queries by at most 2 %;
/// far from the origin they are those near it (the local frame).
std::string near_plans(const Copies& k, int pairs) {
  SampleOptions inside;
  inside.passages = inside.parkings = false;
  inside.intersections = true;
  const auto free_all = [&](std::vector<Point2> pts) {
    pts.erase(std::remove_if(pts.begin(), pts.end(), [&](Point2 p) { return !k.free(p); }),
              pts.end());
    return pts;
  };
  const auto in =
      free_all(sample_free_points(k.drawn.map(), 2 * pairs, k.c.query_seed + 1, inside));
  const auto out = free_all(sample_free_points(k.drawn.map(), 2 * pairs, k.c.query_seed + 2));
  std::size_t n = 0, within2 = 0;
  for (std::size_t i = 0; i + 1 < in.size() && i < out.size(); i += 2) {
    for (const auto& [s, g] : {std::pair{in[i], in[i + 1]}, std::pair{in[i], out[i]},
                               std::pair{out[i + 1], in[i + 1]}}) {
      const Plans r = plan_all(k, s, g);
      std::ostringstream why;
      if (!same_status(r, s, g, why)) return why.str();
      if (!r.drawn.ok()) continue;
      if (!far_like_near(r, why)) return why.str();
      const double dev = std::max(r.drawn.cost / r.moved.cost, r.moved.cost / r.drawn.cost);
      if (dev > 1.05) {
        why << "cost " << r.drawn.cost << " as drawn, " << r.moved.cost << " moved";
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

std::string describe(const LaneTour& t) {
  std::ostringstream out;
  out.precision(17);
  out << t.length << " m (" << t.required << " required, " << t.required_length << " m, bound "
      << t.bound << ", " << t.parts << " parts, deadhead " << t.deadhead << "; lanes";
  for (LaneIndex i : t.lanes) out << " " << i;
  out << ")";
  return out.str();
}

/// The lane tour: the same lanes in each copy; its length and cost far from the
/// origin those near it, and those as drawn within the rounding of its lanes.
std::string same_tour(const Copies& k) {
  const LaneTour ta = plan_lane_tour(k.drawn), tb = plan_lane_tour(k.moved),
                 tn = plan_lane_tour(k.near);
  if (ta.status != tb.status || tb.status != tn.status) return "lane tour status differs";
  const double bound = rounding_bound(k.drawn.map(), k.c.motion, ta.lanes.size());
  if (close(tn.length, tb.length) && close(tn.cost, tb.cost) &&
      close_rounded(ta.length, tb.length, bound) && close_rounded(ta.cost, tb.cost, bound))
    return "";
  return "lane tour " + describe(ta) + " as drawn, " + describe(tb) + " moved, " + describe(tn) +
         " moved back near the origin";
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
  const MapData moved = transformed(data, c.motion);
  const auto a = Map::build(data);
  const auto b = Map::build(moved);
  const auto n = Map::build(transformed(moved, unshift(c.motion)));
  std::string why = same_network(*a, *b);
  if (why.empty()) why = same_network(*b, *n);
  const Planner pa(a), pb(b), pn(n);
  const Copies k{c, pa, pb, pn, unshift(c.motion)};
  if (why.empty()) why = same_plans(k);
  if (why.empty()) why = near_plans(k, near_pairs);
  if (why.empty()) why = same_tour(k);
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
    // A start 10 m from a 0.39 m lane, 1.5e7 m from the origin: the lane's ends
    // round by 2e-9 m there, its direction by 5e-9, and the start's foot on it
    // moves 4e-8 m along it. Beyond the old bound of 4e-16 |shift| a piece: the
    // rounding bound now counts the foot's lever (diagonal / shortest lane).
    {{34, 42, 2, 2, 0}, {1.9547617809166411, {-14868999.877, -14868999.544}, false}, 112946798},
    // A fallback 2e7 m from the origin, before the local frame: its grid's cell
    // centres rounded by 4e-9 m there and broke ties of clearance otherwise than
    // near the origin: 47.00144 m far, 47.00632 m near.
    {{34, 40, 2, 2, 1}, {0.0, {-19999999.877, -19999999.544}, false}, 0},
    // A lane's crossing into an intersection exactly on a cell edge: floor() put
    // it in the cell above near the origin and in the one below in the local frame
    // (which rounds at 1e-13 m, not 1e-15): 0.17 % dearer far. Now a point within
    // kCellEdgeTolerance of an edge is on it, in every frame.
    {{34, 40, 2, 2, 0}, {0.0, {0.123, -19999999.544}, false}, 0},
    // A 0.135 m query in one intersection, turned by 0.02°: its grid path cost
    // the straight bits to the cells' centres by length alone, which put it below
    // the segment as drawn and not turned: 5.3 % dearer. The bits are now weighed
    // by their cells, as the staircase's polyline is.
    {{34, 40, 2, 2, 0}, {0.00037699111843077519, {0.123, 0.456}, false}, 1006519622599724},
    // 56 of 60 intersection queries within 2 %: grid paths round pillars in one
    // intersection 2.3-3.1 % dearer turned on the 8-connected grid (its length
    // depends on direction by up to 8.2 %; 16-connected, 2.8 %).
    {{34, 40, 2, 2, 4780337},
     {0.25516015532456299, {-19999999.877, -19999999.544}, true},
     30278910},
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
