// Properties of the reference line (src/plan/smoothing.cpp) on random generated
// garages with random limits: every smoothed leg meets every hard limit, checked
// with geometry written here; through the public API (via-points and blocked
// areas included), PlannerOptions::smooth changes neither status nor cost, keeps
// clear of the blocked areas and never raises the max curvature.
//
// Reproduce a RapidCheck run with RC_PARAMS="reproduce=..." as printed.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "garage_gen.hpp"
#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/sampling.hpp"
#include "laneplan/error.hpp"
#include "laneplan/planner.hpp"
#include "plan/smoothing.hpp"
#include "smooth_check.hpp"

namespace laneplan {
namespace {

constexpr int kQueriesPerGarage = 12;
constexpr double kPi = 3.14159265358979323846;

struct Case {
  GarageSpec spec;
  std::uint64_t query_seed = 0;
  bool intersections = false;  ///< also draw query points inside intersections
  PlannerOptions options;
};

std::string describe(const Case& c) {
  std::ostringstream out;
  out.precision(17);
  out << proptest::describe(c.spec) << " query_seed=" << c.query_seed
      << " intersections=" << c.intersections << " max_offset=" << c.options.smooth_max_offset
      << " max_heading=" << c.options.smooth_max_heading << " pull=" << c.options.smooth_pull;
  return out.str();
}

/// Garages as in planner_prop.cpp; limits from tight to loose, the pull over
/// six decades (the default in half of the cases).
rc::Gen<Case> gen_case() {
  return rc::gen::apply(
      [](GarageSpec spec, std::uint64_t qseed, bool inter, int offset_cm, int heading_deg,
         int pull_tenths) {
        Case c;
        c.spec = spec;
        c.query_seed = qseed;
        c.intersections = inter;
        c.options.smooth_max_offset = offset_cm / 100.0;
        c.options.smooth_max_heading = heading_deg * kPi / 180.0;
        if (pull_tenths != 100) c.options.smooth_pull = std::pow(10.0, pull_tenths / 10.0);
        return c;
      },
      proptest::gen_garage({}), rc::gen::arbitrary<std::uint64_t>(), rc::gen::arbitrary<bool>(),
      rc::gen::inRange(1, 101), rc::gen::inRange(0, 91),
      rc::gen::oneOf(rc::gen::just(100), rc::gen::inRange(-40, 21)));
}

std::shared_ptr<const Map> garage_map(const Case& c) {
  try {
    return Map::build(generate_garage(c.spec));
  } catch (const UsageError&) {
    return nullptr;
  }
}

/// Start, goal and a point that may serve as a via-point, drawn together.
struct Query {
  Pose2 s, g, via;
};

std::vector<Query> queries(const Map& map, const Case& c) {
  SampleOptions where;
  where.intersections = c.intersections;
  const auto pts = sample_free_points(map, 3 * kQueriesPerGarage, c.query_seed, where);
  std::vector<Query> out;
  for (std::size_t i = 0; i + 2 < pts.size(); i += 3)
    out.push_back({{pts[i].x, pts[i].y, 0},
                   {pts[i + 2].x, pts[i + 2].y, 0},
                   {pts[i + 1].x, pts[i + 1].y, 0}});
  return out;
}

using smooth_check::broken_limit;
using smooth_check::length;
using smooth_check::max_curvature;

double seg_dist(const PathPoint& p, const PathPoint& a, const PathPoint& b) {
  return smooth_check::seg_dist(p.x, p.y, a, b);
}

std::string where(const Case& c, Pose2 s, Pose2 g) {
  return describe(c) + " query (" + std::to_string(s.x) + ", " + std::to_string(s.y) + ") -> (" +
         std::to_string(g.x) + ", " + std::to_string(g.y) + "): ";
}

RC_GTEST_PROP(SmoothProperty, SmoothedLegsMeetEveryLimit, ()) {
  const Case c = *gen_case();
  const auto map = garage_map(c);
  RC_PRE(map != nullptr);
  const Planner planner(map);
  const detail::SegmentTest free = [&](Point2 a, Point2 b) { return map->segment_free(a, b); };
  int moved = 0, planned = 0;
  for (const auto& [s, g, unused] : queries(*map, c)) {
    const PlanResult raw = planner.plan(s, g);
    if (!raw.ok()) continue;
    ++planned;
    const Path out = detail::smooth_leg(*map, raw.path, c.options, free);
    const std::string why = broken_limit(*map, raw.path, out, c.options, free);
    if (!why.empty()) RC_FAIL(where(c, s, g) + why);
    for (std::size_t i = 0; i < out.size(); ++i)
      if (out[i].x != raw.path[i].x || out[i].y != raw.path[i].y) {
        ++moved;
        break;
      }
  }
  RC_TAG(planned == 0 ? "none planned" : (moved == planned ? "all smoothed" : "some kept raw"));
}

/// Distance from segment ab to the axis-aligned square of half size h at m:
/// 0 when they meet, else reached at an end point or a corner.
double to_square(Point2 a, Point2 b, Point2 m, double h) {
  const auto in = [&](Point2 p) { return std::abs(p.x - m.x) <= h && std::abs(p.y - m.y) <= h; };
  const PathPoint pa{a.x, a.y, 0, kNoLane}, pb{b.x, b.y, 0, kNoLane};
  const Point2 corners[4] = {
      {m.x - h, m.y - h}, {m.x + h, m.y - h}, {m.x + h, m.y + h}, {m.x - h, m.y + h}};
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) {
    const PathPoint c0{corners[k].x, corners[k].y, 0, kNoLane};
    const PathPoint c1{corners[(k + 1) % 4].x, corners[(k + 1) % 4].y, 0, kNoLane};
    best = std::min({best, seg_dist(pa, c0, c1), seg_dist(pb, c0, c1), seg_dist(c0, pa, pb)});
    // A proper crossing of ab with this side.
    const auto side = [](const PathPoint& p, const PathPoint& q, const PathPoint& r) {
      return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
    };
    if (side(pa, pb, c0) * side(pa, pb, c1) < 0 && side(c0, c1, pa) * side(c0, c1, pb) < 0)
      best = 0;
  }
  return in(a) || in(b) ? 0.0 : best;
}

/// The centre of a 1 m square just inside the sharpest corner of `p`, where a
/// smoothed corner would cut: its nearest corner robot_radius + 0.1 m away.
Point2 inside_corner(const Path& p, double radius) {
  std::size_t best = 0;
  double turn = -1;
  Point2 dir{1, 0};
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const double ux = p[i].x - p[i - 1].x, uy = p[i].y - p[i - 1].y;
    const double vx = p[i + 1].x - p[i].x, vy = p[i + 1].y - p[i].y;
    const double lu = std::hypot(ux, uy), lv = std::hypot(vx, vy);
    if (lu <= 1e-9 || lv <= 1e-9) continue;
    const double t = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
    const double bx = vx / lv - ux / lu, by = vy / lv - uy / lu, lb = std::hypot(bx, by);
    if (t <= turn || lb <= 1e-9) continue;
    best = i;
    turn = t;
    dir = {bx / lb, by / lb};
  }
  const double d = 0.5 * std::sqrt(2.0) + radius + 0.1;
  return {p[best].x + d * dir.x, p[best].y + d * dir.y};
}

Ring square_at(Point2 m) {
  return {{m.x - 0.5, m.y - 0.5},
          {m.x + 0.5, m.y - 0.5},
          {m.x + 0.5, m.y + 0.5},
          {m.x - 0.5, m.y + 0.5}};
}

/// "" when the smoothed result b keeps what smoothing must not change in the raw
/// result a (status, cost, legs and their joints) and reports its own curvature
/// and length, no larger a max curvature than a's.
std::string changed(const PlanResult& a, const PlanResult& b) {
  if (a.status != b.status) return "status";
  if (a.cost != b.cost) return "cost";
  if (!a.ok()) return "";
  if (a.legs.size() != b.legs.size()) return "legs";
  for (const PlanLeg& leg : b.legs) {
    const PathPoint p = a.path[leg.first_point], q = b.path[leg.first_point];
    if (p.x != q.x || p.y != q.y) return "joint moved";
  }
  if (b.curvature.max > a.curvature.max + 1e-9) return "curvature rose";
  if (std::abs(a.curvature.max - max_curvature(a.path)) > 1e-9) return "raw curvature";
  if (std::abs(b.curvature.max - max_curvature(b.path)) > 1e-9) return "smoothed curvature";
  if (std::abs(b.length - length(b.path)) > 1e-9) return "length";
  return "";
}

// Through the public API, with a via-point in every third query and in every
// other one a blocked square just inside the raw path's sharpest corner: smooth changes neither
// status, cost nor the legs' joints, the whole path meets the limits (its max curvature too, across
// the joint at a via-point), and it stays clear of the blocked square.
RC_GTEST_PROP(SmoothProperty, PlannerSmoothKeepsStatusAndCost, ()) {
  const Case c = *gen_case();
  const auto map = garage_map(c);
  RC_PRE(map != nullptr);
  PlannerOptions smooth = c.options;
  smooth.smooth = true;
  const Planner plain(map, c.options), smoothed(map, smooth);
  const double radius = map->options().robot_radius;
  int ok = 0, near = 0, n = 0;
  const auto map_free = [&](Point2 a, Point2 b) { return map->segment_free(a, b); };
  for (const auto& [s, g, via] : queries(*map, c)) {
    PlanRequest req;
    req.start = s;
    req.goal = g;
    if (n++ % 3 == 1) req.via.push_back(via);
    Point2 m;
    if (n % 2 == 0) {
      const PlanResult first = plain.plan(req);
      if (first.ok() && first.path.size() >= 3) {
        m = inside_corner(first.path, radius);
        req.blocked.push_back(square_at(m));
      }
    }
    const PlanResult a = plain.plan(req), b = smoothed.plan(req);
    const std::string at = where(c, s, g) + (req.via.empty() ? "" : "with via: ");
    std::string why = changed(a, b);
    std::vector<std::size_t> joints;
    for (std::size_t k = 1; k < b.legs.size(); ++k) joints.push_back(b.legs[k].first_point);
    if (why.empty() && a.ok())
      why = broken_limit(*map, a.path, b.path, c.options, map_free, joints);
    if (!why.empty()) RC_FAIL(at + why);
    ok += a.ok() ? 1 : 0;
    for (std::size_t i = 0; i + 1 < b.path.size() && !req.blocked.empty(); ++i) {
      const Point2 p{b.path[i].x, b.path[i].y}, q{b.path[i + 1].x, b.path[i + 1].y};
      const double d = to_square(p, q, m, 0.5);
      if (d <= radius - 1e-9) RC_FAIL(at + "segment " + std::to_string(i) + " too near the square");
      near += d < radius + 0.3 ? 1 : 0;
    }
  }
  RC_TAG(ok == 0 ? "none planned" : "some planned",
         near > 0 ? "passes near a square" : "not near a square");
}

}  // namespace
}  // namespace laneplan
