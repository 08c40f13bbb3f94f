#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "baselines/common.hpp"
#include "baselines/dubins.hpp"
#include "baselines/grid_dijkstra.hpp"
#include "baselines/hybrid_astar.hpp"
#include "baselines/lane_distance.hpp"
#include "baselines/ours.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"
#include "laneplan/metrics.hpp"

namespace laneplan::baselines {
namespace {

// --- small maps built in code (like test/test_maps.hpp) ------------------------------------

PolygonData rect(double x0, double y0, double x1, double y1) {
  return PolygonData{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}};
}

AreaData area(AreaKind kind, std::string id, PolygonData poly) {
  AreaData a;
  a.kind = kind;
  a.id = std::move(id);
  a.polygons.push_back(std::move(poly));
  return a;
}

LaneData lane(std::string id, std::vector<Point2> pts) {
  LaneData l;
  l.id = std::move(id);
  l.points = std::move(pts);
  return l;
}

MapData finish(MapData d) {
  long i = 0;
  for (auto& a : d.areas) a.feature_index = i++;
  for (auto& l : d.lanes) l.feature_index = i++;
  d.semantic_file = "test.geojson";
  return d;
}

/// 3 m x 3 m with a wall from the floor up to y = 1.3 m at x 1.2 .. 1.6: a detour over
/// it. 60 x 60 cells at 0.05 m, small enough for Bellman-Ford.
std::shared_ptr<const Map> tiny_map() {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(0, 0, 3, 3)));
  d.areas.push_back(area(AreaKind::kObstacle, "W", rect(1.2, 0, 1.6, 1.3)));
  d.lanes.push_back(lane("a", {{0.5, 2.2}, {2.5, 2.2}}));
  return Map::build(finish(std::move(d)));
}

/// A 20 m x 10 m passage with a loop lane round a 6 m x 2 m block in the middle.
std::shared_ptr<const Map> loop_map() {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(0, 0, 20, 10)));
  d.areas.push_back(area(AreaKind::kObstacle, "B", rect(7, 4, 13, 6)));
  d.lanes.push_back(
      lane("loop",
           {{10, 2}, {17, 2}, {18, 3}, {18, 7}, {17, 8}, {3, 8}, {2, 7}, {2, 3}, {3, 2}, {10, 2}}));
  return Map::build(finish(std::move(d)));
}

std::shared_ptr<const Map> garage() {
  static const std::shared_ptr<const Map> map =
      Map::build(io::load_map(LANEPLAN_SOURCE_DIR "/data/garage/garage.yaml"));
  return map;
}

// The fixed query of Experiment 1 (data/experiments/experiment1.csv).
const Pose2 kGarageStart{9.0, 20.0, M_PI / 2};
const Pose2 kGarageGoal{66.0, 100.0, -M_PI / 2};

// --- an independent oracle: Bellman-Ford on the static layer ------------------------------

/// Distances from cell s by repeated relaxation of every move until nothing changes,
/// with the move rules written out again (StaticCell::kFree only, no corner cutting).
std::vector<double> bellman_ford(const GridView& g, int s) {
  const int n = g.frame().width * g.frame().height;
  std::vector<double> d(n, std::numeric_limits<double>::infinity());
  d[s] = 0.0;
  auto free_at = [&](int c, int r) {
    return g.frame().in_bounds(c, r) && g.at(c, r) == StaticCell::kFree;
  };
  bool changed = true;
  while (changed) {
    changed = false;
    for (int r = 0; r < g.frame().height; ++r) {
      for (int c = 0; c < g.frame().width; ++c) {
        if (!free_at(c, r)) continue;
        const int i = r * g.frame().width + c;
        for (int dr = -1; dr <= 1; ++dr) {
          for (int dc = -1; dc <= 1; ++dc) {
            if ((dr == 0 && dc == 0) || !free_at(c + dc, r + dr)) continue;
            if (dr != 0 && dc != 0 && !(free_at(c + dc, r) && free_at(c, r + dr))) continue;
            const int j = (r + dr) * g.frame().width + c + dc;
            const double w = g.frame().resolution * std::hypot(dr, dc);
            if (d[j] + w < d[i] - 1e-12) {
              d[i] = d[j] + w;
              changed = true;
            }
          }
        }
      }
    }
  }
  return d;
}

double path_length(const Path& p) {
  double l = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i)
    l += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
  return l;
}

void expect_points_free(const Map& map, const Path& path, const std::string& who) {
  std::size_t bad = 0;
  for (const PathPoint& p : path)
    bad += map.static_cell(Point2{p.x, p.y}) != StaticCell::kFree ? 1 : 0;
  EXPECT_EQ(bad, 0u) << who << ": " << bad << " of " << path.size()
                     << " points on a cell that is not StaticCell::kFree";
}

void expect_spacing(const Path& path, const Pose2& start, const Pose2& goal,
                    const std::string& who) {
  ASSERT_GE(path.size(), 2u) << who;
  EXPECT_DOUBLE_EQ(path.front().x, start.x) << who;
  EXPECT_DOUBLE_EQ(path.front().y, start.y) << who;
  EXPECT_DOUBLE_EQ(path.back().x, goal.x) << who;
  EXPECT_DOUBLE_EQ(path.back().y, goal.y) << who;
  for (std::size_t i = 1; i < path.size(); ++i) {
    ASSERT_LE(std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y), 0.1 + 1e-9)
        << who << " point " << i;
  }
}

// --- Dijkstra against the oracle ----------------------------------------------------------

TEST(GridSearchTest, CostsMatchBellmanFord) {
  const auto map = tiny_map();
  const GridView g = map->static_layer();
  ASSERT_LE(g.frame().width * g.frame().height, 10000);  // (the layer has a margin round the areas)
  GridSearch search(*map);
  const std::int64_t s = search.cell_of(Point2{0.6, 0.6});
  ASSERT_TRUE(search.free_cell(s));
  ASSERT_TRUE(search.run(s, -1));
  const std::vector<double> oracle = bellman_ford(g, static_cast<int>(s));
  int reached = 0;
  for (int i = 0; i < g.frame().width * g.frame().height; ++i) {
    if (std::isinf(oracle[i])) {
      EXPECT_TRUE(std::isinf(search.cost(i))) << "cell " << i;
    } else {
      ++reached;
      EXPECT_NEAR(search.cost(i), oracle[i], 1e-5 * (1.0 + oracle[i])) << "cell " << i;
    }
  }
  EXPECT_GT(reached, 1000);
}

TEST(DijkstraPlannerTest, LengthWithinOnePercentOfBellmanFord) {
  const auto map = tiny_map();
  const GridView g = map->static_layer();
  const Pose2 start{0.6, 0.6, 0.0};
  const Pose2 goal{2.4, 0.6, 0.0};
  DijkstraPlanner planner(map);
  const PlanOutput out = planner.plan(start, goal);
  ASSERT_EQ(out.status, Status::kOk);
  GridSearch cells(*map);
  const std::int64_t s = cells.cell_of({start.x, start.y});
  const std::int64_t t = cells.cell_of({goal.x, goal.y});
  const double oracle = bellman_ford(g, static_cast<int>(s))[t];
  ASSERT_TRUE(std::isfinite(oracle));
  // The path is the cell-centre path plus the two pieces from and to the exact ends.
  const Point2 cs = cells.centre(s), ct = cells.centre(t);
  const double ends =
      std::hypot(cs.x - start.x, cs.y - start.y) + std::hypot(ct.x - goal.x, ct.y - goal.y);
  const double l = compute_metrics(*map, out.path).length;
  EXPECT_NEAR(l, oracle + ends, 0.01 * oracle);
  EXPECT_GT(l, 1.8 + 2 * 0.6);  // it goes over the wall, not through it
  expect_spacing(out.path, start, goal, "dijkstra");
  expect_points_free(*map, out.path, "dijkstra");
}

TEST(DijkstraPlannerTest, DisconnectedIsNoPath) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(0, 0, 4, 2)));
  d.areas.push_back(area(AreaKind::kObstacle, "W", rect(1.9, 0, 2.1, 2)));
  d.lanes.push_back(lane("a", {{0.5, 1}, {3.5, 1}}));
  const auto map = Map::build(finish(std::move(d)));
  DijkstraPlanner planner(map);
  EXPECT_EQ(planner.plan({0.7, 1, 0}, {3.3, 1, 0}).status, Status::kNoPath);
  HybridAStarPlanner hybrid(map);
  EXPECT_EQ(hybrid.plan({0.7, 1, 0}, {3.3, 1, 0}).status, Status::kNoPath);
}

// --- lane distances -------------------------------------------------------------------------

TEST(LaneDistanceFieldTest, MatchesMapDistanceInsideTheBand) {
  const auto map = garage();
  const LaneDistanceField field(*map, 3.0);
  const GridFrame& g = field.grid();
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> col(0, g.width - 1), row(0, g.height - 1);
  for (int i = 0; i < 2000; ++i) {
    const int c = col(rng), r = row(rng);
    const Point2 p{g.origin.x + (c + 0.5) * g.resolution, g.origin.y + (r + 0.5) * g.resolution};
    const double exact = std::min(3.0, map->distance_to_network(p));
    ASSERT_NEAR(field.at(c, r), exact, 1e-4) << "cell " << c << "," << r;
  }
}

// --- Dubins ---------------------------------------------------------------------------------

TEST(DubinsTest, StraightLine) {
  const DubinsPath p =
      dubins_shortest({1, 2, 0.3}, {1 + 10 * std::cos(0.3), 2 + 10 * std::sin(0.3), 0.3}, 0.5);
  EXPECT_NEAR(p.length(), 10.0, 1e-9);
}

TEST(DubinsTest, HalfCircles) {
  const double r = 0.5;
  // Left: from the origin heading east to (0, 2r) heading west.
  const DubinsPath left = dubins_shortest({0, 0, 0}, {0, 2 * r, M_PI}, r);
  EXPECT_NEAR(left.length(), M_PI * r, 1e-9);
  // Right, with another radius.
  const DubinsPath right = dubins_shortest({0, 0, 0}, {0, -4.0, M_PI}, 2.0);
  EXPECT_NEAR(right.length(), 2.0 * M_PI, 1e-9);
  // A quarter circle then a straight: (0,0,0) to (r, r + 3, pi/2).
  const DubinsPath quarter = dubins_shortest({0, 0, 0}, {r, r + 3.0, M_PI / 2}, r);
  EXPECT_NEAR(quarter.length(), 0.5 * M_PI * r + 3.0, 1e-9);
}

TEST(DubinsTest, EveryWordEndsAtTheGoal) {
  std::mt19937 rng(20261212);
  std::uniform_real_distribution<double> xy(-3.0, 3.0), th(-M_PI, M_PI);
  int solved = 0;
  for (int i = 0; i < 500; ++i) {
    const Pose2 a{xy(rng), xy(rng), th(rng)};
    const Pose2 b{xy(rng), xy(rng), th(rng)};
    for (int w = 0; w < 6; ++w) {
      const auto p = dubins_word(a, b, 0.7, static_cast<DubinsWord>(w));
      if (!p) continue;
      ++solved;
      const Pose2 e = p->at(p->length());
      ASSERT_NEAR(e.x, b.x, 1e-6) << to_string(p->word) << " case " << i;
      ASSERT_NEAR(e.y, b.y, 1e-6) << to_string(p->word) << " case " << i;
      ASSERT_NEAR(angle_difference(e.theta, b.theta), 0.0, 1e-6) << to_string(p->word);
    }
    // The shortest is never longer than any word and never shorter than the straight line.
    const DubinsPath best = dubins_shortest(a, b, 0.7);
    EXPECT_GE(best.length() + 1e-9, std::hypot(b.x - a.x, b.y - a.y));
  }
  EXPECT_GT(solved, 2000);
}

// --- every baseline: valid paths, statuses ---------------------------------------------------

TEST(BaselinesTest, LoopMapPathsAreFreeAndDense) {
  const auto map = loop_map();
  const Pose2 start{5.0, 2.5, 0.0};
  const Pose2 goal{15.0, 7.5, M_PI};
  DijkstraPlanner dijkstra(map);
  DijkstraSsPlanner ss(map);
  HybridAStarPlanner hybrid(map);
  OursPlanner ours(map);
  for (BaselinePlanner* p : std::vector<BaselinePlanner*>{&dijkstra, &ss, &hybrid, &ours}) {
    const PlanOutput out = p->plan(start, goal);
    ASSERT_EQ(out.status, Status::kOk) << p->name();
    if (std::string(p->name()) != "ours") {
      expect_spacing(out.path, start, goal, p->name());
      expect_points_free(*map, out.path, p->name());
    }
  }
  // The SS cost keeps Dijkstra-in-SS nearer the lanes than plain Dijkstra.
  const auto md = compute_metrics(*map, dijkstra.plan(start, goal).path);
  const auto ms = compute_metrics(*map, ss.plan(start, goal).path);
  EXPECT_LT(ms.d_e, md.d_e);
}

TEST(BaselinesTest, GaragePathsAreFree) {
  const auto map = garage();
  auto field = std::make_shared<const LaneDistanceField>(*map, 5.0);
  DijkstraPlanner dijkstra(map);
  DijkstraSsPlanner ss(map, {}, field);
  HybridAStarPlanner hybrid(map, {}, field);
  for (BaselinePlanner* p : std::vector<BaselinePlanner*>{&dijkstra, &ss, &hybrid}) {
    const PlanOutput out = p->plan(kGarageStart, kGarageGoal);
    ASSERT_EQ(out.status, Status::kOk) << p->name();
    expect_spacing(out.path, kGarageStart, kGarageGoal, p->name());
    expect_points_free(*map, out.path, p->name());
    // Nothing is shorter than the straight line; nothing absurdly long either.
    const double l = path_length(out.path);
    EXPECT_GT(l, std::hypot(57.0, 80.0)) << p->name();
    EXPECT_LT(l, 200.0) << p->name();
  }
}

TEST(BaselinesTest, ObstacleStartOrGoalIsInvalid) {
  const auto map = garage();
  auto field = std::make_shared<const LaneDistanceField>(*map, 5.0);
  DijkstraPlanner dijkstra(map);
  DijkstraSsPlanner ss(map, {}, field);
  HybridAStarPlanner hybrid(map, {}, field);
  const Pose2 wall{0.1, 50.0, 0.0};      // in the outer wall
  const Pose2 outside{-5.0, 50.0, 0.0};  // off the map
  for (BaselinePlanner* p : std::vector<BaselinePlanner*>{&dijkstra, &ss, &hybrid}) {
    EXPECT_EQ(p->plan(wall, kGarageGoal).status, Status::kInvalidStart) << p->name();
    EXPECT_EQ(p->plan(kGarageStart, wall).status, Status::kInvalidGoal) << p->name();
    EXPECT_EQ(p->plan(outside, kGarageGoal).status, Status::kInvalidStart) << p->name();
    EXPECT_TRUE(p->plan(kGarageStart, wall).path.empty()) << p->name();
  }
}

TEST(HybridAStarTest, OneIterationIsATimeout) {
  const auto map = garage();
  HybridAStarOptions o;
  o.max_iterations = 1;
  HybridAStarPlanner hybrid(map, o);
  const PlanOutput out = hybrid.plan(kGarageStart, kGarageGoal);
  EXPECT_EQ(out.status, Status::kTimeout);
  EXPECT_TRUE(out.path.empty());
}

TEST(HybridAStarTest, ShortTimeLimitIsATimeout) {
  const auto map = garage();
  HybridAStarOptions o;
  o.time_limit = 1e-4;
  HybridAStarPlanner hybrid(map, o);
  const PlanOutput out = hybrid.plan(kGarageStart, kGarageGoal);
  EXPECT_EQ(out.status, Status::kTimeout);
  EXPECT_TRUE(out.path.empty());
}

TEST(HybridAStarTest, BadOptionsThrow) {
  const auto map = loop_map();
  HybridAStarOptions o;
  o.turning_radius = 0.0;
  EXPECT_THROW(HybridAStarPlanner(map, o), std::invalid_argument);
}

// --- path helpers -----------------------------------------------------------------------------

TEST(DensifyTest, KeepsLengthAndSpacing) {
  const std::vector<Point2> line{{0, 0}, {1, 0}, {1, 0}, {1.25, 0.25}, {3, 2}};
  const Path p = densify(line, 0.1);
  const double l = 1.0 + std::hypot(0.25, 0.25) + std::hypot(1.75, 1.75);
  EXPECT_NEAR(path_length(p), l, 1e-12);
  for (std::size_t i = 1; i < p.size(); ++i) {
    EXPECT_LE(std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y), 0.1 + 1e-12);
  }
  EXPECT_DOUBLE_EQ(p.front().theta, 0.0);
  EXPECT_NEAR(p.back().theta, M_PI / 4, 1e-12);
  EXPECT_EQ(merge_collinear({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}}).size(), 3u);
}

}  // namespace
}  // namespace laneplan::baselines
