// Potential maps ("Two-layer potential map"): Eq. (4) against hand-computed
// values, the static layer, combined = max, grid geometry, the accessors, and a
// brute-force oracle on random maps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>

#include "laneplan/map.hpp"
#include "laneplan/potential_map.hpp"
#include "map/potential_map_access.hpp"
#include "test_maps.hpp"

namespace laneplan {
namespace {

using detail::PotentialMapAccess;
using test::area;
using test::finish;
using test::lane;
using test::rect;

// One intersection X between two passages, one lane L straight through at y = 3.025
// (on the centre line of grid row 80, so d = 0 there), an obstacle O inside X.
//
//   y=7  . . . . . . . . . . . . . . . . .   <- grid top (margin, outside every area)
//   y=6  +--------+------------+--------+
//        |   P1   |     X      |   P2   |
//   3.025| L ---->|----------->|------> |
//        |        |    [O]     |        |    O = (9,1)-(10,2)
//   y=0  +--------+------------+--------+
//   y=-1 . . . . . . . . . . . . . . . . .   <- grid bottom
//        x=0     x=5         x=11     x=16
//
// The grid of X covers (4,-1)-(12,7): 160 x 160 cells of 0.05 m; cell (c, r) has
// its centre at (4.025 + 0.05 c, -0.975 + 0.05 r).
MapData crossing_map() {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P1", rect(0, 0, 5, 6)));
  d.areas.push_back(area(AreaKind::kIntersection, "X", rect(5, 0, 11, 6)));
  d.areas.push_back(area(AreaKind::kPassage, "P2", rect(11, 0, 16, 6)));
  d.areas.push_back(area(AreaKind::kObstacle, "O", rect(9, 1, 10, 2)));
  d.lanes.push_back(lane("L", {{0, 3.025}, {16, 3.025}}));
  return finish(std::move(d));
}

// Hand-computed with sigma = 1: (1 - exp(-d^2 / 2)) * 65534.
constexpr double kAtSigma = 25785.62;       // d = 1
constexpr double kAtTwoSigma = 56664.94;    // d = 2
constexpr double kAtThreeSigma = 64805.98;  // d = 3

TEST(PotentialMap, GridCoversIntersectionPlusMargin) {
  const auto map = test::build(crossing_map());
  ASSERT_EQ(map->potential_maps().size(), 1u);
  const PotentialMap& m = map->potential_maps()[0];
  EXPECT_EQ(m.id(), "X");
  EXPECT_EQ(m.area(), 1u);
  EXPECT_EQ(m.frame().width, 160);
  EXPECT_EQ(m.frame().height, 160);
  EXPECT_DOUBLE_EQ(m.frame().resolution, 0.05);
  EXPECT_NEAR(m.frame().origin.x, 4.0, 1e-12);
  EXPECT_NEAR(m.frame().origin.y, -1.0, 1e-12);
  const std::size_t n = 160u * 160u;
  EXPECT_EQ(PotentialMapAccess::static_layer(m).size(), n);
  EXPECT_EQ(PotentialMapAccess::semantic_layer(m).size(), n);
  EXPECT_EQ(PotentialMapAccess::combined(m).size(), n);
  EXPECT_EQ(map->stats().potential_maps, 1u);
  EXPECT_EQ(map->stats().potential_cells, n);
  EXPECT_GE(map->stats().potential_build_ms, 0.0);
  EXPECT_LE(map->stats().potential_build_ms, map->stats().build_ms);
}

TEST(PotentialMap, SemanticLayerFollowsEquation4) {
  const auto map = test::build(crossing_map());
  const PotentialMap& m = *map->potential_map("X");
  const auto at = [&m](int c, int r) { return m.semantic(c, r); };
  // Column 40: x = 6.025, inside X.
  EXPECT_EQ(at(40, 80), 0);  // d = 0: on the lane
  EXPECT_NEAR(at(40, 100), kAtSigma, 1.0);
  EXPECT_NEAR(at(40, 60), kAtSigma, 1.0);  // the other side
  EXPECT_NEAR(at(40, 120), kAtTwoSigma, 1.0);
  EXPECT_NEAR(at(40, 20), kAtThreeSigma, 1.0);
  // Column 10: x = 4.525, in the margin but inside passage P1: still Eq. (4).
  EXPECT_NEAR(at(10, 100), kAtSigma, 1.0);
  // Row 150: y = 6.525, outside every passable area: 0.
  EXPECT_EQ(at(40, 150), 0);
  EXPECT_EQ(at(40, 5), 0);  // y = -0.725
  // Monotone in d along a column inside the areas.
  for (int r = 81; r < 139; ++r) EXPECT_LE(at(40, r), at(40, r + 1)) << "row " << r;
}

TEST(PotentialMap, StaticLayerIsLethalAtInflatedObstacles) {
  MapOptions o;
  o.robot_radius = 0.35;
  const auto map = test::build(crossing_map(), o);
  const PotentialMap& m = *map->potential_map("X");
  const auto at = [&m](int c, int r) { return m.static_value(c, r); };
  // Cell (110, 50): centre (9.525, 1.525), inside O.
  EXPECT_EQ(at(110, 50), kLethal);
  // Cell (95, 50): centre (8.775, 1.525), 0.225 m left of O: inflated, lethal.
  EXPECT_EQ(at(95, 50), kLethal);
  // Cell (90, 50): centre (8.525, 1.525), 0.475 m from O: free.
  EXPECT_EQ(at(90, 50), 0);
  // Outside every area (above y = 6): lethal.
  EXPECT_EQ(at(40, 150), kLethal);
  // Every cell agrees with the static layer's cell under its centre (the grids
  // are aligned); where that cell is kept clear only for the polygon O, a centre
  // that keeps robot_radius from O still reads free as a point.
  const GridView g = map->static_layer();
  int exact_only = 0;
  for (int r = 0; r < m.frame().height; ++r)
    for (int c = 0; c < m.frame().width; ++c) {
      const Point2 p = m.frame().cell_centre(c, r);
      const int sc =
          static_cast<int>(std::floor((p.x - g.frame().origin.x) / g.frame().resolution));
      const int sr =
          static_cast<int>(std::floor((p.y - g.frame().origin.y) / g.frame().resolution));
      if (!g.frame().in_bounds(sc, sr)) {
        ASSERT_EQ(at(c, r), kLethal) << c << "," << r;  // off the static grid
        continue;
      }
      ASSERT_EQ(at(c, r), g.at(sc, sr) != StaticCell::kFree ? kLethal : 0) << c << "," << r;
      if (g.at(sc, sr) != StaticCell::kFree && map->static_cell(p) == StaticCell::kFree)
        ++exact_only;
    }
  EXPECT_GT(exact_only, 0);
}

TEST(PotentialMap, CombinedIsTheMaxOfBothLayers) {
  const auto map = test::build(crossing_map());
  const PotentialMap& m = *map->potential_map("X");
  std::size_t lethal = 0;
  const GridFrame& f = m.frame();
  for (int r = 0; r < f.height; ++r) {
    for (int c = 0; c < f.width; ++c) {
      const std::uint16_t v = m.combined(c, r);
      ASSERT_EQ(v, std::max(m.static_value(c, r), m.semantic(c, r))) << c << "," << r;
      ASSERT_EQ(m.value(PotentialLayer::kCombined, c, r), v);
      ASSERT_EQ(m.value(PotentialLayer::kStatic, c, r), m.static_value(c, r));
      ASSERT_EQ(m.value(PotentialLayer::kSemantic, c, r), m.semantic(c, r));
      lethal += v == kLethal;
    }
  }
  EXPECT_GT(lethal, 0u);
  EXPECT_EQ(m.combined(110, 50), kLethal);
  EXPECT_NEAR(m.combined(40, 100), kAtSigma, 1.0);
}

TEST(PotentialMap, AccessorById) {
  MapData d = crossing_map();
  d.areas.push_back(area(AreaKind::kIntersection, "Y", rect(16, 0, 20, 6)));
  const auto map = test::build(finish(std::move(d)));
  ASSERT_EQ(map->potential_maps().size(), 2u);
  EXPECT_EQ(map->potential_map("X"), &map->potential_maps()[0]);
  EXPECT_EQ(map->potential_map("Y"), &map->potential_maps()[1]);
  EXPECT_EQ(map->potential_map("Y")->area(), 4u);
  EXPECT_EQ(map->potential_map("nope"), nullptr);
  EXPECT_EQ(map->potential_map("P1"), nullptr);  // a passage has none
}

TEST(PotentialMap, MultiPolygonIntersectionCoversEveryPolygon) {
  MapData d;
  AreaData x = area(AreaKind::kIntersection, "X", rect(0, 0, 2, 2));
  x.polygons.push_back(rect(4, 5, 6, 6));
  d.areas.push_back(x);
  d.lanes.push_back(lane("L", {{0, 1}, {6, 5.5}}));
  const auto map = test::build(finish(std::move(d)));
  const PotentialMap& m = *map->potential_map("X");
  EXPECT_NEAR(m.frame().origin.x, -1.0, 1e-12);
  EXPECT_NEAR(m.frame().origin.y, -1.0, 1e-12);
  EXPECT_EQ(m.frame().width, 160);   // -1 .. 7
  EXPECT_EQ(m.frame().height, 160);  // -1 .. 7
}

TEST(PotentialMap, NoIntersectionNoMaps) {
  const auto map = test::build(test::loop_map());
  EXPECT_TRUE(map->potential_maps().empty());
  EXPECT_EQ(map->stats().potential_maps, 0u);
  EXPECT_EQ(map->stats().potential_cells, 0u);
}

TEST(PotentialMap, Deterministic) {
  const auto a = test::build(crossing_map());
  const auto b = test::build(crossing_map());
  const PotentialMap& x = a->potential_maps()[0];
  const PotentialMap& y = b->potential_maps()[0];
  EXPECT_EQ(PotentialMapAccess::static_layer(x), PotentialMapAccess::static_layer(y));
  EXPECT_EQ(PotentialMapAccess::semantic_layer(x), PotentialMapAccess::semantic_layer(y));
  EXPECT_EQ(PotentialMapAccess::combined(x), PotentialMapAccess::combined(y));
}

/// Eq. (4) scaled, from the exact distance (the oracle's formula, written apart).
double expected_value(double d, double sigma) {
  if (!std::isfinite(d)) return kPotentialScale;
  return std::round((1.0 - std::exp(-d * d / (2 * sigma * sigma))) * kPotentialScale);
}

/// A rectangle with jittered corners (still simple: the jitter is under a quarter of
/// either side), so that the passable test meets slanted edges too.
PolygonData quad(std::mt19937& rng, double x0, double y0, double x1, double y1) {
  std::uniform_real_distribution<double> j(-0.24, 0.24);
  const double w = x1 - x0, h = y1 - y0;
  return PolygonData{{{x0 + j(rng) * w, y0 + j(rng) * h},
                      {x1 + j(rng) * w, y0 + j(rng) * h},
                      {x1 + j(rng) * w, y1 + j(rng) * h},
                      {x0 + j(rng) * w, y1 + j(rng) * h}},
                     {}};
}

// Oracle: on random maps every cell's semantic value equals Eq. (4) with the
// distance from Map::distance_to_network over ALL lanes (up to one quantisation
// step), and 0 exactly where Map::locate_all is empty. Odd seeds snap the corners
// to 0.05 m with 0.1 m cells, so edges run through cell centres (boundary counts).
TEST(PotentialMapOracle, SemanticLayerMatchesBruteForce) {
  std::size_t graded = 0, outside = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 30.0), size(2.0, 8.0);
    const bool snap = seed % 2 == 1;
    const auto v = [&](double x) { return snap ? std::round(x * 20) / 20 : x; };
    MapData d;
    for (int i = 0; i < 7; ++i) {
      const double x = v(u(rng)), y = v(u(rng)), x1 = v(x + size(rng)), y1 = v(y + size(rng));
      const AreaKind kind = i < 2   ? AreaKind::kIntersection
                            : i < 6 ? AreaKind::kPassage
                                    : AreaKind::kObstacle;
      d.areas.push_back(area(kind, "A" + std::to_string(i),
                             i % 3 == 2 && !snap ? quad(rng, x, y, x1, y1) : rect(x, y, x1, y1)));
    }
    for (int i = 0; i < 8; ++i)
      d.lanes.push_back(
          lane("L" + std::to_string(i), {{v(u(rng)), v(u(rng))}, {v(u(rng)), v(u(rng))}}));
    MapOptions o;
    o.grid_resolution = 0.1;
    o.potential_sigma = seed % 3 == 0 ? 0.3 : seed % 3 == 1 ? 1.0 : 2.5;
    const auto map = test::build(finish(std::move(d)), o);
    ASSERT_EQ(map->potential_maps().size(), 2u);
    for (const PotentialMap& m : map->potential_maps()) {
      for (int r = 0; r < m.frame().height; ++r) {
        for (int c = 0; c < m.frame().width; ++c) {
          const Point2 p = m.frame().cell_centre(c, r);
          const bool in = !map->locate_all(p).empty();
          const double want =
              in ? expected_value(map->distance_to_network(p), o.potential_sigma) : 0.0;
          const std::uint16_t got = m.semantic(c, r);
          if (!in) {
            ASSERT_EQ(got, 0) << m.id() << " cell " << c << "," << r << " outside";
            ++outside;
          } else {
            ASSERT_NEAR(got, want, 1.0)
                << m.id() << " cell " << c << "," << r << " d=" << map->distance_to_network(p);
            graded += want > 0 && want < kPotentialScale;
          }
        }
      }
    }
  }
  // The maps are not trivial: many cells in the graded band and many outside.
  EXPECT_GT(graded, 10000u);
  EXPECT_GT(outside, 10000u);
}

}  // namespace
}  // namespace laneplan
