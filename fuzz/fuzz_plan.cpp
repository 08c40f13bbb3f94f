// Fuzz target: Planner and Planner::plan(PlanRequest), structure-aware. The
// input (read with libFuzzer's FuzzedDataProvider) chooses one of two maps built
// once (the demo garage and a small garage), every PlannerOptions field (in and
// out of its documented range, NaN and infinities included), start, goal, up to
// four via-points, closed lanes (real and unknown ids) and up to two blocked
// polygons, with points that are not finite, anywhere in the map's bounds, on a
// lane, near a lane, inside an intersection or on a free cell. It checks the
// contracts of include/laneplan/planner.hpp and docs/planning.md:
// - Planner construction throws UsageError exactly when an option is out of its
//   documented range, and nothing else;
// - plan() throws UsageError exactly for an unknown closed lane id or a blocked
//   polygon that validate_blocked refuses, and nothing else;
// - a failure has a status, a message and no path; the first point that fails
//   the checks of stage 1 (finite, on the grid, on a free cell) gives the status;
// - a path starts at the start, passes every via-point (the legs' joints) and
//   ends at the goal, exactly; its points are finite and on free cells, its
//   segments obstacle-free and farther than robot_radius from every blocked
//   polygon; length is the polyline's; legs, costs and lengths add up.
// A check that fails calls std::abort(), so libFuzzer keeps the input.
#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/sampling.hpp"
#include "laneplan/error.hpp"
#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"

namespace {

using laneplan::Map;
using laneplan::PlannerOptions;
using laneplan::PlanRequest;
using laneplan::PlanResult;
using laneplan::PlanStatus;
using laneplan::Point2;
using laneplan::Pose2;
using laneplan::Ring;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

/// Prints why before aborting, so a crash report says which check failed.
[[noreturn]] void fail(const char* why) {
  std::fprintf(stderr, "fuzz_plan: %s\n", why);
  std::abort();
}

/// A map and what the fuzzer draws points from, built once.
struct FuzzMap {
  std::shared_ptr<const Map> map;
  std::vector<Point2> free_points;          ///< passages and parking areas
  std::vector<Point2> intersection_points;  ///< free cells inside intersections
  std::vector<laneplan::Bounds2> intersections;
  std::vector<std::string> lane_ids;  ///< every lane feature id of the map
};

FuzzMap make_fuzz_map(const laneplan::GarageSpec& spec) {
  FuzzMap f;
  f.map = Map::build(laneplan::generate_garage(spec));
  // The crossing fields and the fallback grid now, not in the first input that
  // needs them: under ASan they take seconds on the demo garage, which libFuzzer
  // would count against that input's -timeout. (Their first use racing between
  // threads is PlannerThreads' business.)
  laneplan::prepare_grids(*f.map);
  f.free_points = laneplan::sample_free_points(*f.map, 64, 1);
  laneplan::SampleOptions inter;
  inter.passages = inter.parkings = false;
  inter.intersections = true;
  f.intersection_points = laneplan::sample_free_points(*f.map, 64, 2, inter);
  for (const laneplan::AreaData& a : f.map->data().areas) {
    if (a.kind != laneplan::AreaKind::kIntersection) continue;
    laneplan::Bounds2 b;
    for (const laneplan::PolygonData& poly : a.polygons)
      for (const Point2& p : poly.outer) b.extend(p);
    f.intersections.push_back(b);
  }
  const auto& lanes = f.map->data().lanes;
  for (std::size_t i = 0; i < lanes.size(); ++i)
    f.lane_ids.push_back(lanes[i].id.empty() ? "#" + std::to_string(i) : lanes[i].id);
  return f;
}

/// The demo garage (data/garage/, GarageSpec{}) and a small one (fuzz_request's):
/// the small one plans fast, the demo one has every feature at its real size.
const FuzzMap& fuzz_map(bool small) {
  static const FuzzMap demo = make_fuzz_map(laneplan::GarageSpec{});
  static const FuzzMap little = [] {
    laneplan::GarageSpec spec;
    spec.width = 30;
    spec.length = 40;
    spec.long_passages = 2;
    spec.cross_passages = 2;
    spec.occupancy_resolution = 0.1;
    return make_fuzz_map(spec);
  }();
  return small ? little : demo;
}

// --- numbers ---------------------------------------------------------------

/// Values that break careless code: not finite, huge, tiny, signed zero.
double special_number(FuzzedDataProvider& in) {
  static constexpr double kSpecial[] = {
      kNaN, kInf,   -kInf,   1e300, -1e300, 0.0,      -0.0,
      -1.0, 1e-300, -1e-300, 1e-9,  1e9,    4.9e-324, 1.7976931348623157e308};
  return in.PickValueInArray(kSpecial);
}

/// An option value: its default, a value in [lo, hi], one of the ends (or just
/// past one), or a special number.
double option_number(FuzzedDataProvider& in, double def, double lo, double hi) {
  switch (in.ConsumeIntegralInRange<int>(0, 7)) {
    case 0:
    case 1:
    case 2:
      return def;
    case 3:
    case 4:
      return in.ConsumeFloatingPointInRange(lo, hi);
    case 5:
      return in.ConsumeBool() ? lo : hi;
    case 6:
      return in.ConsumeBool() ? std::nextafter(lo, -kInf) : std::nextafter(hi, kInf);
    default:
      return special_number(in);
  }
}

/// The documented ranges (planner.hpp, docs/planning.md), written again here so
/// that validate() is checked against the documentation, not against itself.
bool options_in_range(const PlannerOptions& o) {
  auto in = [](double v, double lo, double hi) { return v >= lo && v <= hi; };
  // spacing: [0.001, 100] since fuzz/regressions/plan/spacing_1e-9_int_overflow (it
  // was (0, 100], and 1e-9 m overflowed the step count of densify).
  return in(o.spacing, 0.001, 100) && in(o.tie_tolerance, 0, 1) && in(o.cut_radius, 0, 100) &&
         in(o.on_lane_tolerance, 0, 1) && o.widen_lanes >= 1 && o.widen_lanes <= 1000 &&
         in(o.smooth_max_offset, 0, 10) && in(o.smooth_max_heading, 0, kPi / 2) &&
         o.smooth_pull > 0 && o.smooth_pull <= 1e6 && in(o.min_turn_radius, 0, 100) &&
         in(o.turn_weight, 0, 100);
}

PlannerOptions consume_options(FuzzedDataProvider& in) {
  PlannerOptions o;
  o.mode = in.PickValueInArray(
      {laneplan::SearchMode::kHierarchy, laneplan::SearchMode::kMultiSource,
       laneplan::SearchMode::kBranchAndBound, laneplan::SearchMode::kBruteForce});
  o.intersection_mode = in.PickValueInArray(
      {laneplan::IntersectionMode::kExact, laneplan::IntersectionMode::kPiecewise});
  o.reverse_mapping = in.PickValueInArray(
      {laneplan::ReverseMapping::kPaperRules, laneplan::ReverseMapping::kProjectionOnly});
  o.fallback = !in.ConsumeBool();  // the default (on) for a zero byte
  o.smooth = in.ConsumeBool();
  o.spacing = option_number(in, 0.1, 0.001, 100);
  o.tie_tolerance = option_number(in, 1e-6, 0, 1);
  o.cut_radius = option_number(in, 0, 0, 100);
  o.on_lane_tolerance = option_number(in, 0.05, 0, 1);
  o.smooth_max_offset = option_number(in, 0.3, 0, 10);
  o.smooth_max_heading = option_number(in, 0.5235987755982988, 0, kPi / 2);
  o.smooth_pull = option_number(in, 0.001, 1e-6, 1e6);
  switch (in.ConsumeIntegralInRange<int>(0, 3)) {
    case 0:
      break;  // the default, 4
    case 1:
      o.widen_lanes = in.ConsumeIntegralInRange<int>(1, 1000);
      break;
    case 2:
      o.widen_lanes = in.PickValueInArray({0, 1, 1000, 1001, -1});
      break;
    default:
      o.widen_lanes = in.ConsumeIntegral<int>();
  }
  o.min_turn_radius = option_number(in, 0, 0, 100);
  o.turn_weight = option_number(in, 0, 0, 100);
  return o;
}

// --- points ----------------------------------------------------------------

double lerp(double a, double b, double t) { return a + (b - a) * t; }

/// A point: not finite or far away, anywhere in the bounds, on or near a lane,
/// inside an intersection, or a known free cell (so that most plans succeed).
Point2 consume_point(FuzzedDataProvider& in, const FuzzMap& f) {
  const Map& map = *f.map;
  const laneplan::Bounds2 b = map.bounds();
  switch (in.ConsumeIntegralInRange<int>(0, 6)) {
    case 0: {  // one coordinate special, or both
      const Point2 p{in.ConsumeBool() ? special_number(in) : lerp(b.min_x, b.max_x, 0.5),
                     in.ConsumeBool() ? special_number(in) : lerp(b.min_y, b.max_y, 0.5)};
      return p;
    }
    case 1: {  // anywhere in the bounds, or a little past them
      const double tx = in.ConsumeFloatingPointInRange(-0.05, 1.05);
      const double ty = in.ConsumeFloatingPointInRange(-0.05, 1.05);
      return {lerp(b.min_x, b.max_x, tx), lerp(b.min_y, b.max_y, ty)};
    }
    case 2:
    case 3: {  // exactly on a lane (t = 0 and t = 1 are its nodes), or near it
      const auto& lane = map.lane(in.ConsumeIntegralInRange<laneplan::LaneIndex>(
          0, static_cast<laneplan::LaneIndex>(map.lane_count() - 1)));
      const double t =
          in.ConsumeBool() ? in.PickValueInArray({0.0, 0.5, 1.0}) : in.ConsumeProbability<double>();
      Point2 p{lerp(lane.start.x, lane.end.x, t), lerp(lane.start.y, lane.end.y, t)};
      if (in.ConsumeBool()) {  // sideways, within 4 m
        const double d = in.ConsumeFloatingPointInRange(-4.0, 4.0);
        p.x -= std::sin(lane.heading) * d;
        p.y += std::cos(lane.heading) * d;
      }
      return p;
    }
    case 4: {  // in an intersection's bounding box
      if (f.intersections.empty()) return {b.min_x, b.min_y};
      const laneplan::Bounds2& x =
          f.intersections[in.ConsumeIntegralInRange<std::size_t>(0, f.intersections.size() - 1)];
      return {lerp(x.min_x, x.max_x, in.ConsumeProbability<double>()),
              lerp(x.min_y, x.max_y, in.ConsumeProbability<double>())};
    }
    case 5:
      if (f.intersection_points.empty()) return {b.min_x, b.min_y};
      return f.intersection_points[in.ConsumeIntegralInRange<std::size_t>(
          0, f.intersection_points.size() - 1)];
    default:
      if (f.free_points.empty()) return {b.min_x, b.min_y};
      return f.free_points[in.ConsumeIntegralInRange<std::size_t>(0, f.free_points.size() - 1)];
  }
}

Pose2 consume_pose(FuzzedDataProvider& in, const FuzzMap& f) {
  const Point2 p = consume_point(in, f);
  const double theta =
      in.ConsumeBool() ? special_number(in) : in.ConsumeFloatingPointInRange(-4.0, 4.0);
  return {p.x, p.y, theta};
}

// --- closures and blocked polygons -------------------------------------------

std::vector<std::string> consume_closures(FuzzedDataProvider& in, const FuzzMap& f) {
  std::vector<std::string> ids;
  const int n = in.ConsumeIntegralInRange<int>(0, 4);
  for (int k = 0; k < n; ++k) {
    if (in.ConsumeIntegralInRange<int>(0, 7) != 0 && !f.lane_ids.empty()) {
      ids.push_back(f.lane_ids[in.ConsumeIntegralInRange<std::size_t>(0, f.lane_ids.size() - 1)]);
    } else {  // junk: may be unknown, or by chance a real id ("#3", "L1-S2-N")
      ids.push_back(in.ConsumeRandomLengthString(12));
    }
  }
  return ids;
}

/// How a blocked polygon was made, so the fuzzer knows what validate_blocked
/// must say about it.
enum class RingKind { kValid, kInvalid, kAny };

/// A rectangle or a triangle of positive size (always valid), a ring that is
/// certainly invalid (too few vertices, a coordinate that is not finite), or a few
/// arbitrary vertices.
Ring consume_ring(FuzzedDataProvider& in, const FuzzMap& f, RingKind& kind) {
  Ring ring;
  switch (in.ConsumeIntegralInRange<int>(0, 3)) {
    case 0:
    case 1: {
      kind = RingKind::kValid;
      Point2 c = consume_point(in, f);
      if (!std::isfinite(c.x) || !std::isfinite(c.y) || std::abs(c.x) > 1e6 || std::abs(c.y) > 1e6)
        c = {0, 0};
      const double w = in.ConsumeFloatingPointInRange(0.05, 6.0);
      const double h = in.ConsumeFloatingPointInRange(0.05, 6.0);
      ring = {{c.x - w, c.y - h}, {c.x + w, c.y - h}, {c.x + w, c.y + h}};
      if (in.ConsumeBool()) ring.push_back({c.x - w, c.y + h});
      return ring;
    }
    case 2: {
      kind = RingKind::kInvalid;
      const int n = in.ConsumeIntegralInRange<int>(0, 4);
      for (int k = 0; k < n; ++k) ring.push_back(consume_point(in, f));
      if (n >= 3) ring[in.ConsumeIntegralInRange<std::size_t>(0, ring.size() - 1)].y = kNaN;
      return ring;
    }
    default: {
      kind = RingKind::kAny;
      const int n = in.ConsumeIntegralInRange<int>(3, 6);
      for (int k = 0; k < n; ++k) ring.push_back(consume_point(in, f));
      return ring;
    }
  }
}

bool blocked_valid(const std::vector<Ring>& blocked) {
  try {
    laneplan::validate_blocked(blocked);
    return true;
  } catch (const laneplan::UsageError&) {
    return false;
  } catch (...) {
    fail("validate_blocked threw something other than UsageError");
  }
}

// --- geometry of the checks -------------------------------------------------

double cross(Point2 o, Point2 a, Point2 b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

double point_segment(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

bool segments_cross(Point2 a, Point2 b, Point2 c, Point2 d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

/// Even-odd rule; the boundary counts as either (the checks allow a margin).
bool inside(const Ring& ring, Point2 p) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Point2 a = ring[i], b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

/// Distance from segment ab to the polygon (0 inside or crossing it).
double segment_polygon(Point2 a, Point2 b, const Ring& ring) {
  if (inside(ring, a) || inside(ring, b)) return 0;
  double d = kInf;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Point2 c = ring[j], e = ring[i];
    if (segments_cross(a, b, c, e)) return 0;
    d = std::min({d, point_segment(a, c, e), point_segment(b, c, e), point_segment(c, a, b),
                  point_segment(e, a, b)});
  }
  return d;
}

bool finite(Point2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// --- the checks ---------------------------------------------------------------

/// Stage 1 of docs/planning.md, written again: the status of the first point
/// (start, via-points, goal) that is not finite, off the grid or not on a free
/// cell; kOk when every point passes. `unsure` is set when a point lies so close
/// to robot_radius from a blocked polygon that either answer is right.
PlanStatus expected_check(const Map& map, const PlanRequest& rq, bool& unsure) {
  std::vector<Pose2> points{rq.start};
  points.insert(points.end(), rq.via.begin(), rq.via.end());
  points.push_back(rq.goal);
  const double r = map.options().robot_radius;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const bool start = k == 0, goal = k + 1 == points.size();
    const PlanStatus outside = start  ? PlanStatus::kStartOutsideMap
                               : goal ? PlanStatus::kGoalOutsideMap
                                      : PlanStatus::kViaOutsideMap;
    const PlanStatus obstacle = start  ? PlanStatus::kStartInObstacle
                                : goal ? PlanStatus::kGoalInObstacle
                                       : PlanStatus::kViaInObstacle;
    const Point2 p{points[k].x, points[k].y};
    if (!finite(p) || !map.in_map(p)) return outside;
    if (map.static_cell(p) != laneplan::StaticCell::kFree) return obstacle;
    for (const Ring& ring : rq.blocked) {
      const double d = segment_polygon(p, p, ring);
      if (d < r - 1e-9) return obstacle;
      if (d <= r + 1e-9) unsure = true;
    }
    if (unsure) return PlanStatus::kOk;
  }
  return PlanStatus::kOk;
}

bool same_point(const laneplan::PathPoint& a, const Pose2& p) { return a.x == p.x && a.y == p.y; }

void check_failure(const PlanResult& r, const PlanRequest& rq) {
  if (r.message.empty()) fail("a failure without a message");
  if (!r.path.empty()) fail("a failure with a path");
  if (r.legs.size() > rq.via.size() + 1) fail("a failure with too many legs");
  if (!r.legs.empty() && r.legs.back().status != r.status) fail("the last leg is not the failure");
}

void check_path(const Map& map, const PlanResult& r, const PlanRequest& rq) {
  const laneplan::Path& path = r.path;
  if (path.empty()) fail("ok without a path");
  if (!same_point(path.front(), rq.start)) fail("the path does not start at the start");
  if (!same_point(path.back(), rq.goal)) fail("the path does not end at the goal");
  const double r_robot = map.options().robot_radius;
  double poly = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Point2 p{path[i].x, path[i].y};
    if (!finite(p)) fail("a path point that is not finite");
    if (map.static_cell(p) != laneplan::StaticCell::kFree) fail("a path point on a lethal cell");
    if (path[i].lane != laneplan::kNoLane &&
        (path[i].lane < 0 || static_cast<std::size_t>(path[i].lane) >= map.lane_count()))
      fail("a path point with a lane index out of range");
    if (i == 0) continue;
    const Point2 a{path[i - 1].x, path[i - 1].y};
    poly += std::hypot(p.x - a.x, p.y - a.y);
    if (!map.segment_free(a, p)) fail("a path segment through a lethal cell");
    for (const Ring& ring : rq.blocked)
      if (segment_polygon(a, p, ring) < r_robot - 1e-6)
        fail("a path segment within robot_radius of a blocked polygon");
  }
  if (!std::isfinite(r.length) || r.length < 0) fail("a length that is not finite or negative");
  if (std::abs(poly - r.length) > 1e-6 * std::max(1.0, r.length))
    fail("length is not the polyline's length");
  if (!std::isfinite(r.cost) || r.cost < 0) fail("a cost that is not finite or negative");
}

void check_legs(const PlanResult& r, const PlanRequest& rq) {
  if (r.legs.size() != rq.via.size() + 1) fail("legs != via-points + 1");
  double length = 0, cost = 0;
  for (std::size_t k = 0; k < r.legs.size(); ++k) {
    const laneplan::PlanLeg& leg = r.legs[k];
    if (leg.status != PlanStatus::kOk) fail("an ok plan with a failed leg");
    const std::size_t first = k == 0 ? 0 : r.legs[k - 1].last_point;
    if (leg.first_point != first || leg.last_point < leg.first_point ||
        leg.last_point >= r.path.size())
      fail("leg slices do not join");
    const Pose2& end = k < rq.via.size() ? rq.via[k] : rq.goal;
    if (!same_point(r.path[leg.last_point], end)) fail("a leg does not end at its via-point");
    length += leg.length;
    cost += leg.cost;
  }
  if (r.legs.back().last_point != r.path.size() - 1) fail("the last leg does not end the path");
  if (std::abs(length - r.length) > 1e-6 * std::max(1.0, r.length)) fail("legs' lengths != length");
  if (std::abs(cost - r.cost) > 1e-6 * std::max(1.0, r.cost)) fail("legs' costs != cost");
}

/// Planner construction: UsageError exactly for options out of range.
std::unique_ptr<laneplan::Planner> make_planner(const FuzzMap& f, const PlannerOptions& o) {
  const bool valid = options_in_range(o);
  try {
    auto planner = std::make_unique<laneplan::Planner>(f.map, o);
    if (!valid) fail("options out of range were accepted");
    return planner;
  } catch (const laneplan::UsageError&) {
    if (valid) fail("options in range were refused");
  } catch (...) {
    fail("Planner threw something other than UsageError");
  }
  // Bad options were refused as documented: plan the query with the defaults.
  return std::make_unique<laneplan::Planner>(f.map);
}

/// With LANEPLAN_FUZZ_PLAN_VERBOSE set, one line an input saying what it reached
/// (to pick seed inputs and to read a crash); quiet otherwise, for speed.
bool verbose() {
  static const bool on = std::getenv("LANEPLAN_FUZZ_PLAN_VERBOSE") != nullptr;
  return on;
}

void describe(const PlannerOptions& o) {
  if (!verbose()) return;
  std::fprintf(stderr,
               "fuzz_plan: options mode=%s intersection=%s reverse=%s fallback=%d smooth=%d "
               "spacing=%g tie=%g cut_radius=%g on_lane=%g widen=%d offset=%g heading=%g "
               "pull=%g min_turn_radius=%g turn_weight=%g\n",
               laneplan::to_string(o.mode), laneplan::to_string(o.intersection_mode),
               laneplan::to_string(o.reverse_mapping), o.fallback, o.smooth, o.spacing,
               o.tie_tolerance, o.cut_radius, o.on_lane_tolerance, o.widen_lanes,
               o.smooth_max_offset, o.smooth_max_heading, o.smooth_pull, o.min_turn_radius,
               o.turn_weight);
}

void describe(const Map& map, const PlanRequest& rq, const PlanResult& r, bool small, bool misuse) {
  if (!verbose()) return;
  bool not_finite = false, on_lane = false;
  for (const Pose2& p : {rq.start, rq.goal}) {
    not_finite = not_finite || !std::isfinite(p.x) || !std::isfinite(p.y);
    on_lane = on_lane || (finite({p.x, p.y}) && map.distance_to_network({p.x, p.y}) < 1e-9);
  }
  std::fprintf(stderr,
               "fuzz_plan: map=%s start=(%.17g, %.17g) goal=(%.17g, %.17g) status=%s case=%s "
               "via=%zu closed=%zu blocked=%zu%s%s\n",
               small ? "small" : "demo", rq.start.x, rq.start.y, rq.goal.x, rq.goal.y,
               misuse ? "usage_error" : laneplan::to_string(r.status),
               laneplan::to_string(r.plan_case), rq.via.size(), rq.closed_lanes.size(),
               rq.blocked.size(), not_finite ? " not_finite" : "", on_lane ? " on_lane" : "");
}

}  // namespace

/// libFuzzer calls this once before the first input (the replay main does not:
/// there the maps are built by the first input).
extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  fuzz_map(true);
  fuzz_map(false);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const bool small = in.ConsumeBool();
  const FuzzMap& f = fuzz_map(small);
  PlannerOptions options = consume_options(in);
  // Brute force (documented: for tests) runs a full search for every start/goal
  // pair; on the demo garage with a wide cut_radius that is minutes by design.
  if (!small && options.mode == laneplan::SearchMode::kBruteForce)
    options.mode = laneplan::SearchMode::kBranchAndBound;
  // A millimetre spacing (the least in range) gives 10^5 points a leg on the demo
  // garage: seconds under ASan, past -timeout with smoothing. The small garage
  // keeps [0.001, 0.01).
  if (!small && options.spacing >= 0.001 && options.spacing < 0.01) options.spacing = 0.01;
  // A drivable line samples its curves at 0.2 R or the spacing, whichever is
  // less: above a few metres of radius the curves span the garage, seconds an input.
  if (options.min_turn_radius > 2 && options.min_turn_radius <= 100) options.min_turn_radius = 2;
  const std::unique_ptr<laneplan::Planner> planner = make_planner(f, options);
  describe(planner->options());

  PlanRequest rq;
  rq.start = consume_pose(in, f);
  rq.goal = consume_pose(in, f);
  rq.start_heading = in.ConsumeBool();
  rq.goal_heading = in.ConsumeBool();
  const int vias = in.ConsumeIntegralInRange<int>(0, 4);
  for (int k = 0; k < vias; ++k) rq.via.push_back(consume_pose(in, f));
  rq.closed_lanes = consume_closures(in, f);
  const int polygons = in.ConsumeIntegralInRange<int>(0, 2);
  for (int k = 0; k < polygons; ++k) {
    RingKind kind = RingKind::kAny;
    rq.blocked.push_back(consume_ring(in, f, kind));
    const bool valid = blocked_valid({rq.blocked.back()});
    if ((kind == RingKind::kValid && !valid) || (kind == RingKind::kInvalid && valid))
      fail("validate_blocked disagrees with how the polygon was made");
  }
  bool misuse = !blocked_valid(rq.blocked);
  for (const std::string& id : rq.closed_lanes) misuse = misuse || f.map->lanes_of(id).empty();
  misuse = misuse || (rq.start_heading && !std::isfinite(rq.start.theta)) ||
           (rq.goal_heading && !std::isfinite(rq.goal.theta));

  PlanResult r;
  try {
    r = planner->plan(rq);
  } catch (const laneplan::UsageError&) {
    if (!misuse) fail("plan threw UsageError for a valid request");
    describe(*f.map, rq, r, small, true);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_plan: %s\n", e.what());
    fail("plan threw something other than UsageError");
  } catch (...) {
    fail("plan threw something other than UsageError");
  }
  if (misuse) fail("plan accepted an unknown lane id, an invalid polygon or a heading not finite");
  describe(*f.map, rq, r, small, false);

  bool unsure = false;
  const PlanStatus checked = expected_check(*f.map, rq, unsure);
  if (!unsure && checked != PlanStatus::kOk && r.status != checked)
    fail("the status is not the first failing point's");
  if (!unsure && checked == PlanStatus::kOk &&
      (r.status == PlanStatus::kStartOutsideMap || r.status == PlanStatus::kGoalOutsideMap ||
       r.status == PlanStatus::kViaOutsideMap || r.status == PlanStatus::kStartInObstacle ||
       r.status == PlanStatus::kGoalInObstacle || r.status == PlanStatus::kViaInObstacle))
    fail("a point that passes the checks was refused by them");
  if (!r.ok()) {
    check_failure(r, rq);
    return 0;
  }
  check_path(*f.map, r, rq);
  check_legs(r, rq);
  return 0;
}
