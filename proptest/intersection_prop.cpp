// Properties of intersections, every start/goal combination and the fallback
// on random generated garages with some lanes closed, start
// and goal anywhere in the inflated free space (a share of them inside
// intersections):
//  * a path is returned if and only if an independent flood fill of the free
//    static-layer cells connects start and goal;
//  * no path point lies in, and no path segment touches, a non-free cell;
//  * between the two access parts every segment follows its lane's direction;
//  * the exact mode's cost <= the piecewise mode's; all search modes agree on it;
//  * the on-lane joins (PlannerOptions::on_lane_tolerance) and the straight
//    segments in sight (PlannerOptions::line_of_sight) never make it dearer;
//  * the same query twice gives the same path.
// RapidCheck prints the failing case; keep it in kRegressions below.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "garage_gen.hpp"
#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/sampling.hpp"
#include "laneplan/error.hpp"
#include "laneplan/metrics.hpp"
#include "laneplan/planner.hpp"
#include "request_oracle.hpp"
#include "route_check.hpp"

namespace laneplan {
namespace {

struct Case {
  GarageSpec spec;
  double closed_fraction = 0.0;  ///< share of lane features closed at random
  std::uint64_t seed = 0;        ///< closures and queries
};

std::string describe(const Case& c) {
  std::ostringstream out;
  out << proptest::describe(c.spec) << " closed_fraction=" << c.closed_fraction
      << " seed=" << c.seed;
  return out.str();
}

/// Smaller garages than the planner's: every case floods the whole map.
proptest::GarageRanges garages() {
  proptest::GarageRanges g;
  g.long_max = 3;
  g.cell_width_max = 23;
  g.cell_length_max = 34;
  return g;
}

rc::Gen<Case> gen_case() {
  return rc::gen::apply(
      [](GarageSpec spec, int closed, std::uint64_t seed) {
        Case c;
        c.spec = spec;
        c.closed_fraction = closed * 0.1;
        c.seed = seed;
        return c;
      },
      proptest::gen_garage(garages()), rc::gen::inRange(0, 4), rc::gen::arbitrary<std::uint64_t>());
}

std::shared_ptr<const Map> build_case(const Case& c) {
  MapData data;
  try {
    data = generate_garage(c.spec);
  } catch (const UsageError&) {
    return nullptr;
  }
  std::mt19937_64 rng(c.seed ^ 0x5eed);
  std::uniform_real_distribution<double> u01(0, 1);
  for (LaneData& l : data.lanes)
    if (u01(rng) < c.closed_fraction) l.closed = true;
  return Map::build(std::move(data));
}

/// Free static-layer cells joined 8-connected, a diagonal only where both side
/// cells are free: written here from the grid alone, not from the library's
/// search.
/// The static-layer cells a request's blocked areas make lethal: centre within
/// robot_radius + half a cell diagonal of a polygon (docs/planning.md).
std::vector<char> blocked_cells(const Map& map, const oracle::OracleLimits* lim) {
  const GridView g = map.static_layer();
  std::vector<char> out;
  if (!lim || lim->blocked.empty()) return out;
  out.assign(static_cast<std::size_t>(g.frame().width) * g.frame().height, 0);
  const double d = lim->radius + g.frame().resolution * std::sqrt(0.5);
  for (const Ring& ring : lim->blocked) {
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const Point2& p : ring) {
      x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
      y1 = std::max(y1, p.y);
    }
    const int c0 =
        std::max(0, static_cast<int>((x0 - d - g.frame().origin.x) / g.frame().resolution) - 1);
    const int c1 =
        std::min(g.frame().width - 1,
                 static_cast<int>((x1 + d - g.frame().origin.x) / g.frame().resolution) + 1);
    const int r0 =
        std::max(0, static_cast<int>((y0 - d - g.frame().origin.y) / g.frame().resolution) - 1);
    const int r1 =
        std::min(g.frame().height - 1,
                 static_cast<int>((y1 + d - g.frame().origin.y) / g.frame().resolution) + 1);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) {
        const Point2 centre{g.frame().origin.x + (c + 0.5) * g.frame().resolution,
                            g.frame().origin.y + (r + 0.5) * g.frame().resolution};
        if (oracle::polygon_dist(ring, centre, centre) <= d)
          out[static_cast<std::size_t>(r) * g.frame().width + c] = 1;
      }
  }
  return out;
}

/// Distance between segment ab and an obstacle polygon with its holes: 0 when an
/// end lies in it (inside the outer ring, in no hole) or ab crosses a ring, else
/// the least end-to-edge distance over every ring. The oracle's own code.
double obstacle_dist(const PolygonData& poly, Point2 a, Point2 b) {
  const auto in = [&](Point2 p) {
    if (oracle::winding(poly.outer, p) == 0) return false;
    return std::none_of(poly.holes.begin(), poly.holes.end(),
                        [&](const Ring& h) { return oracle::winding(h, p) != 0; });
  };
  if (in(a) || in(b)) return 0;
  double best = std::numeric_limits<double>::infinity();
  const auto ring_dist = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point2 c = ring[i], d = ring[(i + 1) % ring.size()];
      const double o1 = oracle::orient(a, b, c), o2 = oracle::orient(a, b, d);
      const double o3 = oracle::orient(c, d, a), o4 = oracle::orient(c, d, b);
      if (o1 * o2 < 0 && o3 * o4 < 0) best = 0;
      best = std::min({best, oracle::point_seg(a, c, d), oracle::point_seg(b, c, d),
                       oracle::point_seg(c, a, b), oracle::point_seg(d, a, b)});
    }
  };
  ring_dist(poly.outer);
  for (const Ring& h : poly.holes) ring_dist(h);
  return best;
}

/// The segment keeps robot_radius (less the documented 1e-5 m) from every
/// obstacle polygon, by the oracle's distances.
bool segment_clear(const Map& map, Point2 a, Point2 b) {
  const double r = map.options().robot_radius - 1e-5;
  for (const AreaData& area : map.data().areas) {
    if (area.kind != AreaKind::kObstacle) continue;
    for (const PolygonData& poly : area.polygons)
      if (obstacle_dist(poly, a, b) < r) return false;
  }
  return true;
}

/// Every segment of the path is clear of the obstacle polygons.
bool exactly_clear(const Map& map, const Path& path) {
  for (std::size_t i = 1; i < path.size(); ++i)
    if (!segment_clear(map, {path[i - 1].x, path[i - 1].y}, {path[i].x, path[i].y})) return false;
  return true;
}

bool flood_connected(const Map& map, Point2 a, Point2 b,
                     const oracle::OracleLimits* lim = nullptr) {
  const GridView g = map.static_layer();
  const std::vector<char> blocked = blocked_cells(map, lim);
  auto free = [&](int c, int r) {
    return g.frame().in_bounds(c, r) && g.at(c, r) == StaticCell::kFree &&
           (blocked.empty() || !blocked[static_cast<std::size_t>(r) * g.frame().width + c]);
  };
  // Where a point joins the cells: its own when free; else (a point that keeps
  // robot_radius exactly, in a cell kept clear for a polygon's squares) the free
  // cells within two whose centre it reaches by a segment clear of the polygons
  // and of the request's blocks (docs/design.md §3.10).
  auto seeds = [&](Point2 p) {
    std::vector<std::pair<int, int>> out;
    const int c0 = static_cast<int>(std::floor((p.x - g.frame().origin.x) / g.frame().resolution));
    const int r0 = static_cast<int>(std::floor((p.y - g.frame().origin.y) / g.frame().resolution));
    if (free(c0, r0)) return std::vector<std::pair<int, int>>{{c0, r0}};
    if (map.static_cell(p) != StaticCell::kFree) return out;
    for (int dr = -2; dr <= 2; ++dr)
      for (int dc = -2; dc <= 2; ++dc) {
        const int c = c0 + dc, r = r0 + dr;
        if (!free(c, r)) continue;
        const Point2 centre{g.frame().origin.x + (c + 0.5) * g.frame().resolution,
                            g.frame().origin.y + (r + 0.5) * g.frame().resolution};
        if (segment_clear(map, p, centre) && map.segment_free(p, centre) &&
            (!lim || oracle::clear_of_blocks(*lim, p, centre)))
          out.push_back({c, r});
      }
    return out;
  };
  const auto from = seeds(a), to = seeds(b);
  if (from.empty() || to.empty()) return false;
  std::vector<char> goal(static_cast<std::size_t>(g.frame().width) * g.frame().height, 0);
  for (const auto& [c, r] : to) goal[static_cast<std::size_t>(r) * g.frame().width + c] = 1;
  std::vector<char> seen(static_cast<std::size_t>(g.frame().width) * g.frame().height, 0);
  std::vector<std::pair<int, int>> stack = from;
  for (const auto& [c, r] : from) seen[static_cast<std::size_t>(r) * g.frame().width + c] = 1;
  while (!stack.empty()) {
    const auto [c, r] = stack.back();
    stack.pop_back();
    if (goal[static_cast<std::size_t>(r) * g.frame().width + c]) return true;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const int nc = c + dc, nr = r + dr;
        if ((dc == 0 && dr == 0) || !free(nc, nr)) continue;
        if (dc != 0 && dr != 0 && (!free(nc, r) || !free(c, nr))) continue;
        char& s = seen[static_cast<std::size_t>(nr) * g.frame().width + nc];
        if (!s) {
          s = 1;
          stack.push_back({nc, nr});
        }
      }
  }
  return false;
}

double seg_dist(Point2 a, Point2 b, double x, double y) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((x - a.x) * dx + (y - a.y) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(x - (a.x + t * dx), y - (a.y + t * dy));
}

/// Start and goal: 40 % inside intersections, 30 % in passages or parking areas,
/// 30 % anywhere on a free cell (margins between areas included).
std::vector<Point2> endpoints(const Map& map, std::uint64_t seed, int n) {
  SampleOptions inter;
  inter.passages = inter.parkings = false;
  inter.intersections = true;
  const auto in_i = sample_free_points(map, static_cast<std::size_t>(n), seed, inter);
  const auto in_p = sample_free_points(map, static_cast<std::size_t>(n), seed + 1);
  std::mt19937_64 rng(seed + 2);
  const GridView g = map.static_layer();
  std::uniform_real_distribution<double> ux(
      g.frame().origin.x, g.frame().origin.x + g.frame().width * g.frame().resolution),
      uy(g.frame().origin.y, g.frame().origin.y + g.frame().height * g.frame().resolution),
      u01(0, 1);
  std::vector<Point2> out;
  for (int k = 0; k < n; ++k) {
    const double u = u01(rng);
    if (u < 0.4 && k < static_cast<int>(in_i.size())) {
      out.push_back(in_i[k]);
    } else if (u < 0.7 && k < static_cast<int>(in_p.size())) {
      out.push_back(in_p[k]);
    } else {
      for (int tries = 0; tries < 100000; ++tries) {
        const Point2 p{ux(rng), uy(rng)};
        if (map.static_cell(p) == StaticCell::kFree) {
          out.push_back(p);
          break;
        }
      }
    }
  }
  return out;
}

PlanResult plan_with(const std::shared_ptr<const Map>& map, Point2 s, Point2 g, IntersectionMode im,
                     SearchMode sm = SearchMode::kHierarchy, double on_lane_tolerance = 0.05,
                     bool line_of_sight = true) {
  PlannerOptions o;
  o.intersection_mode = im;
  o.mode = sm;
  o.on_lane_tolerance = on_lane_tolerance;
  o.line_of_sight = line_of_sight;
  return Planner(map, o).plan({s.x, s.y, 0.0}, {g.x, g.y, 0.0});
}

std::string check_query(const std::shared_ptr<const Map>& map_ptr, Point2 s, Point2 g,
                        PlanCase* out_case) {
  const Map& map = *map_ptr;
  std::ostringstream why;
  const PlanResult r = plan_with(map_ptr, s, g, IntersectionMode::kExact);
  *out_case = r.plan_case;
  const bool connected = flood_connected(map, s, g);
  // The raster's cells keep robot_radius from the obstacle polygons over their
  // whole squares, points and segments keep it by exact distance: a start or
  // goal within a cell of a polygon, or a lane between two, may plan on lanes
  // where no chain of free cells runs. Such a path is its own witness, exactly
  // clear by the oracle's distances; a fallback path must agree with the fill.
  const bool lane_witness = r.ok() && !connected && r.plan_case != PlanCase::kFallback &&
                            !r.lanes.empty() && exactly_clear(map, r.path);
  if (r.ok() != connected && !lane_witness) {
    why << (r.ok() ? "a path" : "no path") << " (" << to_string(r.status) << ": " << r.message
        << ") but the flood fill says " << (connected ? "connected" : "not connected");
    return why.str();
  }
  if (!r.ok()) return r.path.empty() ? "" : "failed plan with a path";
  if (r.path.front().x != s.x || r.path.front().y != s.y) return "path does not start at p_s";
  if (r.path.back().x != g.x || r.path.back().y != g.y) return "path does not end at p_g";
  if (r.cost < r.length - 1e-6 * std::max(1.0, r.length)) {
    why << "cost " << r.cost << " below the length " << r.length;
    return why.str();
  }
  if (const std::string route = test::route_is_driven(map, r); !route.empty()) return route;
  // Access part, lanes, access part: kNoLane points only before the first and
  // after the last lane point.
  int phase = 0;  // 0 start access, 1 lanes, 2 goal access
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    const PathPoint& p = r.path[i];
    if (map.static_cell({p.x, p.y}) != StaticCell::kFree) {
      why << "point " << i << " (" << p.x << ", " << p.y << ") is not on a free cell";
      return why.str();
    }
    if (p.lane != kNoLane && phase == 0) phase = 1;
    if (p.lane == kNoLane && phase == 1) phase = 2;
    if (p.lane != kNoLane && phase == 2) return "the path leaves the network and comes back";
    if (i == 0) continue;
    const PathPoint& a = r.path[i - 1];
    if (!map.segment_free({a.x, a.y}, {p.x, p.y})) {
      why << "segment " << i - 1 << " touches a non-free cell";
      return why.str();
    }
    if (std::hypot(p.x - a.x, p.y - a.y) > 0.1 + 1e-9) return "spacing exceeded";
    if (a.lane == kNoLane) continue;
    if (r.plan_case == PlanCase::kFallback) return "a fallback point on a lane";
    const Lane& l = map.lane(a.lane);
    if (!l.usable()) return "path uses a closed or blocked lane";
    // Along the lane in its direction, or along a connection gap into it.
    const double len = std::hypot(p.x - a.x, p.y - a.y);
    const double heading = std::atan2(p.y - a.y, p.x - a.x);
    const bool along = seg_dist(l.start, l.end, a.x, a.y) < 1e-7 &&
                       seg_dist(l.start, l.end, p.x, p.y) < 1e-7 &&
                       (len < 1e-12 || angle_difference(heading, l.heading) < 1e-6);
    bool gap = false;
    for (LaneIndex v : map.predecessors(a.lane)) {
      const Lane& lv = map.lane(v);
      if (seg_dist(lv.end, l.start, a.x, a.y) < 1e-7 &&
          seg_dist(lv.end, l.start, p.x, p.y) < 1e-7 &&
          (len < 1e-12 || angle_difference(heading, std::atan2(l.start.y - lv.end.y,
                                                               l.start.x - lv.end.x)) < 1e-6))
        gap = true;
    }
    if (!along && !gap) {
      why << "segment " << i - 1 << " (" << a.x << ", " << a.y << ") -> (" << p.x << ", " << p.y
          << ") leaves lane " << l.name << " or runs against it";
      return why.str();
    }
  }
  // Exact <= piecewise; every search mode gives the exact cost.
  const PlanResult rp = plan_with(map_ptr, s, g, IntersectionMode::kPiecewise);
  if (!rp.ok()) return std::string("piecewise fails: ") + rp.message;
  if (r.plan_case != PlanCase::kFallback && r.cost > rp.cost + 1e-9 * std::max(1.0, rp.cost)) {
    why << "exact cost " << r.cost << " > piecewise " << rp.cost;
    return why.str();
  }
  for (SearchMode m :
       {SearchMode::kMultiSource, SearchMode::kBranchAndBound, SearchMode::kBruteForce}) {
    const PlanResult rm = plan_with(map_ptr, s, g, IntersectionMode::kExact, m);
    if (!rm.ok() || std::abs(rm.cost - r.cost) > 1e-9 * std::max(1.0, r.cost)) {
      why << "search mode " << static_cast<int>(m) << " costs " << rm.cost << " vs " << r.cost;
      return why.str();
    }
  }
  // The on-lane joins only add candidates: never dearer than the paper's Case 2.
  const PlanResult paper =
      plan_with(map_ptr, s, g, IntersectionMode::kExact, SearchMode::kMultiSource, 0.0);
  if (paper.ok() && r.plan_case != PlanCase::kFallback &&
      r.cost > paper.cost + 1e-9 * std::max(1.0, paper.cost)) {
    why << "cost " << r.cost << " with on-lane joins > " << paper.cost << " without";
    return why.str();
  }
  // Line of sight only lowers access costs: never dearer than the grid alone.
  const PlanResult grid =
      plan_with(map_ptr, s, g, IntersectionMode::kExact, SearchMode::kHierarchy, 0.05, false);
  if (grid.ok() && r.plan_case != PlanCase::kFallback &&
      r.cost > grid.cost + 1e-9 * std::max(1.0, grid.cost)) {
    why << "cost " << r.cost << " with line of sight > " << grid.cost << " without";
    return why.str();
  }
  const PlanResult again = plan_with(map_ptr, s, g, IntersectionMode::kExact);
  if (again.path.size() != r.path.size()) return "second run differs";
  for (std::size_t i = 0; i < r.path.size(); ++i)
    if (again.path[i].x != r.path[i].x || again.path[i].y != r.path[i].y ||
        again.path[i].lane != r.path[i].lane)
      return "second run differs";
  return "";
}

constexpr int kQueries = 10;

// --- requests: per-query closures and blocked areas ---------------------------------

/// One request on the map: a path if and only if the flood fill with the
/// blocked cells connects start and goal; never near a blocked area, never on a
/// closed lane; with closures alone, the cost of the map with them closed.
std::string check_request(const std::shared_ptr<const Map>& map, const Map& closed_map, Point2 s,
                          Point2 g, const oracle::RandomLimits& lim) {
  std::ostringstream why;
  PlanRequest req;
  req.start = {s.x, s.y, 0};
  req.goal = {g.x, g.y, 0};
  req.closed_lanes = lim.closed_ids;
  req.blocked = lim.oracle.blocked;
  const PlanResult r = Planner(map).plan(req);
  const bool start_blocked = !oracle::clear_of_blocks(lim.oracle, s, s);
  const bool goal_blocked = !oracle::clear_of_blocks(lim.oracle, g, g);
  if (start_blocked || goal_blocked) {
    const PlanStatus want =
        start_blocked ? PlanStatus::kStartInObstacle : PlanStatus::kGoalInObstacle;
    return r.status == want ? "" : std::string("a blocked end gives ") + to_string(r.status);
  }
  const bool connected = flood_connected(*map, s, g, &lim.oracle);
  // The flood fill's blocked cells are conservative (r + res·√2/2), a lane
  // keeps exactly r: a route on lanes may pass a block where no cell chain
  // does. Such a path is its own witness, checked segment by segment below;
  // a grid-only (fallback) path must agree with the flood fill.
  const bool lane_witness =
      r.ok() && !connected && r.plan_case != PlanCase::kFallback && !r.lanes.empty();
  if (r.ok() != connected && !lane_witness) {
    why << (r.ok() ? "a path" : "no path") << " (" << to_string(r.status) << ": " << r.message
        << ") but the flood fill says " << (connected ? "connected" : "not connected");
    return why.str();
  }
  if (!r.ok()) return r.path.empty() ? "" : "failed plan with a path";
  if (const std::string route = test::route_is_driven(*map, r); !route.empty()) return route;
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    const Point2 a{r.path[i - 1].x, r.path[i - 1].y}, b{r.path[i].x, r.path[i].y};
    if (!map->segment_free(a, b)) return "a segment touches a non-free cell";
    for (std::size_t k = 0; k < lim.oracle.blocked.size(); ++k)
      if (oracle::polygon_dist(lim.oracle.blocked[k], a, b) <= lim.oracle.radius - 1e-9) {
        why << "segment " << i - 1 << " comes within robot_radius of blocked polygon " << k;
        return why.str();
      }
  }
  for (LaneIndex i : r.lanes)
    if (!oracle::lane_open(*map, lim.oracle, i)) return "the route lists a closed or blocked lane";
  if (lim.oracle.blocked.empty()) {
    const PlanResult expect = Planner(std::shared_ptr<const Map>(&closed_map, [](const Map*) {
                              })).plan(req.start, req.goal);
    if (!expect.ok() || std::abs(expect.cost - r.cost) > 1e-9 * std::max(1.0, r.cost)) {
      why << "cost " << r.cost << " vs " << expect.cost << " (" << to_string(expect.status)
          << ") on the map with the lanes closed";
      return why.str();
    }
  }
  return "";
}

/// Every query of one random request case; "" when all hold.
std::string check_request_case(const Case& c, const std::shared_ptr<const Map>& map,
                               const oracle::RandomLimits& lim) {
  MapData data = map->data();
  for (LaneData& l : data.lanes)
    if (std::find(lim.closed_ids.begin(), lim.closed_ids.end(),
                  l.id.empty() ? "#" + std::to_string(l.feature_index) : l.id) !=
        lim.closed_ids.end())
      l.closed = true;
  const auto closed_map = Map::build(std::move(data));
  // Fewer queries than the other properties: each may copy the whole-map grid.
  const auto pts = endpoints(*map, c.seed, 8);
  for (std::size_t i = 0; i + 1 < pts.size(); i += 2) {
    const std::string why = check_request(map, *closed_map, pts[i], pts[i + 1], lim);
    if (!why.empty()) {
      std::ostringstream out;
      out << describe(c) << " start (" << pts[i].x << ", " << pts[i].y << ") goal (" << pts[i + 1].x
          << ", " << pts[i + 1].y << "): " << why;
      return out.str();
    }
  }
  return "";
}

oracle::RandomLimits request_limits(const Map& map, const Case& c) {
  SampleOptions inter;
  inter.passages = inter.parkings = false;
  inter.intersections = true;
  return oracle::random_limits(map, c.seed ^ 0xb10c, inter);
}

RC_GTEST_PROP(IntersectionProperty, RequestsWithClosuresAndBlocksKeepEveryGuarantee, ()) {
  const Case c = *gen_case();
  const auto map = build_case(c);
  RC_PRE(map != nullptr);
  const oracle::RandomLimits lim = request_limits(*map, c);
  const std::string why = check_request_case(c, map, lim);
  if (!why.empty()) RC_FAIL(why);
  RC_TAG(lim.closed_ids.empty() ? "no closures" : "closures",
         lim.oracle.blocked.empty() ? "no blocks" : "blocks");
}

// Request cases RapidCheck found, checked on every run.
const Case kRequestRegressions[] = {
    // A Case 2 route on lanes passes a block by more than robot_radius where
    // the flood fill's conservative blocked cells close the gap.
    {[] {
       GarageSpec s;
       s.width = 44;
       s.length = 69;
       s.long_passages = 2;
       s.cross_passages = 3;
       s.occupancy_resolution = 0.1;
       return s;
     }(),
     0.0, 6553823423795864ull},
};

TEST(IntersectionProperty, RequestRegressions) {
  for (const Case& c : kRequestRegressions) {
    const auto map = build_case(c);
    ASSERT_NE(map, nullptr);
    EXPECT_EQ(check_request_case(c, map, request_limits(*map, c)), "");
  }
}

std::string check_case(const Case& c, bool* skipped, std::vector<PlanCase>* cases) {
  const auto map = build_case(c);
  if (!map) {
    *skipped = true;
    return "";
  }
  const auto pts = endpoints(*map, c.seed, 2 * kQueries);
  for (std::size_t i = 0; i + 1 < pts.size(); i += 2) {
    PlanCase pc = PlanCase::kCase1;
    const Point2 g = pts[i + 1];
    const std::string why = check_query(map, pts[i], g, &pc);
    cases->push_back(pc);
    if (!why.empty()) {
      std::ostringstream out;
      out << describe(c) << " start (" << pts[i].x << ", " << pts[i].y << ") goal (" << g.x << ", "
          << g.y << "): " << why;
      return out.str();
    }
  }
  return "";
}

// Failing cases found by RapidCheck, kept so they are checked on every run.
const Case kRegressions[] = {
    {GarageSpec{}, 0.0, 3},
    {GarageSpec{}, 0.3, 4},
    // A fallback shortcut through the exact corner of an inflated cell: its
    // densified pieces rounded to the other side (grid walks now treat near-corner
    // crossings as touching both side cells).
    {[] {
       GarageSpec s;
       s.width = 51;
       s.length = 96;
       s.long_passages = 3;
       s.cross_passages = 3;
       s.occupancy_resolution = 0;
       return s;
     }(),
     0.1, 142487244950393733ull},
};

TEST(IntersectionProperty, Regressions) {
  for (const Case& c : kRegressions) {
    bool skipped = false;
    std::vector<PlanCase> cases;
    EXPECT_EQ(check_case(c, &skipped, &cases), "");
  }
}

RC_GTEST_PROP(IntersectionProperty, PathIffFloodFillNoLethalLaneDirectionExactBeatsPiecewise, ()) {
  const Case c = *gen_case();
  bool skipped = false;
  std::vector<PlanCase> cases;
  const std::string why = check_case(c, &skipped, &cases);
  RC_PRE(!skipped);
  auto has = [&](PlanCase k) { return std::find(cases.begin(), cases.end(), k) != cases.end(); };
  RC_TAG(has(PlanCase::kCase2) ? "with case2" : "no case2",
         has(PlanCase::kSameIntersection) ? "with same_intersection" : "no same_intersection",
         has(PlanCase::kFallback) ? "with fallback" : "no fallback");
  RC_ASSERT(why == "");
}

}  // namespace
}  // namespace laneplan
