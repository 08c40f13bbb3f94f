// Start and goal inside intersections: every combination on a small
// generated garage, the exact hybrid total against a brute-force oracle built from
// query-time grid searches and a plain lane Dijkstra, the piecewise mode, the
// stored fields against query-time searches, points on lanes inside an
// intersection and on its boundary, the margin between areas, and smoothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "grid/grid_cache.hpp"
#include "grid/grid_path.hpp"
#include "grid/grid_search.hpp"
#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/sampling.hpp"
#include "laneplan/metrics.hpp"
#include "laneplan/planner.hpp"
#include "map/map_impl.hpp"
#include "map/potential_map_access.hpp"
#include "test_maps.hpp"

namespace laneplan {
namespace {

using test::area;
using test::finish;
using test::lane;
using test::rect;

constexpr double kInf = std::numeric_limits<double>::infinity();

/// 2 x 2 passages: four intersections (one of each corner shape), parking rows,
/// pillars; 0.05 m occupancy.
std::shared_ptr<const Map> small_garage() {
  static const std::shared_ptr<const Map> map = [] {
    GarageSpec spec;
    spec.width = 40;
    spec.length = 50;
    spec.long_passages = 2;
    spec.cross_passages = 2;
    return Map::build(generate_garage(spec));
  }();
  return map;
}

PlanResult plan(const std::shared_ptr<const Map>& map, Point2 s, Point2 g,
                IntersectionMode mode = IntersectionMode::kExact, bool line_of_sight = true) {
  PlannerOptions o;
  o.intersection_mode = mode;
  o.line_of_sight = line_of_sight;
  return Planner(map, o).plan({s.x, s.y, 0.0}, {g.x, g.y, 0.0});
}

std::vector<Point2> points_in(const Map& map, bool intersections, std::size_t n,
                              std::uint64_t seed) {
  SampleOptions o;
  o.passages = o.parkings = !intersections;
  o.intersections = intersections;
  return sample_free_points(map, n, seed, o);
}

int area_of(const Map& map, Point2 p) {
  const auto a = map.locate(p);
  return a ? static_cast<int>(a->index) : -1;
}

/// Lane Dijkstra (O(V^2), no Boost.Graph): cost from (lane a at t_a) to (lane b at
/// t_b) along the network, gaps included, usable lanes only.
double network_cost(const Map& map, LaneIndex a, double ta, LaneIndex b, double tb) {
  const std::size_t n = map.lane_count();
  double best = kInf;
  if (a == b && ta <= tb) best = (tb - ta) * map.lane(a).length;
  std::vector<double> d(n, kInf);  // at the end of lane i
  std::vector<char> done(n, 0);
  d[a] = (1 - ta) * map.lane(a).length;
  for (std::size_t it = 0; it < n; ++it) {
    std::size_t u = n;
    for (std::size_t i = 0; i < n; ++i)
      if (!done[i] && d[i] < kInf && (u == n || d[i] < d[u])) u = i;
    if (u == n) break;
    done[u] = 1;
    const Lane& lu = map.lane(static_cast<LaneIndex>(u));
    for (LaneIndex v : map.successors(lu.index)) {
      const Lane& lv = map.lane(v);
      if (!lv.usable() || !map.segment_free(lu.end, lv.start)) continue;
      const double at_start = d[u] + std::hypot(lv.start.x - lu.end.x, lv.start.y - lu.end.y);
      if (v == b) best = std::min(best, at_start + tb * lv.length);
      d[v] = std::min(d[v], at_start + lv.length);
    }
  }
  return best;
}

/// The cost of the straight segment ab on pm, by a walk of its own: the parameters
/// of every grid line ab crosses, sorted, each piece priced (1 + w p/p0) by the
/// cell of its midpoint. +inf when a piece's cell is lethal or off the grid, or the
/// static layer blocks ab.
double straight_cost(const Map& map, const PotentialMap& pm, Point2 a, Point2 b) {
  const GridFrame& f = pm.frame();
  if (!map.segment_free(a, b)) return kInf;
  std::vector<double> ts{0.0, 1.0};
  const auto lines = [&](double from, double to, double origin) {
    if (from == to) return;
    const double lo = std::min(from, to), hi = std::max(from, to);
    for (double k = std::ceil((lo - origin) / f.resolution); origin + k * f.resolution < hi; ++k)
      ts.push_back((origin + k * f.resolution - from) / (to - from));
  };
  lines(a.x, b.x, f.origin.x);
  lines(a.y, b.y, f.origin.y);
  std::sort(ts.begin(), ts.end());
  const double len = std::hypot(b.x - a.x, b.y - a.y), w = map.options().potential_weight;
  double cost = 0;
  for (std::size_t k = 1; k < ts.size(); ++k) {
    const double t = 0.5 * (ts[k - 1] + ts[k]);
    const int c = static_cast<int>(std::floor((a.x + t * (b.x - a.x) - f.origin.x) / f.resolution));
    const int r = static_cast<int>(std::floor((a.y + t * (b.y - a.y) - f.origin.y) / f.resolution));
    if (c < 0 || r < 0 || c >= f.width || r >= f.height) return kInf;
    const std::uint16_t v = pm.combined(c, r);
    if (v == kLethal) return kInf;
    cost += (ts[k] - ts[k - 1]) * len * (1.0 + w * v / kPotentialScale);
  }
  return cost;
}

/// Grid cost from p to every crossing of its intersection, by a query-time search
/// from p's cell (not the stored fields), plus the straight bits the planner adds
/// (from p to its cell's centre and from the crossing's cell's centre to the
/// crossing), each inside one cell and priced (1 + w p/p0) by it.
std::vector<double> grid_costs(const Map& map, Point2 p, std::size_t slot) {
  const detail::Intersection& x = detail::impl_of(map).intersections[slot];
  const PotentialMap& pm = *x.potential;
  detail::GridSearchOptions o;
  o.weight = map.options().potential_weight;
  const std::int32_t cell = detail::cell_of(pm, p);
  const detail::GridField f = detail::grid_dijkstra(pm, {cell}, {}, o);
  std::vector<double> out;
  for (const detail::BoundaryCrossing& c : x.crossings.crossings) {
    const std::int32_t cc = detail::cell_of(pm, c.point);
    auto centre = [&](std::int32_t i) {
      return pm.frame().cell_centre(i % pm.frame().width, i / pm.frame().width);
    };
    auto d = [&](Point2 a, std::int32_t i) {
      return std::hypot(a.x - centre(i).x, a.y - centre(i).y) *
             (1.0 + o.weight * detail::combined_cells(pm)[i] / kPotentialScale);
    };
    out.push_back(cc < 0 || f.cost[cc] == detail::kUnreached
                      ? kInf
                      : f.metres(cc) + d(p, cell) + d(c.point, cc));
  }
  return out;
}

std::size_t slot_of(const Map& map, Point2 p) {
  const int area = area_of(map, p);
  return static_cast<std::size_t>(
      detail::impl_of(map).intersection_of_area[static_cast<std::size_t>(area)]);
}

/// min over exits e of the start's intersection and entries f of the goal's:
/// grid(p_s, e) + network(e, f) + grid(f, p_g).
double oracle_case2(const Map& map, Point2 ps, Point2 pg) {
  const std::size_t ss = slot_of(map, ps), sg = slot_of(map, pg);
  const auto& cs = detail::impl_of(map).intersections[ss].crossings.crossings;
  const auto& cg = detail::impl_of(map).intersections[sg].crossings.crossings;
  const std::vector<double> gs = grid_costs(map, ps, ss), gg = grid_costs(map, pg, sg);
  double best = kInf;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    if (cs[i].kind != detail::CrossingKind::kExit || !cs[i].usable || gs[i] == kInf) continue;
    for (std::size_t j = 0; j < cg.size(); ++j) {
      if (cg[j].kind != detail::CrossingKind::kEntry || !cg[j].usable || gg[j] == kInf) continue;
      best = std::min(best,
                      gs[i] + network_cost(map, cs[i].lane, cs[i].t, cg[j].lane, cg[j].t) + gg[j]);
    }
  }
  return best;
}

/// Path invariants every combination shares.
void expect_valid(const Map& map, const PlanResult& r, Point2 s, Point2 g) {
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front().x, s.x);
  EXPECT_EQ(r.path.front().y, s.y);
  EXPECT_EQ(r.path.back().x, g.x);
  EXPECT_EQ(r.path.back().y, g.y);
  double len = 0;
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    const PathPoint& p = r.path[i];
    EXPECT_EQ(map.static_cell({p.x, p.y}), StaticCell::kFree) << i;
    if (i == 0) continue;
    const PathPoint& a = r.path[i - 1];
    EXPECT_TRUE(map.segment_free({a.x, a.y}, {p.x, p.y})) << i;
    len += std::hypot(p.x - a.x, p.y - a.y);
    EXPECT_LE(std::hypot(p.x - a.x, p.y - a.y), 0.1 + 1e-9);
    // Headings are the direction of travel.
    if (std::hypot(p.x - a.x, p.y - a.y) > 1e-9) {
      EXPECT_LT(angle_difference(a.theta, std::atan2(p.y - a.y, p.x - a.x)), 1e-9) << i;
    }
  }
  EXPECT_NEAR(len, r.length, 1e-6);
  EXPECT_GE(r.cost, r.length - 1e-6);
}

TEST(Intersections, EveryCombinationIsClassifiedAndPlanned) {
  const auto map = small_garage();
  const auto inter = points_in(*map, true, 40, 11);
  const auto pass = points_in(*map, false, 40, 12);
  ASSERT_EQ(inter.size(), 40u);
  ASSERT_EQ(pass.size(), 40u);
  int same = 0, case2 = 0;
  for (std::size_t i = 0; i + 1 < inter.size(); ++i) {
    const PlanResult pi = plan(map, pass[i], inter[i]);
    expect_valid(*map, pi, pass[i], inter[i]);
    EXPECT_EQ(pi.plan_case, PlanCase::kPassageToIntersection);
    const PlanResult ip = plan(map, inter[i], pass[i]);
    expect_valid(*map, ip, inter[i], pass[i]);
    EXPECT_EQ(ip.plan_case, PlanCase::kIntersectionToPassage);
    const PlanResult ii = plan(map, inter[i], inter[i + 1]);
    expect_valid(*map, ii, inter[i], inter[i + 1]);
    const bool one = area_of(*map, inter[i]) == area_of(*map, inter[i + 1]);
    EXPECT_EQ(ii.plan_case, one ? PlanCase::kSameIntersection : PlanCase::kCase2);
    (one ? same : case2) += 1;
  }
  EXPECT_GT(same, 0);
  EXPECT_GT(case2, 0);
}

TEST(Intersections, Case2TotalIsTheBruteForceOptimum) {
  const auto map = small_garage();
  const auto pts = points_in(*map, true, 60, 21);
  int checked = 0;
  for (std::size_t i = 0; i + 1 < pts.size(); i += 2) {
    if (area_of(*map, pts[i]) == area_of(*map, pts[i + 1])) continue;
    const PlanResult r = plan(map, pts[i], pts[i + 1], IntersectionMode::kExact, false);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_EQ(r.plan_case, PlanCase::kCase2);
    const double want = oracle_case2(*map, pts[i], pts[i + 1]);
    EXPECT_NEAR(r.cost, want, 1e-9 * want) << i;
    ++checked;
  }
  EXPECT_GE(checked, 15);
}

/// The cost of a driven polyline by the oracle's own walk, piece by piece.
double walked_cost(const Map& map, const PotentialMap& pm, const std::vector<Point2>& poly) {
  double sum = 0;
  for (std::size_t k = 1; k < poly.size(); ++k) sum += straight_cost(map, pm, poly[k - 1], poly[k]);
  return sum;
}

/// The oracle's grid cost to the crossing at `point` (kInf if none is there).
double grid_cost_at(const Map& map, Point2 p, Point2 point) {
  const std::size_t slot = slot_of(map, p);
  const auto& cs = detail::impl_of(map).intersections[slot].crossings.crossings;
  const std::vector<double> g = grid_costs(map, p, slot);
  for (std::size_t i = 0; i < cs.size(); ++i)
    if (cs[i].point.x == point.x && cs[i].point.y == point.y) return g[i];
  return kInf;
}

// With line of sight (the default): never dearer than the grid paths alone, some
// queries cheaper, and the total adds up: each access costs either the oracle's
// grid cost to its crossing or, when it is the straight segment (blended), the
// oracle's walk of the driven cut; plus the lanes between.
TEST(Intersections, Case2LineOfSightIsNeverDearerAndAddsUp) {
  const auto map = small_garage();
  const auto pts = points_in(*map, true, 60, 21);
  int checked = 0, cheaper = 0, walked = 0;
  for (std::size_t i = 0; i + 1 < pts.size(); i += 2) {
    const Point2 s = pts[i], g = pts[i + 1];
    if (area_of(*map, s) == area_of(*map, g)) continue;
    const PlanResult r = plan(map, s, g);
    ASSERT_TRUE(r.ok()) << r.message;
    const double grid_only = oracle_case2(*map, s, g);
    EXPECT_LE(r.cost, grid_only + 1e-9 * grid_only) << i;
    if (r.cost < grid_only - 1e-9) ++cheaper;
    ASSERT_FALSE(r.lanes.empty());
    const Point2 xs = r.start_cut.back(), xg = r.goal_cut.front();
    const detail::MapImpl& m = detail::impl_of(*map);
    const PotentialMap& ps = *m.intersections[slot_of(*map, s)].potential;
    const PotentialMap& pg = *m.intersections[slot_of(*map, g)].potential;
    const double as[2] = {grid_cost_at(*map, s, xs), walked_cost(*map, ps, r.start_cut)};
    const double ag[2] = {grid_cost_at(*map, g, xg), walked_cost(*map, pg, r.goal_cut)};
    if (as[0] == kInf || ag[0] == kInf) continue;  // an on-lane join
    const LaneIndex ls = r.lanes.front(), lg = r.lanes.back();
    const auto t_of = [&](LaneIndex l, Point2 p) {
      const Lane& ln = map->lane(l);
      return std::hypot(p.x - ln.start.x, p.y - ln.start.y) / ln.length;
    };
    const double net = network_cost(*map, ls, t_of(ls, xs), lg, t_of(lg, xg));
    bool adds_up = false;
    for (double a : as)
      for (double b : ag) adds_up = adds_up || std::abs(r.cost - (a + net + b)) < 1e-9 * r.cost;
    EXPECT_TRUE(adds_up) << i << ": " << r.cost << " vs " << as[0] << "|" << as[1] << " + " << net
                         << " + " << ag[0] << "|" << ag[1];
    if (std::abs(r.cost - (as[1] + net + ag[1])) < 1e-9 * r.cost) ++walked;
    ++checked;
  }
  EXPECT_GE(checked, 15);
  EXPECT_GT(cheaper, 0);
  EXPECT_GT(walked, 0);
}

TEST(Intersections, PiecewiseIsNeverCheaperAndSometimesDearer) {
  const auto map = small_garage();
  const auto pts = points_in(*map, true, 200, 31);
  int dearer = 0;
  for (std::size_t i = 0; i + 1 < pts.size(); i += 2) {
    const PlanResult e = plan(map, pts[i], pts[i + 1]);
    const PlanResult p = plan(map, pts[i], pts[i + 1], IntersectionMode::kPiecewise);
    ASSERT_TRUE(e.ok() && p.ok());
    expect_valid(*map, p, pts[i], pts[i + 1]);
    EXPECT_LE(e.cost, p.cost + 1e-9 * p.cost) << i;
    if (p.cost > e.cost + 1e-6) ++dearer;
  }
  // The paper's choice by graph length alone loses on some queries.
  EXPECT_GT(dearer, 0);
}

TEST(Intersections, StoredFieldsEqualQueryTimeSearches) {
  const auto map = small_garage();
  const detail::MapImpl& m = detail::impl_of(*map);
  const auto pts = points_in(*map, true, 20, 41);
  for (const Point2& p : pts) {
    const std::size_t slot = slot_of(*map, p);
    const PotentialMap& pm = *m.intersections[slot].potential;
    const std::int32_t cell = detail::cell_of(pm, p);
    detail::GridSearchOptions o;
    const detail::GridField f = detail::grid_dijkstra(pm, {cell}, {}, o);
    const auto& fields = detail::grids_of(*map).fields(slot).fields;
    ASSERT_EQ(fields.size(), m.intersections[slot].crossings.crossings.size());
    for (const detail::CrossingField& cf : fields) {
      ASSERT_FALSE(cf.cost.empty());
      // Symmetric steps: the crossing's field at p's cell is the cost from p's
      // cell to the crossing's.
      EXPECT_EQ(static_cast<detail::GridCost>(cf.cost[cell]), f.cost[cf.cell]);
    }
  }
}

TEST(Intersections, StartOnALaneInsideAndOnTheBoundary) {
  const auto map = small_garage();
  const detail::MapImpl& m = detail::impl_of(*map);
  // A lane wholly inside an intersection (a turning or through lane).
  const Lane* inside = nullptr;
  for (const Lane& l : map->lanes()) {
    const Point2 mid{0.5 * (l.start.x + l.end.x), 0.5 * (l.start.y + l.end.y)};
    const auto a = map->locate(mid);
    if (a && a->kind == AreaKind::kIntersection && l.usable()) {
      inside = &l;
      break;
    }
  }
  ASSERT_NE(inside, nullptr);
  const Point2 on{0.5 * (inside->start.x + inside->end.x), 0.5 * (inside->start.y + inside->end.y)};
  const auto far = points_in(*map, false, 5, 51);
  for (const Point2& g : far) {
    const PlanResult r = plan(map, on, g);
    expect_valid(*map, r, on, g);
    EXPECT_EQ(r.plan_case, PlanCase::kIntersectionToPassage);
    const PlanResult back = plan(map, g, on);
    expect_valid(*map, back, g, on);
  }
  // A boundary crossing point itself: on the polygon edge and on a lane.
  const detail::BoundaryCrossing& c = m.intersections.front().crossings.crossings.front();
  for (const Point2& g : far) {
    const PlanResult r = plan(map, c.point, g);
    expect_valid(*map, r, c.point, g);
    const PlanResult back = plan(map, g, c.point);
    expect_valid(*map, back, g, c.point);
  }
}

TEST(Intersections, ParkingAndMarginBetweenAreas) {
  // Two passages either side of an intersection, a U-turn at each far end (a
  // half circle in 15 degree pieces), a parking area beside passage E.
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-23, -3, -3, 3)));
  d.areas.push_back(area(AreaKind::kIntersection, "X", rect(-3, -3, 3, 3)));
  d.areas.push_back(area(AreaKind::kPassage, "E", rect(3, -3, 23, 3)));
  d.areas.push_back(area(AreaKind::kParking, "K", rect(3, 3, 20, 8)));
  d.lanes.push_back(lane("east1", {{-20, -1.5}, {-3, -1.5}}));
  d.lanes.push_back(lane("eastX", {{-3, -1.5}, {3, -1.5}}));
  d.lanes.push_back(lane("east2", {{3, -1.5}, {20, -1.5}}));
  d.lanes.push_back(lane("west2", {{20, 1.5}, {3, 1.5}}));
  d.lanes.push_back(lane("westX", {{3, 1.5}, {-3, 1.5}}));
  d.lanes.push_back(lane("west1", {{-3, 1.5}, {-20, 1.5}}));
  LaneData ue = lane("uturnE", {}), uw = lane("uturnW", {});
  for (int k = 0; k <= 12; ++k) {
    const double a = -M_PI / 2 + k * M_PI / 12;  // -90 .. 90 degrees
    ue.points.push_back({20 + 1.5 * std::cos(a), 1.5 * std::sin(a)});
    uw.points.push_back({-20 - 1.5 * std::cos(a), -1.5 * std::sin(a)});
  }
  d.lanes.push_back(ue);
  d.lanes.push_back(uw);
  MapOptions o;
  o.robot_radius = 0.2;
  auto map = test::build(finish(d), o);
  // Parking -> intersection and intersection -> parking.
  const Point2 park{12, 6}, inx{0.5, 0.5};
  const PlanResult a = plan(map, park, inx);
  expect_valid(*map, a, park, inx);
  EXPECT_EQ(a.plan_case, PlanCase::kPassageToIntersection);
  const PlanResult b = plan(map, inx, park);
  expect_valid(*map, b, inx, park);
  EXPECT_EQ(b.plan_case, PlanCase::kIntersectionToPassage);
  // On the shared edge of the intersection and passage E (x = 3): classified as in
  // one of them, planned either way.
  const Point2 edge{3.0, 0.0};
  const PlanResult c = plan(map, edge, {-15, -1});
  expect_valid(*map, c, edge, {-15, -1});
  // Westbound from inside the intersection to the west passage: leaves by lane west1.
  const PlanResult w = plan(map, inx, {-15, 2});
  expect_valid(*map, w, inx, {-15, 2});
  EXPECT_EQ(map->lane(w.lanes.front()).name.substr(0, 5), "west1");
}

TEST(Intersections, MarginBetweenAreasOnAnOccupancyMap) {
  // An all-free occupancy grid under a passage and an intersection that leave a
  // 1 m strip between them and on their outer sides: points there are in no area.
  //   y = 4..5   strip (no area)
  //   y = -3..3  passage P (x < -3), intersection X (-3..3), passage E (x > 3)
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(-23, -3, -3.5, 3)));
  d.areas.push_back(area(AreaKind::kIntersection, "X", rect(-3, -3, 3, 3)));
  d.areas.push_back(area(AreaKind::kPassage, "E", rect(3, -3, 23, 3)));
  d.lanes.push_back(lane("east1", {{-20, -1.5}, {-3.5, -1.5}, {-3, -1.5}}));
  d.lanes.push_back(lane("eastX", {{-3, -1.5}, {3, -1.5}}));
  d.lanes.push_back(lane("east2", {{3, -1.5}, {20, -1.5}}));
  OccupancyData occ;
  occ.frame.resolution = 0.05;
  occ.frame.origin = {-24, -6};
  occ.frame.width = 960;
  occ.frame.height = 240;
  occ.cells.assign(static_cast<std::size_t>(occ.frame.width) * occ.frame.height, 0);
  d.occupancy = occ;
  MapOptions o;
  o.robot_radius = 0.2;
  auto map = test::build(finish(d), o);
  const Point2 gap{-3.25, 0.5}, strip{10, 4.5}, inx{0.5, -1.0}, far{15, -1.0};
  ASSERT_FALSE(map->locate(gap).has_value());
  ASSERT_FALSE(map->locate(strip).has_value());
  const struct {
    Point2 s, g;
    PlanCase want;
  } queries[] = {
      {gap, far, PlanCase::kCase1},
      {strip, far, PlanCase::kCase1},
      {gap, inx, PlanCase::kPassageToIntersection},
      {inx, strip, PlanCase::kIntersectionToPassage},
      // Westwards: every lane runs east, so only the free space joins them.
      {strip, gap, PlanCase::kFallback},
  };
  for (const auto& qy : queries) {
    const PlanResult r = plan(map, qy.s, qy.g);
    expect_valid(*map, r, qy.s, qy.g);
    EXPECT_EQ(r.plan_case, qy.want) << qy.s.x << "," << qy.s.y << ": " << r.message;
  }
}

TEST(Intersections, SameIntersectionPrefersTheDirectGridPath) {
  const auto map = small_garage();
  const auto pts = points_in(*map, true, 400, 61);
  int checked = 0;
  for (std::size_t i = 0; i + 1 < pts.size() && checked < 20; i += 2) {
    if (area_of(*map, pts[i]) != area_of(*map, pts[i + 1])) continue;
    const PlanResult r = plan(map, pts[i], pts[i + 1]);
    expect_valid(*map, r, pts[i], pts[i + 1]);
    EXPECT_EQ(r.plan_case, PlanCase::kSameIntersection);
    // Within one intersection a loop round the block never beats the grid.
    EXPECT_TRUE(r.lanes.empty()) << i;
    EXPECT_LT(r.length, 12.0);
    ++checked;
  }
  EXPECT_GE(checked, 5);
}

// In one intersection the direct path costs the grid path's or, when the other
// end is in sight and that is cheaper, the straight segment's (then it is that
// segment); with line_of_sight off, the grid path's alone.
TEST(Intersections, SameIntersectionDirectPathIsTheGridOrTheSegment) {
  const auto map = small_garage();
  const auto pts = points_in(*map, true, 800, 63);
  int checked = 0, straight = 0;
  for (std::size_t i = 0; i + 1 < pts.size(); i += 2) {
    const Point2 a = pts[i], b = pts[i + 1];
    if (area_of(*map, a) != area_of(*map, b)) continue;
    const PotentialMap& pm = *detail::impl_of(*map).intersections[slot_of(*map, a)].potential;
    const std::int32_t ca = detail::cell_of(pm, a), cb = detail::cell_of(pm, b);
    detail::GridSearchOptions go;
    go.weight = map->options().potential_weight;
    const detail::GridField f = detail::grid_dijkstra(pm, {ca}, {cb}, go);
    // The straight bits to the cells' centres, priced by their cells.
    const auto to_centre = [&](std::int32_t c, Point2 p) {
      const Point2 m = pm.frame().cell_centre(c % pm.frame().width, c / pm.frame().width);
      return std::hypot(p.x - m.x, p.y - m.y) *
             (1.0 + go.weight * detail::combined_cells(pm)[c] / kPotentialScale);
    };
    const double grid = f.metres(cb) + to_centre(ca, a) + to_centre(cb, b);
    const double line = straight_cost(*map, pm, a, b);
    const PlanResult off = plan(map, a, b, IntersectionMode::kExact, false);
    const PlanResult on = plan(map, a, b);
    ASSERT_TRUE(off.ok() && on.ok()) << i;
    if (!off.lanes.empty() || !on.lanes.empty()) continue;  // on-lane joins won
    EXPECT_NEAR(off.cost, grid, 1e-9 * grid) << i;
    EXPECT_NEAR(on.cost, std::min(grid, line), 1e-9 * grid) << i;
    if (line <= grid) {
      ++straight;
      EXPECT_NEAR(on.length, std::hypot(b.x - a.x, b.y - a.y), 1e-9) << i;
    }
    ++checked;
  }
  EXPECT_GE(checked, 20);
  EXPECT_GT(straight, 0);
}

TEST(GridPath, SmoothingNeverRaisesTheCostNorEntersALethalCell) {
  const auto map = small_garage();
  const detail::MapImpl& m = detail::impl_of(*map);
  const PotentialMap& pm = m.potential_maps.front();
  const auto pts = points_in(*map, true, 400, 71);
  auto free = [&](Point2 a, Point2 b) { return map->segment_free(a, b); };
  int checked = 0;
  for (std::size_t i = 0; i + 1 < pts.size(); i += 2) {
    const std::int32_t a = detail::cell_of(pm, pts[i]), b = detail::cell_of(pm, pts[i + 1]);
    if (a < 0 || b < 0) continue;
    const detail::GridField f = detail::grid_dijkstra(pm, {a}, {b}, {}, true);
    const std::vector<std::int32_t> cells = detail::extract_cells(f, b);
    if (cells.empty()) continue;
    std::vector<Point2> stair{pts[i]};
    for (std::int32_t c : cells)
      stair.push_back(pm.frame().cell_centre(c % pm.frame().width, c / pm.frame().width));
    stair.push_back(pts[i + 1]);
    const std::vector<Point2> smooth =
        detail::smooth_cells(pm, cells, pts[i], pts[i + 1], 1.0, free);
    ASSERT_GE(smooth.size(), 2u);
    EXPECT_EQ(smooth.front().x, pts[i].x);
    EXPECT_EQ(smooth.back().y, pts[i + 1].y);
    EXPECT_LE(detail::polyline_cost(pm, smooth, 1.0), detail::polyline_cost(pm, stair, 1.0) + 1e-9);
    EXPECT_LT(smooth.size(), stair.size());
    for (std::size_t k = 1; k < smooth.size(); ++k) {
      EXPECT_TRUE(detail::segment_passable(pm, smooth[k - 1], smooth[k]));
      EXPECT_TRUE(map->segment_free(smooth[k - 1], smooth[k]));
    }
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

TEST(Intersections, AccessPathsJoinTheLaneWithoutAKink) {
  const auto map = small_garage();
  const auto s = points_in(*map, true, 120, 81), g = points_in(*map, true, 120, 82);
  std::vector<double> joints;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const PlanResult r = plan(map, s[i], g[i]);
    ASSERT_TRUE(r.ok());
    if (r.plan_case != PlanCase::kCase2) continue;
    const Path& p = r.path;
    std::size_t a = 0;
    while (a < p.size() && p[a].lane == kNoLane) ++a;  // first lane point
    std::size_t b = p.size() - 1;
    while (b > 0 && p[b - 1].lane == kNoLane) --b;  // first point after the lanes
    ASSERT_TRUE(a > 0 && a < p.size() && b > a);
    joints.push_back(angle_difference(p[a - 1].theta, p[a].theta));
    joints.push_back(angle_difference(p[b - 1].theta, p[b].theta));
  }
  ASSERT_GE(joints.size(), 40u);
  std::sort(joints.begin(), joints.end());
  // Unblended, the straight shortcut meets the lane at a median of ~28 degrees on
  // the demo garage; blended, the median joint is a sampling step's turn.
  EXPECT_LT(joints[joints.size() / 2], 0.1);
}

TEST(GridPath, BlendArrivesAlongTheLaneWithinTheBudget) {
  PotentialMap pm = detail::PotentialMapAccess::make(0, "", {60, 60, 0.05, {0, 0}});
  detail::PotentialMapAccess::combined(pm).assign(60 * 60, 0);
  const Point2 a{0.2, 0.2}, c{2.5, 1.5};
  const std::vector<Point2> poly{a, c};
  const Point2 dir{0.0, 1.0};  // the lane leaves C northwards
  auto any = [](Point2, Point2) { return true; };
  const double straight = detail::polyline_cost(pm, poly, 1.0);
  // A budget with room: the curve is taken and arrives along dir.
  const auto blended = detail::blend_into(pm, poly, dir, 1.0, 1.2 * straight, any);
  ASSERT_GT(blended.size(), 2u);
  EXPECT_EQ(blended.front().x, a.x);
  EXPECT_EQ(blended.back().x, c.x);
  EXPECT_EQ(blended.back().y, c.y);
  const Point2 q = blended[blended.size() - 2];
  EXPECT_LT(angle_difference(std::atan2(c.y - q.y, c.x - q.x), M_PI / 2), 0.1);
  EXPECT_LE(detail::polyline_cost(pm, blended, 1.0), 1.2 * straight);
  // No room in the budget: unchanged.
  EXPECT_EQ(detail::blend_into(pm, poly, dir, 1.0, straight, any).size(), 2u);
  // A wall where the curve would run: unchanged rather than through it.
  PotentialMap walled = pm;
  for (int r = 0; r < 60; ++r)
    for (int col = 0; col < 60; ++col)
      if (col >= 40 && col <= 48 && r <= 26)
        detail::PotentialMapAccess::combined(walled)[walled.frame().index(col, r)] = kLethal;
  const auto around = detail::blend_into(walled, {a, {1.9, 1.5}}, dir, 1.0, 10.0, any);
  for (std::size_t k = 1; k < around.size(); ++k)
    EXPECT_TRUE(detail::segment_passable(walled, around[k - 1], around[k]));
}

TEST(GridPath, OpenGroundIsOneStraightSegment) {
  PotentialMap pm = detail::PotentialMapAccess::make(0, "", {40, 30, 0.1, {0, 0}});
  detail::PotentialMapAccess::combined(pm).assign(40 * 30, 0);
  const Point2 a{0.33, 0.41}, b{3.71, 2.52};
  const std::int32_t ca = detail::cell_of(pm, a), cb = detail::cell_of(pm, b);
  const detail::GridField f = detail::grid_dijkstra(pm, {ca}, {cb}, {}, true);
  const auto poly = detail::smooth_cells(pm, detail::extract_cells(f, cb), a, b, 1.0,
                                         [](Point2, Point2) { return true; });
  ASSERT_EQ(poly.size(), 2u);
  EXPECT_NEAR(detail::polyline_cost(pm, poly, 1.0), std::hypot(b.x - a.x, b.y - a.y), 1e-12);
}

}  // namespace
}  // namespace laneplan
