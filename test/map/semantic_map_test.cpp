// Semantic map: point location through the spatial index, boundaries, holes,
// kind priority, refusal of polygons that are not simple.
#include <random>

#include <gtest/gtest.h>

#include "laneplan/error.hpp"
#include "test_maps.hpp"

namespace laneplan {
namespace {

using test::area;
using test::build;
using test::finish;
using test::rect;

//   +---------+---------+  y=4
//   | passage |  inter  |     the intersection has a hole [6,7]x[1,2] (clockwise
//   |  P      |   X     |     outer ring on purpose: orientation is normalised)
//   +---------+---------+  y=0
//   x=0      x=5       x=10
MapData two_areas() {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(0, 0, 5, 4)));
  PolygonData x{{{5, 0}, {5, 4}, {10, 4}, {10, 0}}, {{{6, 1}, {7, 1}, {7, 2}, {6, 2}}}};
  d.areas.push_back(area(AreaKind::kIntersection, "X", x));
  d.areas.push_back(area(AreaKind::kObstacle, "O", rect(1, 1, 2, 2)));
  return finish(d);
}

TEST(SemanticMap, LocateInsideBoundaryAndHoles) {
  auto map = build(two_areas());
  EXPECT_EQ(map->locate({2, 3})->index, 0u);
  EXPECT_EQ(map->locate({8, 3})->kind, AreaKind::kIntersection);
  EXPECT_FALSE(map->locate({6.5, 1.5}).has_value());  // in the hole
  EXPECT_EQ(map->locate({6, 1.5})->index, 1u);        // on the hole's boundary
  EXPECT_EQ(map->locate({0, 0})->index, 0u);          // corner counts as inside
  EXPECT_FALSE(map->locate({11, 1}).has_value());
  // On the shared edge both contain it; the intersection wins.
  EXPECT_EQ(map->locate_all({5, 2}).size(), 2u);
  EXPECT_EQ(map->locate({5, 2})->kind, AreaKind::kIntersection);
  EXPECT_TRUE(map->in_semantic_obstacle({1.5, 1.5}));
  EXPECT_FALSE(map->in_semantic_obstacle({3, 3}));
  // Obstacles are not passable areas.
  EXPECT_EQ(map->locate({1.5, 1.5})->kind, AreaKind::kPassage);
}

// The index answers like a scan of every polygon, on a grid of many areas.
TEST(SemanticMap, IndexAgreesWithScan) {
  MapData d;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      d.areas.push_back(area((i + j) % 3 == 0 ? AreaKind::kParking : AreaKind::kPassage,
                             std::to_string(i) + "," + std::to_string(j),
                             rect(i * 3.0, j * 2.0, i * 3.0 + 2.5, j * 2.0 + 1.5)));
  auto map = build(finish(d));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(-1, 61), uy(-1, 41);
  for (int k = 0; k < 5000; ++k) {
    const Point2 p{ux(rng), uy(rng)};
    std::size_t expected = d.areas.size();
    for (std::size_t a = 0; a < d.areas.size(); ++a) {
      const auto& r = d.areas[a].polygons[0].outer;
      if (p.x >= r[0].x && p.x <= r[2].x && p.y >= r[0].y && p.y <= r[2].y) expected = a;
    }
    const auto got = map->locate(p);
    if (expected == d.areas.size()) {
      EXPECT_FALSE(got.has_value()) << p.x << "," << p.y;
    } else {
      ASSERT_TRUE(got.has_value()) << p.x << "," << p.y;
      EXPECT_EQ(got->index, expected);
    }
  }
}

//   bow tie: (0,0) (4,4) (4,0) (0,4) crosses itself
TEST(SemanticMap, NonSimplePolygonIsRefused) {
  MapData d;
  d.areas.push_back(
      area(AreaKind::kPassage, "bowtie", PolygonData{{{0, 0}, {4, 4}, {4, 0}, {0, 4}}, {}}));
  try {
    build(finish(d));
    FAIL() << "expected MapError";
  } catch (const MapError& e) {
    EXPECT_EQ(e.feature_index(), 0);
    EXPECT_EQ(e.feature_id(), "bowtie");
    EXPECT_NE(std::string(e.what()).find("not simple"), std::string::npos);
  }
}

}  // namespace
}  // namespace laneplan
