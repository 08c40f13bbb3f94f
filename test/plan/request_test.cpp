// Route requests (Planner::plan(const PlanRequest&)): via-points, per-query
// closures and blocked areas, and the checks of their input. The random
// versions with an independent oracle are in proptest/.
#include <algorithm>
#include <cmath>
#include <thread>

#include <gtest/gtest.h>

#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/sampling.hpp"
#include "laneplan/error.hpp"
#include "laneplan/planner.hpp"

namespace laneplan {
namespace {

std::shared_ptr<const Map> generated_garage() {
  static const std::shared_ptr<const Map> map = Map::build(generate_garage(GarageSpec{}));
  return map;
}

std::vector<Pose2> free_poses(const Map& map, std::size_t n, std::uint64_t seed,
                              SampleOptions options = {}) {
  std::vector<Pose2> out;
  for (const Point2& p : sample_free_points(map, n, seed, options)) out.push_back({p.x, p.y, 0});
  return out;
}

/// The feature id of lane i, as requests name it.
std::string feature_of(const Map& map, LaneIndex i) {
  const LaneData& f = map.data().lanes[map.lane(i).source];
  return f.id.empty() ? "#" + std::to_string(f.feature_index) : f.id;
}

/// Distance of segment ab from the rectangle [x0, x1] x [y0, y1] (0 inside),
/// by sampling the segment finely: written here, not the planner's test.
double rect_dist(Point2 a, Point2 b, double x0, double y0, double x1, double y1) {
  double best = 1e300;
  const int n = 64;
  for (int k = 0; k <= n; ++k) {
    const Point2 p{a.x + (b.x - a.x) * k / n, a.y + (b.y - a.y) * k / n};
    const double dx = std::max({x0 - p.x, 0.0, p.x - x1}), dy = std::max({y0 - p.y, 0.0, p.y - y1});
    best = std::min(best, std::hypot(dx, dy));
  }
  return best;
}

Ring rect_ring(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

TEST(PlanRequest, ViaPointsPlanEachLegAsAPlanOfItsOwn) {
  const auto map = generated_garage();
  const Planner planner(map);
  const std::vector<Pose2> pts = free_poses(*map, 40, 11);
  for (std::size_t q = 0; q + 3 < pts.size(); q += 4) {
    PlanRequest req;
    req.start = pts[q];
    req.via = {pts[q + 1], pts[q + 2]};
    req.goal = pts[q + 3];
    const PlanResult r = planner.plan(req);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_EQ(r.legs.size(), 3u);
    double cost = 0, length = 0;
    const Pose2 ends[] = {pts[q], pts[q + 1], pts[q + 2], pts[q + 3]};
    for (std::size_t k = 0; k < 3; ++k) {
      const PlanResult alone = planner.plan(ends[k], ends[k + 1]);
      const PlanLeg& leg = r.legs[k];
      ASSERT_TRUE(alone.ok());
      EXPECT_EQ(leg.status, PlanStatus::kOk);
      EXPECT_EQ(leg.plan_case, alone.plan_case);
      EXPECT_DOUBLE_EQ(leg.cost, alone.cost);
      EXPECT_DOUBLE_EQ(leg.length, alone.length);
      EXPECT_EQ(leg.lanes, alone.lanes);
      // The leg's points are the plan's own, the joint shared.
      ASSERT_EQ(leg.last_point - leg.first_point + 1, alone.path.size());
      for (std::size_t i = 0; i < alone.path.size(); ++i) {
        EXPECT_EQ(r.path[leg.first_point + i].x, alone.path[i].x);
        EXPECT_EQ(r.path[leg.first_point + i].y, alone.path[i].y);
      }
      EXPECT_EQ(r.path[leg.first_point].x, ends[k].x);
      EXPECT_EQ(r.path[leg.last_point].y, ends[k + 1].y);
      cost += alone.cost;
      length += alone.length;
    }
    EXPECT_DOUBLE_EQ(r.cost, cost);
    EXPECT_DOUBLE_EQ(r.length, length);
    EXPECT_EQ(r.legs.back().last_point, r.path.size() - 1);
  }
}

TEST(PlanRequest, BadViaPointsAreStatusesNamingThem) {
  const auto map = generated_garage();
  const Planner planner(map);
  const std::vector<Pose2> pts = free_poses(*map, 3, 5);
  PlanRequest req;
  req.start = pts[0];
  req.goal = pts[1];
  req.via = {pts[2], {-500, -500, 0}};
  PlanResult r = planner.plan(req);
  EXPECT_EQ(r.status, PlanStatus::kViaOutsideMap);
  EXPECT_NE(r.message.find("via 1"), std::string::npos) << r.message;
  EXPECT_TRUE(r.path.empty());
  req.via = {{std::nan(""), 3, 0}};
  EXPECT_EQ(planner.plan(req).status, PlanStatus::kViaOutsideMap);
  // A pillar of the demo garage (an obstacle cell).
  const GridView g = map->static_layer();
  Point2 wall{};
  bool found = false;
  for (int r0 = 0; r0 < g.frame().height && !found; ++r0)
    for (int c = 0; c < g.frame().width && !found; ++c)
      if (g.at(c, r0) == StaticCell::kObstacle && map->locate(g.frame().origin) == std::nullopt) {
        wall = {g.frame().origin.x + (c + 0.5) * g.frame().resolution,
                g.frame().origin.y + (r0 + 0.5) * g.frame().resolution};
        found = map->static_cell(wall) == StaticCell::kObstacle;
      }
  ASSERT_TRUE(found);
  req.via = {pts[2], {wall.x, wall.y, 0}};
  r = planner.plan(req);
  EXPECT_EQ(r.status, PlanStatus::kViaInObstacle);
  EXPECT_NE(r.message.find("via 1"), std::string::npos) << r.message;
}

TEST(PlanRequest, ClosuresEqualAMapWithThoseLanesClosed) {
  const auto open = generated_garage();
#ifdef LANEPLAN_SANITIZED
  const std::size_t n = 32;  // a map build a query: a quarter under the sanitizers
#else
  const std::size_t n = 120;
#endif
  const std::vector<Pose2> pts = free_poses(*open, n, 21);
  const Planner planner(open);
  int changed = 0;
  for (std::size_t q = 0; q + 1 < pts.size(); q += 2) {
    const PlanResult base = planner.plan(pts[q], pts[q + 1]);
    ASSERT_TRUE(base.ok());
    if (base.lanes.size() < 3) continue;
    // Close the feature of a lane in the middle of the open route.
    const std::string id = feature_of(*open, base.lanes[base.lanes.size() / 2]);
    MapData data = open->data();
    for (LaneData& l : data.lanes)
      if (l.id == id) l.closed = true;
    const auto closed_map = Map::build(std::move(data));
    PlanRequest req;
    req.start = pts[q];
    req.goal = pts[q + 1];
    req.closed_lanes = {id};
    const PlanResult r = planner.plan(req);
    const PlanResult expect = Planner(closed_map).plan(pts[q], pts[q + 1]);
    ASSERT_EQ(r.status, expect.status) << id;
    EXPECT_EQ(r.plan_case, expect.plan_case);
    EXPECT_NEAR(r.cost, expect.cost, 1e-9 * std::max(1.0, r.cost)) << id;
    // Equal-cost routes may differ (the grid garage has many); the cost may not.
    for (LaneIndex i : r.lanes) EXPECT_NE(feature_of(*open, i), id);
    changed += r.cost > base.cost + 1e-9;
  }
  EXPECT_GT(changed, static_cast<int>(10 * n / 120));  // the closures do reroute
  // The map is not changed: the open query is as before.
  EXPECT_DOUBLE_EQ(planner.plan(pts[0], pts[1]).cost,
                   Planner(generated_garage()).plan(pts[0], pts[1]).cost);
}

TEST(PlanRequest, UnknownLaneIdIsAUsageErrorNamingIt) {
  const Planner planner(generated_garage());
  PlanRequest req;
  req.start = {8.3, 20, 0};
  req.goal = {66.7, 105, 0};
  req.closed_lanes = {"L1-S1-N", "no-such-lane"};
  try {
    planner.plan(req);
    FAIL() << "no UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-lane"), std::string::npos) << e.what();
  }
}

TEST(PlanRequest, BlockedPolygonsAreCheckedAndNamed) {
  auto refuses = [](const std::vector<Ring>& blocked, const std::string& words) {
    try {
      validate_blocked(blocked);
    } catch (const UsageError& e) {
      return std::string(e.what()).find(words) != std::string::npos;
    }
    return false;
  };
  const Ring ok = rect_ring(0, 0, 1, 1);
  EXPECT_NO_THROW(validate_blocked({ok, {{0, 0}, {2, 0}, {1, 1}}}));
  EXPECT_TRUE(refuses({ok, {{0, 0}, {1, 1}}}, "blocked polygon 1 needs at least 3 vertices"));
  EXPECT_TRUE(refuses({{{0, 0}, {1, std::nan("")}, {1, 1}}}, "vertex 1 is not a finite point"));
  EXPECT_TRUE(refuses({{{0, 0}, {2, 2}, {2, 0}, {0, 1}}}, "cross"));    // a bow tie
  EXPECT_TRUE(refuses({{{0, 0}, {1, 0}, {1, 0}, {0, 1}}}, "repeats"));  // a repeated vertex
  EXPECT_TRUE(refuses({{{0, 0}, {1, 1}, {2, 2}}}, "zero area"));        // collinear
  EXPECT_TRUE(refuses({{{0, 0}, {2, 0}, {1, 0}, {1, 1}}}, "overlap"));  // folds back on itself
  const Planner planner(generated_garage());
  PlanRequest req;
  req.start = {8.3, 20, 0};
  req.goal = {66.7, 105, 0};
  req.blocked = {{{0, 0}, {1, 1}}};
  EXPECT_THROW(planner.plan(req), UsageError);
}

/// Every path segment stays farther than robot_radius from the rectangle.
void expect_clear(const Map& map, const PlanResult& r, double x0, double y0, double x1, double y1) {
  const double radius = map.options().robot_radius;
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    const Point2 a{r.path[i - 1].x, r.path[i - 1].y}, b{r.path[i].x, r.path[i].y};
    ASSERT_GT(rect_dist(a, b, x0, y0, x1, y1), radius - 1e-9) << "segment " << i - 1;
  }
  for (LaneIndex i : r.lanes) {
    const Lane& l = map.lane(i);
    EXPECT_GT(rect_dist(l.start, l.end, x0, y0, x1, y1), radius - 1e-9) << l.name;
  }
}

TEST(PlanRequest, ABlockAcrossTheRouteIsAvoided) {
  const auto map = generated_garage();
  const Planner planner(map);
  const std::vector<Pose2> pts = free_poses(*map, 80, 31);
  int rerouted = 0;
  for (std::size_t q = 0; q + 1 < pts.size(); q += 2) {
    const PlanResult base = planner.plan(pts[q], pts[q + 1]);
    ASSERT_TRUE(base.ok());
    if (base.path.size() < 100) continue;
    // A 0.6 m square on the middle of the open path (a box someone left there).
    const PathPoint& m = base.path[base.path.size() / 2];
    const double x0 = m.x - 0.3, y0 = m.y - 0.3, x1 = m.x + 0.3, y1 = m.y + 0.3;
    PlanRequest req;
    req.start = pts[q];
    req.goal = pts[q + 1];
    req.blocked = {rect_ring(x0, y0, x1, y1)};
    const PlanResult r = planner.plan(req);
    if (rect_dist({pts[q].x, pts[q].y}, {pts[q].x, pts[q].y}, x0, y0, x1, y1) <=
            map->options().robot_radius ||
        rect_dist({pts[q + 1].x, pts[q + 1].y}, {pts[q + 1].x, pts[q + 1].y}, x0, y0, x1, y1) <=
            map->options().robot_radius) {
      EXPECT_TRUE(r.status == PlanStatus::kStartInObstacle ||
                  r.status == PlanStatus::kGoalInObstacle);
      continue;
    }
    if (!r.ok()) continue;  // no way round on the network or the grid
    expect_clear(*map, r, x0, y0, x1, y1);
    EXPECT_GE(r.cost, base.cost - 1e-9);
    ++rerouted;
  }
  EXPECT_GT(rerouted, 10);
}

TEST(PlanRequest, ABlockInAnIntersectionReroutesItsGridPaths) {
  const auto map = generated_garage();
  SampleOptions inside;
  inside.passages = inside.parkings = false;
  inside.intersections = true;
  const std::vector<Pose2> starts = free_poses(*map, 30, 41, inside);
  const std::vector<Pose2> goals = free_poses(*map, 30, 42);
  const Planner planner(map);
  int changed = 0, same = 0;
  for (std::size_t q = 0; q < starts.size(); ++q) {
    const PlanResult base = planner.plan(starts[q], goals[q]);
    ASSERT_TRUE(base.ok());
    ASSERT_GE(base.start_cut.size(), 2u);
    // Block the first grid step out of the start: 0.3 m ahead of it.
    const Point2 s{starts[q].x, starts[q].y};
    const Point2 n = base.start_cut[1];
    const double d = std::hypot(n.x - s.x, n.y - s.y);
    if (d < 1.2) continue;
    const Point2 c{s.x + (n.x - s.x) * 0.9 / d, s.y + (n.y - s.y) * 0.9 / d};
    const double x0 = c.x - 0.15, y0 = c.y - 0.15, x1 = c.x + 0.15, y1 = c.y + 0.15;
    PlanRequest req;
    req.start = starts[q];
    req.goal = goals[q];
    req.blocked = {rect_ring(x0, y0, x1, y1)};
    const PlanResult r = planner.plan(req);
    if (!r.ok()) continue;
    expect_clear(*map, r, x0, y0, x1, y1);
    EXPECT_GE(r.cost, base.cost - 1e-9);
    changed += r.cost > base.cost + 1e-9;
    // A block at a corner of the same intersection's grid, far from the path,
    // changes nothing: the field from the start's cell gives the numbers of
    // the crossing fields.
    const auto area = map->locate(s);
    ASSERT_TRUE(area && area->kind == AreaKind::kIntersection);
    const PotentialMap* pm = nullptr;
    for (const PotentialMap& p : map->potential_maps())
      if (p.area() == area->index) pm = &p;
    ASSERT_NE(pm, nullptr);
    const Point2 corner{pm->frame().origin.x + 0.05, pm->frame().origin.y + 0.05};
    bool far_from_path = true;
    for (const PathPoint& p : base.path)
      far_from_path = far_from_path && std::hypot(p.x - corner.x, p.y - corner.y) > 1.5;
    if (!far_from_path) continue;
    PlanRequest far = req;
    far.blocked = {rect_ring(corner.x, corner.y, corner.x + 0.05, corner.y + 0.05)};
    const PlanResult rf = planner.plan(far);
    ASSERT_TRUE(rf.ok());
    EXPECT_NEAR(rf.cost, base.cost, 1e-9 * base.cost);
    ++same;
  }
  EXPECT_GT(changed, 5);
  EXPECT_GT(same, 5);
}

// fuzz/regressions/plan/blocked_vertex_far_outside_the_grid: a valid polygon may
// reach far past the map (|x|, |y| <= 1e9 m). Marking its cells on an
// intersection's grid cast the cell index of such a vertex (2e10 cells of 0.05 m)
// to int: undefined behaviour, caught by UBSan. The index is clamped to the grid
// first now. A thin triangle from a corner of the start's intersection grid to
// (-1e9, -1e9) cuts across the map; every path keeps robot_radius from it.
TEST(PlanRequest, ABlockReachingFarPastTheGridIsMarkedOnIt) {
  const auto map = generated_garage();
  SampleOptions inside;
  inside.passages = inside.parkings = false;
  inside.intersections = true;
  const std::vector<Pose2> starts = free_poses(*map, 20, 43, inside);
  const std::vector<Pose2> goals = free_poses(*map, 20, 44);
  const Planner planner(map);
  const double r_robot = map->options().robot_radius;
  auto point_segment = [](Point2 p, Point2 a, Point2 b) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double t =
        std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
  };
  int planned = 0;
  for (std::size_t q = 0; q < starts.size(); ++q) {
    const auto area = map->locate({starts[q].x, starts[q].y});
    ASSERT_TRUE(area && area->kind == AreaKind::kIntersection);
    const PotentialMap* pm = nullptr;
    for (const PotentialMap& p : map->potential_maps())
      if (p.area() == area->index) pm = &p;
    ASSERT_NE(pm, nullptr);
    const Point2 a{pm->frame().origin.x + 0.05, pm->frame().origin.y + 0.05}, b{a.x + 0.05, a.y},
        c{-1e9, -1e9};
    PlanRequest req;
    req.start = starts[q];
    req.goal = goals[q];
    req.blocked = {{a, b, c}};
    const PlanResult r = planner.plan(req);
    if (!r.ok()) continue;
    ++planned;
    for (const PathPoint& p : r.path) {
      const double d = std::min({point_segment({p.x, p.y}, a, b), point_segment({p.x, p.y}, b, c),
                                 point_segment({p.x, p.y}, c, a)});
      ASSERT_GT(d, r_robot - 1e-9) << "query " << q << " at (" << p.x << ", " << p.y << ")";
    }
  }
  EXPECT_GT(planned, 5);
}

TEST(PlanRequest, StartInsideABlockIsAStatus) {
  const Planner planner(generated_garage());
  PlanRequest req;
  req.start = {8.3, 20, 0};
  req.goal = {66.7, 105, 0};
  req.blocked = {rect_ring(66, 104, 67, 106), rect_ring(8, 19, 9, 21)};
  const PlanResult r = planner.plan(req);
  EXPECT_EQ(r.status, PlanStatus::kStartInObstacle);
  EXPECT_NE(r.message.find("blocked polygon 1"), std::string::npos) << r.message;
}

TEST(PlanRequest, ConcurrentRequestsDoNotSeeEachOthersLimits) {
  const auto map = generated_garage();
  const Planner planner(map);
  const std::vector<Pose2> pts = free_poses(*map, 60, 51);
  std::vector<PlanRequest> requests;
  for (std::size_t q = 0; q + 1 < pts.size(); q += 2) {
    PlanRequest req;
    req.start = pts[q];
    req.goal = pts[q + 1];
    if (q % 4 == 0) req.closed_lanes = {feature_of(*map, static_cast<LaneIndex>(q))};
    if (q % 6 == 0)
      req.blocked = {rect_ring(pts[q].x + 2, pts[q].y - 1, pts[q].x + 3, pts[q].y + 1)};
    requests.push_back(req);
  }
  std::vector<double> serial;
  for (const PlanRequest& r : requests) serial.push_back(planner.plan(r).cost);
  std::vector<double> a(requests.size()), b(requests.size());
  std::thread ta([&] {
    for (std::size_t i = 0; i < requests.size(); ++i) a[i] = planner.plan(requests[i]).cost;
  });
  std::thread tb([&] {
    for (std::size_t i = requests.size(); i-- > 0;) b[i] = planner.plan(requests[i]).cost;
  });
  ta.join();
  tb.join();
  EXPECT_EQ(a, serial);
  EXPECT_EQ(b, serial);
}

}  // namespace
}  // namespace laneplan
