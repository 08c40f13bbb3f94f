// Properties of Case 1 planning on random generated garages, with random start
// and goal in passages and parking areas.
//
// RapidCheck prints the failing spec and query seed; keep each one in
// kRegressions below so it is checked on every run. Reproduce a RapidCheck run
// with RC_PARAMS="reproduce=..." as printed.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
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

using oracle::clear_of_blocks;
using oracle::lane_open;
using oracle::OracleLimits;
using oracle::polygon_dist;
using oracle::random_limits;
using oracle::RandomLimits;

constexpr int kQueriesPerGarage = 12;

struct Case {
  GarageSpec spec;
  std::uint64_t query_seed = 0;
  /// 0: every lane costs its length; else the seed of random per-feature costs.
  std::uint64_t cost_seed = 0;
};

std::string describe(const Case& c) {
  std::ostringstream out;
  out << proptest::describe(c.spec) << " query_seed=" << c.query_seed
      << " cost_seed=" << c.cost_seed;
  return out.str();
}

rc::Gen<Case> gen_case() {
  return rc::gen::apply(
      [](GarageSpec spec, std::uint64_t qseed, std::uint64_t cseed) {
        Case c;
        c.spec = spec;
        c.query_seed = qseed;
        c.cost_seed = cseed;
        return c;
      },
      proptest::gen_garage({}), rc::gen::arbitrary<std::uint64_t>(),
      // Random lane costs in about half of the cases.
      rc::gen::oneOf(rc::gen::just<std::uint64_t>(0), rc::gen::arbitrary<std::uint64_t>()));
}

/// With a cost seed, about half of the lane features get a cost of their length
/// times a factor in [0.3, 3] (cheaper and dearer than metres).
void add_random_costs(MapData& data, std::uint64_t cost_seed) {
  if (cost_seed == 0) return;
  std::mt19937_64 rng(cost_seed);
  std::uniform_real_distribution<double> factor(0.3, 3.0);
  std::bernoulli_distribution pick(0.5);
  for (LaneData& l : data.lanes) {
    if (!pick(rng)) continue;
    double length = 0;
    for (std::size_t k = 1; k < l.points.size(); ++k)
      length += std::hypot(l.points[k].x - l.points[k - 1].x, l.points[k].y - l.points[k - 1].y);
    l.cost = length * factor(rng);
  }
}

/// Builds the garage (with the case's lane costs), or nullptr when the generator
/// refuses the spec.
std::shared_ptr<const Map> garage_map(const Case& c, MapData* data_out = nullptr) {
  MapData data;
  try {
    data = generate_garage(c.spec);
  } catch (const UsageError&) {
    return nullptr;
  }
  add_random_costs(data, c.cost_seed);
  if (data_out) *data_out = data;
  return Map::build(std::move(data));
}

std::vector<std::pair<Pose2, Pose2>> queries(const Map& map, std::uint64_t seed, int n) {
  const auto pts = sample_free_points(map, 2 * static_cast<std::size_t>(n), seed);
  std::vector<std::pair<Pose2, Pose2>> out;
  for (std::size_t i = 0; i + 1 < pts.size(); i += 2)
    out.push_back({{pts[i].x, pts[i].y, 0}, {pts[i + 1].x, pts[i + 1].y, 0}});
  return out;
}

double seg_dist(const Lane& l, double x, double y) {
  const double dx = l.end.x - l.start.x, dy = l.end.y - l.start.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((x - l.start.x) * dx + (y - l.start.y) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(x - (l.start.x + t * dx), y - (l.start.y + t * dy));
}

/// Exact distance from p to lane l's segment, written here (not the map's query).
double lane_dist(const Lane& l, Point2 p) { return seg_dist(l, p.x, p.y); }

/// The lanes of the map sorted by distance to p, by brute force over all lanes.
std::vector<std::pair<double, LaneIndex>> by_distance(const Map& map, Point2 p) {
  std::vector<std::pair<double, LaneIndex>> out;
  for (const Lane& l : map.lanes()) out.push_back({lane_dist(l, p), l.index});
  std::sort(out.begin(), out.end());
  return out;
}

/// The geometry tolerance of docs/design.md §3.15, written here: ties of distances
/// and a foot within it of a lane end (measured along the lane) counts as at the end.
constexpr double kTol = 1e-5;

/// The closest lanes (all within kTol of the minimum), or with k > 0 the k
/// nearest (ties at the k-th kept), or with radius > 0 every lane within it.
std::vector<LaneIndex> near_lanes(const Map& map, Point2 p, std::size_t k, double radius) {
  const auto sorted = by_distance(map, p);
  std::vector<LaneIndex> out;
  if (sorted.empty()) return out;
  const double limit = radius > 0 ? radius
                       : k > 0    ? sorted[std::min(k, sorted.size()) - 1].first + kTol
                                  : sorted.front().first + kTol;
  for (const auto& [d, i] : sorted)
    if (d <= limit + (radius > 0 ? kTol : 0)) out.push_back(i);
  return out;
}

/// Options of the oracle's mapping: the paper's rules for every lane of Psi, or a
/// reverse lane only where p projects onto it; plus lanes within cut_radius; and
/// the request's limits.
struct OracleRules {
  bool projection_only = false;
  double cut_radius = 0;
  const OracleLimits* limits = nullptr;
};

/// An independent oracle for the optimal Case 1 cost: the mapping rules of
/// Sec. III-B written here from the lane geometry (closest lanes by brute force,
/// reverse lanes and successors from the public Map API) and a plain O(V^2)
/// Dijkstra over lanes (no Boost.Graph, no bound). Lane i is "entered" at its start
/// and "left" at its end. Cuts and gaps cost their metres, the part t of a lane
/// t x Lane::cost; with every cost its length this is the optimal length.
double oracle_length(const Map& map, Point2 ps, Point2 pg, OracleRules rules = {}) {
  const double inf = std::numeric_limits<double>::infinity();
  const OracleLimits none;
  const OracleLimits& lim = rules.limits ? *rules.limits : none;
  if (ps.x == pg.x && ps.y == pg.y) return 0;
  struct Hit {
    LaneIndex lane;
    double t, cut;
  };
  // Psi as (lane, reverse_only): the given lanes and their reverse lanes.
  auto psi_from = [&](const std::vector<LaneIndex>& near) {
    std::vector<std::pair<LaneIndex, bool>> out;
    for (LaneIndex i : near) {
      out.push_back({i, false});
      for (LaneIndex r : map.reverse_lanes(i)) out.push_back({r, true});
    }
    std::sort(out.begin(), out.end());
    std::vector<std::pair<LaneIndex, bool>> uniq;
    for (const auto& e : out)
      if (uniq.empty() || uniq.back().first != e.first) uniq.push_back(e);
    return uniq;
  };
  auto hits = [&](Point2 p, bool start, const std::vector<std::pair<LaneIndex, bool>>& lanes) {
    std::vector<Hit> out;
    for (const auto& [k, reverse_only] : lanes) {
      const Lane& l = map.lane(k);
      const double dx = l.end.x - l.start.x, dy = l.end.y - l.start.y;
      const double len = std::hypot(dx, dy);
      double t = ((p.x - l.start.x) * dx + (p.y - l.start.y) * dy) / (len * len);
      if (std::abs(t * len) <= kTol) t = 0;  // level with an end: at the end
      if (std::abs((1 - t) * len) <= kTol) t = 1;
      if (rules.projection_only && reverse_only && (t < 0 || t > 1)) continue;
      auto add = [&](LaneIndex i, double ti) {
        const Lane& li = map.lane(i);
        if (!lane_open(map, lim, i)) return;
        const Point2 m = ti <= 0 ? li.start
                                 : (ti >= 1 ? li.end
                                            : Point2{li.start.x + ti * (li.end.x - li.start.x),
                                                     li.start.y + ti * (li.end.y - li.start.y)});
        if (!map.segment_free(start ? p : m, start ? m : p)) return;
        if (!clear_of_blocks(lim, p, m)) return;
        out.push_back({i, ti, std::hypot(p.x - m.x, p.y - m.y)});
      };
      if (t > 0 && t < 1)
        add(k, t);
      else if (start && t <= 0)
        add(k, 0);
      else if (start)
        for (LaneIndex u : map.successors(k)) add(u, 0);
      else if (t >= 1)
        add(k, 1);
      else
        for (LaneIndex v : map.predecessors(k)) add(v, 1);
    }
    return out;
  };
  // Psi's candidates, else the widened ones; then, with a radius, every lane
  // within it as a lane of its own (all three rules, not its reverse lanes).
  auto candidates = [&](Point2 p, bool start) {
    auto out = hits(p, start, psi_from(near_lanes(map, p, 0, 0)));
    if (out.empty()) out = hits(p, start, psi_from(near_lanes(map, p, 4, 0)));
    if (rules.cut_radius > 0) {
      std::vector<std::pair<LaneIndex, bool>> within;
      for (LaneIndex i : near_lanes(map, p, 0, rules.cut_radius)) within.push_back({i, false});
      for (const Hit& h : hits(p, start, within)) out.push_back(h);
    }
    return out;
  };
  const auto S = candidates(ps, true);
  const auto G = candidates(pg, false);
  double best = inf;
  for (const Hit& s : S)
    for (const Hit& g : G)
      if (s.lane == g.lane && (g.t - s.t) * map.lane(s.lane).length >= -kTol)
        best = std::min(best, s.cut + std::max(0.0, g.t - s.t) * map.lane(s.lane).cost + g.cut);
  // dist[i] = cost to be at the end of lane i.
  const std::size_t n = map.lane_count();
  std::vector<double> dist(n, inf);
  std::vector<char> done(n, 0);
  for (const Hit& s : S)
    dist[s.lane] = std::min(dist[s.lane], s.cut + (1 - s.t) * map.lane(s.lane).cost);
  for (std::size_t it = 0; it < n; ++it) {
    std::size_t u = n;
    for (std::size_t i = 0; i < n; ++i)
      if (!done[i] && dist[i] < inf && (u == n || dist[i] < dist[u])) u = i;
    if (u == n) break;
    done[u] = 1;
    const Lane& lu = map.lane(static_cast<LaneIndex>(u));
    for (LaneIndex v : map.successors(static_cast<LaneIndex>(u))) {
      const Lane& lv = map.lane(v);
      if (!lane_open(map, lim, v) || !map.segment_free(lu.end, lv.start) ||
          !clear_of_blocks(lim, lu.end, lv.start))
        continue;
      const double gap = std::hypot(lv.start.x - lu.end.x, lv.start.y - lu.end.y);
      // Leaving on lane v part-way (a goal hit) before reaching its end:
      for (const Hit& g : G)
        if (g.lane == v) best = std::min(best, dist[u] + gap + g.t * lv.cost + g.cut);
      dist[v] = std::min(dist[v], dist[u] + gap + lv.cost);
    }
  }
  return best;
}

/// The route read as the road it drives: consecutive lanes are successors, and the
/// start cut, the first lane from its match, the gaps between successors, every
/// lane between, the last lane to its match and the goal cut add up to the
/// length. "" or why not.
std::string route_adds_up(const Map& map, const PlanResult& r) {
  if (r.lanes.empty() || r.start_cut.size() < 2 || r.goal_cut.size() < 2) return "no route or cut";
  for (std::size_t k = 1; k < r.lanes.size(); ++k) {
    const auto& next = map.successors(r.lanes[k - 1]);
    if (std::find(next.begin(), next.end(), r.lanes[k]) == next.end())
      return "route entry " + std::to_string(k) + " is no successor of the one before";
  }
  const auto dist = [](Point2 a, Point2 b) { return std::hypot(a.x - b.x, a.y - b.y); };
  const Point2 ms = r.start_cut.back(), mg = r.goal_cut.front();
  double sum = dist(r.start_cut.front(), ms) + dist(mg, r.goal_cut.back());
  if (r.lanes.size() == 1) {
    sum += dist(ms, mg);
  } else {
    sum += dist(ms, map.lane(r.lanes.front()).end) + dist(map.lane(r.lanes.back()).start, mg);
    for (std::size_t k = 1; k < r.lanes.size(); ++k) {
      const Lane& a = map.lane(r.lanes[k - 1]);
      const Lane& b = map.lane(r.lanes[k]);
      sum += dist(a.end, b.start) + (k + 1 < r.lanes.size() ? b.length : 0.0);
    }
  }
  if (std::abs(sum - r.length) > 1e-6 * std::max(1.0, r.length)) {
    std::ostringstream why;
    why << "route pieces, gaps and cuts add up to " << sum << ", length " << r.length;
    return why.str();
  }
  return "";
}

/// Every invariant of one query. Returns "" or the first violation.
/// The planner's options and the oracle's rules of one mapping variant.
struct Variant {
  const char* name;
  ReverseMapping reverse_mapping;
  double cut_radius;
};
constexpr Variant kDefault{"paper_rules", ReverseMapping::kPaperRules, 0.0};
constexpr Variant kVariants[] = {{"projection_only", ReverseMapping::kProjectionOnly, 0.0},
                                 {"cut_radius 4", ReverseMapping::kPaperRules, 4.0},
                                 {"cut_radius 8", ReverseMapping::kPaperRules, 8.0}};

PlannerOptions options_of(const Variant& v, SearchMode mode = SearchMode::kHierarchy) {
  PlannerOptions o;
  o.mode = mode;
  o.fallback = false;  // the oracle is the road network's
  o.reverse_mapping = v.reverse_mapping;
  o.cut_radius = v.cut_radius;
  return o;
}

/// True when some lane's cost is not its length (a case with random costs).
bool has_costs(const Map& map) {
  return std::any_of(map.lanes().begin(), map.lanes().end(),
                     [](const Lane& l) { return l.cost != l.length; });
}

std::string check_variant(const Map& map, const Pose2& s, const Pose2& g, const Variant& variant) {
  std::ostringstream why;
  const PlannerOptions o = options_of(variant);
  const PlanResult r = Planner(std::shared_ptr<const Map>(&map, [](const Map*) {}), o).plan(s, g);
  const double straight = std::hypot(g.x - s.x, g.y - s.y);
  const double oracle = oracle_length(
      map, {s.x, s.y}, {g.x, g.y},
      {variant.reverse_mapping == ReverseMapping::kProjectionOnly, variant.cut_radius});
  if (!r.ok()) {
    // Statuses are fine only when the oracle agrees there is no road path.
    if (std::isfinite(oracle) && r.status == PlanStatus::kNoPath) {
      why << "no_path but the oracle found " << oracle;
      return why.str();
    }
    if (r.status != PlanStatus::kNoPath && r.status != PlanStatus::kStartNotMappable &&
        r.status != PlanStatus::kGoalNotMappable) {
      why << "unexpected status " << to_string(r.status) << ": " << r.message;
      return why.str();
    }
    if (!r.path.empty()) return "failed plan with a path";
    return "";
  }
  // Case 1 without the fallback: cost = cuts + gaps + lane costs, the oracle's.
  if (std::abs(r.cost - oracle) > 1e-9 * std::max(1.0, oracle)) {
    why << "cost " << r.cost << " != oracle " << oracle;
    return why.str();
  }
  if (!has_costs(map) && std::abs(r.length - oracle) > 1e-9 * std::max(1.0, oracle)) {
    why << "length " << r.length << " != oracle " << oracle;
    return why.str();
  }
  if (r.plan_case == PlanCase::kCase1) {
    const std::string route = route_adds_up(map, r);
    if (!route.empty()) return route;
  }
  if (const std::string route = test::route_is_driven(map, r); !route.empty()) return route;
  if (r.path.front().x != s.x || r.path.front().y != s.y) return "path does not start at p_s";
  if (r.path.back().x != g.x || r.path.back().y != g.y) return "path does not end at p_g";
  if (r.length < straight - 1e-9) return "length below straight-line distance";
  double poly = 0;
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    const PathPoint& p = r.path[i];
    if (map.static_cell({p.x, p.y}) != StaticCell::kFree) {
      why << "point " << i << " (" << p.x << ", " << p.y << ") in an inflated obstacle";
      return why.str();
    }
    if (i == 0) continue;
    const PathPoint& a = r.path[i - 1];
    const double len = std::hypot(p.x - a.x, p.y - a.y);
    poly += len;
    if (len > o.spacing + 1e-9) return "spacing exceeded";
    if (a.lane == kNoLane) continue;
    // Between the cuts: along lane a.lane in its direction, or a connection gap
    // into it (shorter than connect_distance, ending at its start).
    const Lane& l = map.lane(a.lane);
    const bool along =
        seg_dist(l, a.x, a.y) < 1e-7 && seg_dist(l, p.x, p.y) < 1e-7 &&
        (len < 1e-12 || angle_difference(std::atan2(p.y - a.y, p.x - a.x), l.heading) < 1e-6);
    bool gap = false;
    for (LaneIndex v : map.predecessors(a.lane)) {
      const Lane& lv = map.lane(v);
      const Lane link{kNoLane, 0,     0, lv.end,
                      l.start, 0,     0, std::atan2(l.start.y - lv.end.y, l.start.x - lv.end.x),
                      false,   false, ""};
      if (std::hypot(l.start.x - lv.end.x, l.start.y - lv.end.y) < map.options().connect_distance &&
          seg_dist(link, a.x, a.y) < 1e-7 && seg_dist(link, p.x, p.y) < 1e-7 &&
          (len < 1e-12 || angle_difference(std::atan2(p.y - a.y, p.x - a.x), link.heading) < 1e-6))
        gap = true;
    }
    if (!along && !gap) {
      why << "segment " << i - 1 << " (" << a.x << ", " << a.y << ") -> (" << p.x << ", " << p.y
          << ") leaves lane " << l.name << " (" << l.start.x << ", " << l.start.y << ") -> ("
          << l.end.x << ", " << l.end.y << ") or runs against it";
      return why.str();
    }
    if (!l.usable()) return "path uses a closed or blocked lane";
  }
  if (std::abs(poly - r.length) > 1e-6) return "reported length differs from the polyline";
  // The three search modes agree.
  for (SearchMode m :
       {SearchMode::kMultiSource, SearchMode::kBranchAndBound, SearchMode::kBruteForce}) {
    const PlannerOptions om = options_of(variant, m);
    const PlanResult rm =
        Planner(std::shared_ptr<const Map>(&map, [](const Map*) {}), om).plan(s, g);
    if (!rm.ok() || std::abs(rm.cost - r.cost) > 1e-9 * std::max(1.0, r.cost) ||
        (!has_costs(map) && std::abs(rm.length - r.length) > 1e-9)) {
      why << "mode " << static_cast<int>(m) << " gives cost " << rm.cost << ", length " << rm.length
          << " vs " << r.cost << ", " << r.length;
      return why.str();
    }
  }
  // The same query twice gives the same path.
  const PlanResult again =
      Planner(std::shared_ptr<const Map>(&map, [](const Map*) {}), o).plan(s, g);
  if (again.path.size() != r.path.size()) return "second run differs";
  for (std::size_t i = 0; i < r.path.size(); ++i)
    if (again.path[i].x != r.path[i].x || again.path[i].y != r.path[i].y ||
        again.path[i].lane != r.path[i].lane)
      return "second run differs";
  return "";
}

/// check_variant, its answer prefixed with the variant's name.
std::string check_query(const Map& map, const Pose2& s, const Pose2& g,
                        const Variant& variant = kDefault) {
  std::string why = check_variant(map, s, g, variant);
  if (why.empty() && variant.cut_radius > 0) {
    // A radius only adds candidates: never a dearer path, never a lost one.
    const auto shared = std::shared_ptr<const Map>(&map, [](const Map*) {});
    const PlanResult base = Planner(shared, options_of(kDefault)).plan(s, g);
    const PlanResult more = Planner(shared, options_of(variant)).plan(s, g);
    if (base.ok() && (!more.ok() || more.cost > base.cost + 1e-9))
      why = "cut_radius plan " + std::to_string(more.cost) + " (" + to_string(more.status) +
            ") is worse than the default's " + std::to_string(base.cost);
  }
  return why.empty() ? why : std::string("[") + variant.name + "] " + why;
}

/// All invariants on one garage; "" when they hold. *failed counts queries that
/// ended in a status other than ok.
std::string check_case(const Case& c, bool* skipped = nullptr, int* failed = nullptr) {
  const auto map = garage_map(c);
  if (!map) {
    if (skipped) *skipped = true;
    return "";
  }
  int q = 0;
  for (const auto& [s, g] : queries(*map, c.query_seed, kQueriesPerGarage)) {
    if (failed && !Planner(map).plan(s, g).ok()) ++*failed;
    // Every query under the default rules, and under one other variant in turn.
    std::string why = check_query(*map, s, g);
    if (why.empty()) why = check_query(*map, s, g, kVariants[q++ % std::size(kVariants)]);
    if (!why.empty()) {
      std::ostringstream out;
      out << describe(c) << " start (" << s.x << ", " << s.y << ") goal (" << g.x << ", " << g.y
          << "): " << why;
      return out.str();
    }
  }
  return "";
}

/// Shuffling the features of the file leaves every cost (and, without lane
/// costs, every length) unchanged.
std::string check_shuffle(const Case& c) {
  MapData data;
  const auto map = garage_map(c, &data);
  if (!map) return "";
  std::mt19937_64 rng(c.query_seed);
  std::shuffle(data.areas.begin(), data.areas.end(), rng);
  std::shuffle(data.lanes.begin(), data.lanes.end(), rng);
  const auto shuffled = Map::build(std::move(data));
  if (shuffled->stats().reverse_pairs != map->stats().reverse_pairs)
    return describe(c) + ": reverse pair count changes with feature order";
  const Planner a(map), b(shuffled);
  for (const auto& [s, g] : queries(*map, c.query_seed, kQueriesPerGarage)) {
    const PlanResult ra = a.plan(s, g), rb = b.plan(s, g);
    if (ra.status != rb.status || std::abs(ra.cost - rb.cost) > 1e-9 * std::max(1.0, ra.cost) ||
        (c.cost_seed == 0 && std::abs(ra.length - rb.length) > 1e-9)) {
      std::ostringstream out;
      out << describe(c) << " start (" << s.x << ", " << s.y << ") goal (" << g.x << ", " << g.y
          << "): " << to_string(ra.status) << " " << ra.cost << " / " << ra.length
          << " m vs shuffled " << to_string(rb.status) << " " << rb.cost << " / " << rb.length
          << " m";
      return out.str();
    }
  }
  return "";
}

// Failing cases found by RapidCheck, kept so they are checked on every run.
const Case kRegressions[] = {
    {GarageSpec{}, 1}, {GarageSpec{}, 2, 7},  // the demo garage with random lane costs
};

TEST(PlannerProperty, Regressions) {
  for (const Case& c : kRegressions) {
    EXPECT_EQ(check_case(c), "");
    EXPECT_EQ(check_shuffle(c), "");
  }
}

RC_GTEST_PROP(PlannerProperty, PathsAreValidExactAndDeterministic, ()) {
  const Case c = *gen_case();
  bool skipped = false;
  int failed = 0;
  const std::string why = check_case(c, &skipped, &failed);
  RC_PRE(!skipped);
  RC_TAG(c.spec.occupancy_resolution > 0 ? "occupancy" : "semantic only",
         c.spec.seed == 0 ? "regular" : "varied", c.cost_seed == 0 ? "lengths" : "lane costs",
         failed == 0 ? "all planned" : (failed <= 2 ? "1-2 statuses" : ">2 statuses"));
  RC_ASSERT(why == "");
}

RC_GTEST_PROP(PlannerProperty, FeatureOrderDoesNotChangeLengths, ()) {
  const Case c = *gen_case();
  RC_ASSERT(check_shuffle(c) == "");
}

// --- requests: per-query closures and blocked areas ---------------------------------

std::string check_request(const std::shared_ptr<const Map>& map, const Pose2& s, const Pose2& g,
                          const RandomLimits& lim) {
  std::ostringstream why;
  PlanRequest req;
  req.start = s;
  req.goal = g;
  req.closed_lanes = lim.closed_ids;
  req.blocked = lim.oracle.blocked;
  PlannerOptions o;
  o.fallback = false;  // the oracle is the road network's
  const PlanResult r = Planner(map, o).plan(req);
  const double radius = lim.oracle.radius;
  const bool start_blocked = !clear_of_blocks(lim.oracle, {s.x, s.y}, {s.x, s.y});
  const bool goal_blocked = !clear_of_blocks(lim.oracle, {g.x, g.y}, {g.x, g.y});
  if (start_blocked || goal_blocked) {
    const PlanStatus want =
        start_blocked ? PlanStatus::kStartInObstacle : PlanStatus::kGoalInObstacle;
    if (r.status != want) return std::string("a blocked end gives ") + to_string(r.status);
    return "";
  }
  OracleRules rules;
  rules.limits = &lim.oracle;
  const double oracle = oracle_length(*map, {s.x, s.y}, {g.x, g.y}, rules);
  if (!r.ok()) {
    if (std::isfinite(oracle)) {
      why << to_string(r.status) << " (" << r.message << ") but the oracle found " << oracle;
      return why.str();
    }
    return r.path.empty() ? "" : "failed plan with a path";
  }
  if (std::abs(r.cost - oracle) > 1e-9 * std::max(1.0, oracle)) {
    why << "cost " << r.cost << " != oracle " << oracle;
    return why.str();
  }
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    const Point2 a{r.path[i - 1].x, r.path[i - 1].y}, b{r.path[i].x, r.path[i].y};
    for (std::size_t k = 0; k < lim.oracle.blocked.size(); ++k)
      if (polygon_dist(lim.oracle.blocked[k], a, b) <= radius - 1e-9) {
        why << "segment " << i - 1 << " comes within robot_radius of blocked polygon " << k;
        return why.str();
      }
    if (r.path[i - 1].lane != kNoLane && !lane_open(*map, lim.oracle, r.path[i - 1].lane))
      return "the path runs along a closed or blocked lane";
  }
  for (LaneIndex i : r.lanes)
    if (!lane_open(*map, lim.oracle, i)) return "the route lists a closed or blocked lane";
  return "";
}

// Per-query closures and blocked polygons on random garages: the planner agrees
// with the oracle given the same limits, and never comes near a blocked area.
RC_GTEST_PROP(PlannerProperty, RequestsWithClosuresAndBlocksMatchTheOracle, ()) {
  const Case c = *gen_case();
  const auto map = garage_map(c);
  RC_PRE(map != nullptr);
  SampleOptions anywhere;
  anywhere.intersections = true;
  const RandomLimits lim = random_limits(*map, c.query_seed ^ 0xb10c, anywhere);
  for (const auto& [s, g] : queries(*map, c.query_seed, kQueriesPerGarage)) {
    const std::string why = check_request(map, s, g, lim);
    if (!why.empty())
      RC_FAIL(describe(c) + " start (" + std::to_string(s.x) + ", " + std::to_string(s.y) +
              ") goal (" + std::to_string(g.x) + ", " + std::to_string(g.y) + "): " + why);
  }
  RC_TAG(lim.closed_ids.empty() ? "no closures" : "closures",
         lim.oracle.blocked.empty() ? "no blocks" : "blocks");
}

// Any start and goal on or around the map, obstacles and the outside included:
// plan() never throws, and a failure is a status with a message and no path.
RC_GTEST_PROP(PlannerProperty, AnyPointGivesAPathOrAStatus, ()) {
  const Case c = *gen_case();
  const auto map = garage_map(c);
  RC_PRE(map != nullptr);
  const Bounds2 b = map->bounds();
  std::mt19937_64 rng(c.query_seed);
  std::uniform_real_distribution<double> ux(b.min_x - 5, b.max_x + 5), uy(b.min_y - 5, b.max_y + 5);
  const Planner planner(map);
  int ok = 0;
  for (int q = 0; q < 40; ++q) {
    const Pose2 s{ux(rng), uy(rng), 0}, g{ux(rng), uy(rng), 0};
    PlanResult r;
    try {
      r = planner.plan(s, g);
    } catch (const std::exception& e) {
      RC_FAIL(describe(c) + ": plan() threw " + e.what());
    }
    if (r.ok()) {
      ++ok;
      RC_ASSERT(!r.path.empty());
      RC_ASSERT(map->static_cell({s.x, s.y}) == StaticCell::kFree);
      RC_ASSERT(map->static_cell({g.x, g.y}) == StaticCell::kFree);
    } else {
      RC_ASSERT(r.path.empty());
      RC_ASSERT(!r.message.empty());
      const bool start_bad = map->static_cell({s.x, s.y}) != StaticCell::kFree;
      if (r.status == PlanStatus::kStartInObstacle || r.status == PlanStatus::kStartOutsideMap)
        RC_ASSERT(start_bad);
    }
  }
  RC_TAG(ok > 0 ? "some planned" : "none planned");
}

}  // namespace
}  // namespace laneplan
