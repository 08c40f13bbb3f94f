// Static layer: rasterised areas and obstacles, inflation, segment checks.
#include <cmath>

#include <gtest/gtest.h>

#include "laneplan/error.hpp"
#include "map/raster.hpp"
#include "map/static_layer.hpp"
#include "test_maps.hpp"

namespace laneplan {
namespace {

using test::area;
using test::finish;
using test::rect;

// A 10 m x 4 m passage, no occupancy file: the passage is free space, the rest
// obstacle, and a pillar in the middle.
//   +--------------------+ y=4
//   |        [##]        |       pillar x in [4.5, 5.5], y in [1.5, 2.5]
//   +--------------------+ y=0
MapData corridor() {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", rect(0, 0, 10, 4)));
  d.areas.push_back(area(AreaKind::kObstacle, "pillar", rect(4.5, 1.5, 5.5, 2.5)));
  return finish(d);
}

TEST(StaticLayer, WithoutOccupancyAreasAreFreeSpace) {
  MapOptions o;
  o.robot_radius = 0.3;
  o.grid_resolution = 0.1;
  const auto layer = detail::StaticLayer::build(corridor(), o);
  EXPECT_EQ(layer.at({2, 2}), StaticCell::kFree);
  EXPECT_EQ(layer.at({5, 2}), StaticCell::kObstacle);     // pillar
  EXPECT_EQ(layer.at({4.3, 2}), StaticCell::kInflated);   // 0.2 m from the pillar
  EXPECT_EQ(layer.at({4.1, 2}), StaticCell::kFree);       // 0.4 m from the pillar
  EXPECT_EQ(layer.at({2, 4.2}), StaticCell::kObstacle);   // outside every area
  EXPECT_EQ(layer.at({2, 3.85}), StaticCell::kInflated);  // within 0.3 m of the outside
  EXPECT_EQ(layer.at({-100, 2}), StaticCell::kObstacle);  // off the grid
  EXPECT_FALSE(layer.in_bounds({-100, 2}));
}

// Inflation is exact on cell centres: a cell is inflated iff some obstacle cell
// centre is within the radius (checked against brute force).
TEST(StaticLayer, InflationMatchesBruteForce) {
  MapOptions o;
  o.robot_radius = 0.37;
  o.grid_resolution = 0.1;
  MapData d = corridor();
  d.areas.push_back(area(AreaKind::kObstacle, "dot", rect(7.02, 0.98, 7.09, 1.07)));
  const auto layer = detail::StaticLayer::build(d, o);
  const auto& g = layer.grid();
  // The raw obstacle mask, before inflation.
  std::vector<std::uint8_t> raw(static_cast<std::size_t>(g.width) * g.height, 1);
  for (const auto& a : d.areas)
    if (a.kind != AreaKind::kObstacle) detail::fill_polygon(a.polygons[0], g, raw, 0);
  for (const auto& a : d.areas)
    if (a.kind == AreaKind::kObstacle) detail::fill_polygon(a.polygons[0], g, raw, 1);
  const double r = o.robot_radius / g.resolution;
  for (int row = 0; row < g.height; ++row) {
    for (int col = 0; col < g.width; ++col) {
      bool near = false;
      for (int rr = row - 4; rr <= row + 4 && !near; ++rr)
        for (int cc = col - 4; cc <= col + 4 && !near; ++cc) {
          const bool obst = rr < 0 || cc < 0 || rr >= g.height || cc >= g.width ||
                            raw[static_cast<std::size_t>(rr) * g.width + cc];
          if (obst && (rr - row) * (rr - row) + (cc - col) * (cc - col) <= r * r + 1e-9)
            near = true;
        }
      const StaticCell v = layer.cell(static_cast<std::size_t>(row) * g.width + col);
      const bool obstacle = raw[static_cast<std::size_t>(row) * g.width + col];
      ASSERT_EQ(
          v, obstacle ? StaticCell::kObstacle : (near ? StaticCell::kInflated : StaticCell::kFree))
          << "cell " << col << "," << row;
    }
  }
}

TEST(StaticLayer, SegmentFreeVisitsEveryCellOnTheWay) {
  MapOptions o;
  o.robot_radius = 0.0;
  o.grid_resolution = 0.1;
  const auto layer = detail::StaticLayer::build(corridor(), o);
  EXPECT_TRUE(layer.segment_free({1, 1}, {9, 1}));
  EXPECT_FALSE(layer.segment_free({1, 2}, {9, 2}));      // through the pillar
  EXPECT_FALSE(layer.segment_free({4, 1.4}, {6, 2.6}));  // diagonal through it
  EXPECT_TRUE(layer.segment_free({4.4, 1}, {4.4, 3}));   // beside it
  EXPECT_FALSE(layer.segment_free({1, 1}, {1, 5}));      // leaves the passage
  EXPECT_TRUE(layer.segment_free({2, 2}, {2, 2}));       // a point
  // Clipping a pillar corner: from (4.45,1.45) heading to (4.55,1.55) cuts the
  // corner cell of the pillar.
  EXPECT_FALSE(layer.segment_free({4.0, 1.0}, {4.6, 1.6}));
}

TEST(StaticLayer, OccupancyCellsAndUnknownAreObstacles) {
  MapData d = corridor();
  d.areas.pop_back();  // no pillar
  OccupancyData occ;
  occ.file = "occ.yaml";
  occ.width = 4;
  occ.height = 2;
  occ.resolution = 1.0;
  occ.origin = {0, 0};
  //  row 1 (top):    0   -1    0    0
  //  row 0 (bottom): 0    0  100    0
  occ.cells = {0, 0, 100, 0, 0, -1, 0, 0};
  d.occupancy = occ;
  MapOptions o;
  o.robot_radius = 0;
  const auto layer = detail::StaticLayer::build(d, o);
  EXPECT_EQ(layer.grid().width, 4);
  EXPECT_EQ(layer.at({0.5, 0.5}), StaticCell::kFree);
  EXPECT_EQ(layer.at({2.5, 0.5}), StaticCell::kObstacle);
  EXPECT_EQ(layer.at({1.5, 1.5}), StaticCell::kObstacle);
  // Outside every area but free in the occupancy grid: free (counts as passage).
  EXPECT_EQ(layer.at({3.5, 1.5}), StaticCell::kFree);
}

TEST(StaticLayer, AbsurdGridIsRefused) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "huge", rect(0, 0, 100000, 100000)));
  d = finish(d);
  d.manifest_file = "huge.yaml";
  MapOptions o;
  o.grid_resolution = 0.005;
  try {
    detail::StaticLayer::build(d, o);
    FAIL() << "expected MapError";
  } catch (const MapError& e) {
    EXPECT_EQ(e.file(), "huge.yaml");
    EXPECT_NE(std::string(e.what()).find("2^28"), std::string::npos);
  }
}

TEST(Raster, FillsCellCentresInsideAndSkipsHoles) {
  detail::GridSpec g{10, 10, 1.0, {0, 0}};
  std::vector<std::uint8_t> m(100, 0);
  PolygonData p = rect(0, 0, 10, 10);
  p.holes.push_back({{3, 3}, {7, 3}, {7, 7}, {3, 7}});
  detail::fill_polygon(p, g, m, 1);
  int filled = 0;
  for (auto v : m) filled += v;
  EXPECT_EQ(filled, 100 - 16);
  EXPECT_EQ(m[5 * 10 + 5], 0);
  EXPECT_EQ(m[0], 1);
}

}  // namespace
}  // namespace laneplan
