// Static layer: rasterised areas and obstacles, inflation, segment checks.
#include <algorithm>
#include <cmath>
#include <random>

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

// --- the test's own square-to-polygon distance (no code shared with raster.cpp) ---

double seg_point(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / l2 : 0.0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  return std::hypot(px - ax - t * dx, py - ay - t * dy);
}

double orient(double ax, double ay, double bx, double by, double cx, double cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

/// Segments cross at a point inside both (proper crossing only).
bool cross_properly(const double s[4], const double t[4]) {
  const double d1 = orient(t[0], t[1], t[2], t[3], s[0], s[1]);
  const double d2 = orient(t[0], t[1], t[2], t[3], s[2], s[3]);
  const double d3 = orient(s[0], s[1], s[2], s[3], t[0], t[1]);
  const double d4 = orient(s[0], s[1], s[2], s[3], t[2], t[3]);
  return d1 * d2 < 0 && d3 * d4 < 0;
}

/// Distance between segment e and the square [x0, x0 + h] x [y0, y0 + h]: 0 when an
/// end lies in it or e crosses a side, else the least distance between e and the
/// four sides (each the least of four end-to-segment distances).
double square_distance(const double e[4], double x0, double y0, double h) {
  const auto in = [&](double x, double y) {
    return x >= x0 && x <= x0 + h && y >= y0 && y <= y0 + h;
  };
  if (in(e[0], e[1]) || in(e[2], e[3])) return 0;
  const double xs[4] = {x0, x0 + h, x0 + h, x0}, ys[4] = {y0, y0, y0 + h, y0 + h};
  double best = 1e300;
  for (int k = 0; k < 4; ++k) {
    const double side[4] = {xs[k], ys[k], xs[(k + 1) % 4], ys[(k + 1) % 4]};
    if (cross_properly(e, side)) return 0;
    best = std::min({best, seg_point(e[0], e[1], side[0], side[1], side[2], side[3]),
                     seg_point(e[2], e[3], side[0], side[1], side[2], side[3]),
                     seg_point(side[0], side[1], e[0], e[1], e[2], e[3]),
                     seg_point(side[2], side[3], e[0], e[1], e[2], e[3])});
  }
  return best;
}

/// The clearance rule for semantic obstacles (docs/design.md §3.15): cell (c, r)
/// is kept clear when its square comes closer than the radius to an obstacle
/// polygon's edge (the tolerance of 1e-5 m counting as on it), or an edge passes
/// through the square shrunk by the tolerance.
bool near_obstacle_polygon(const MapData& d, const GridFrame& g, int c, int r, double radius) {
  const double h = g.resolution, x0 = g.origin.x + c * h, y0 = g.origin.y + r * h;
  constexpr double kTol = 1e-5;
  for (const auto& a : d.areas) {
    if (a.kind != AreaKind::kObstacle) continue;
    for (const auto& p : a.polygons)
      for (std::size_t i = 0; i < p.outer.size(); ++i) {
        const Point2 u = p.outer[i], v = p.outer[(i + 1) % p.outer.size()];
        const double e[4] = {u.x, u.y, v.x, v.y};
        if (square_distance(e, x0, y0, h) < radius - kTol) return true;
        if (square_distance(e, x0 + kTol, y0 + kTol, h - 2 * kTol) == 0) return true;
      }
  }
  return false;
}

// Inflation is exact on cell centres: a cell is inflated iff some obstacle cell
// centre is within the radius, or its square comes within the radius of an
// obstacle polygon (checked against brute force).
TEST(StaticLayer, InflationMatchesBruteForce) {
  MapOptions o;
  o.robot_radius = 0.37;
  o.grid_resolution = 0.1;
  MapData d = corridor();
  d.areas.push_back(area(AreaKind::kObstacle, "dot", rect(7.02, 0.98, 7.09, 1.07)));
  const auto layer = detail::StaticLayer::build(d, o);
  const auto& g = layer.frame();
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
      const StaticCell v = layer.cell(col, row);
      const bool obstacle = raw[static_cast<std::size_t>(row) * g.width + col];
      near = near || near_obstacle_polygon(d, g, col, row, o.robot_radius);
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
  occ.frame.width = 4;
  occ.frame.height = 2;
  occ.frame.resolution = 1.0;
  occ.frame.origin = {0, 0};
  //  row 1 (top):    0   -1    0    0
  //  row 0 (bottom): 0    0  100    0
  occ.cells = {0, 0, 100, 0, 0, -1, 0, 0};
  d.occupancy = occ;
  MapOptions o;
  o.robot_radius = 0;
  const auto layer = detail::StaticLayer::build(d, o);
  EXPECT_EQ(layer.frame().width, 4);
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
    // 2e7 x 2e7 cells: beyond the 32-bit cell indices of the grid searches.
    EXPECT_NE(std::string(e.what()).find("2^31 - 1"), std::string::npos) << e.what();
  }
}

// The dense layer the tiles must reproduce: every cell rasterised into one byte
// array and inflated by brute force over the disc of the radius, and the cells
// near the obstacle polygons.
std::vector<std::uint8_t> dense_reference(const MapData& d, const GridFrame& g, double radius) {
  const std::size_t n = static_cast<std::size_t>(g.width) * g.height;
  std::vector<std::uint8_t> raw(n, 2);
  if (d.occupancy)
    for (std::size_t i = 0; i < n; ++i)
      raw[i] = (d.occupancy->cells[i] >= 100 || d.occupancy->cells[i] < 0) ? 2 : 0;
  for (const auto& a : d.areas)
    if (!d.occupancy && a.kind != AreaKind::kObstacle)
      for (const auto& p : a.polygons) detail::fill_polygon(p, g, raw, 0);
  for (const auto& a : d.areas)
    if (a.kind == AreaKind::kObstacle)
      for (const auto& p : a.polygons) detail::fill_polygon(p, g, raw, 2);
  const double k2 = (radius / g.resolution) * (radius / g.resolution) + 1e-9;
  const int k = static_cast<int>(std::floor(radius / g.resolution + 1e-9));
  std::vector<std::uint8_t> out = raw;
  for (int r = 0; r < g.height; ++r) {
    for (int c = 0; c < g.width; ++c) {
      std::uint8_t& v = out[static_cast<std::size_t>(r) * g.width + c];
      if (v != 0) continue;
      if (near_obstacle_polygon(d, g, c, r, radius)) v = 1;
      if (v != 0 || radius <= 0) continue;
      for (int rr = r - k; rr <= r + k && v == 0; ++rr)
        for (int cc = c - k; cc <= c + k && v == 0; ++cc) {
          const bool obst = rr < 0 || cc < 0 || rr >= g.height || cc >= g.width ||
                            raw[static_cast<std::size_t>(rr) * g.width + cc] == 2;
          if (obst && (rr - r) * (rr - r) + (cc - c) * (cc - c) <= k2) v = 1;
        }
    }
  }
  return out;
}

PolygonData random_polygon(std::mt19937& rng, double w, double h) {
  std::uniform_real_distribution<double> ux(-1, w + 1), uy(-1, h + 1), us(0.3, 6);
  const double x = ux(rng), y = uy(rng), a = us(rng), b = us(rng);
  if (rng() % 2) return rect(x, y, x + a, y + b);
  PolygonData p;  // a triangle, either orientation
  p.outer = {{x, y}, {x + a, y + 0.3 * b}, {x + 0.2 * a, y + b}};
  return p;
}

// Tiled rasterisation and inflation give exactly the dense cells, with and without
// an occupancy grid, on random maps spanning several tiles (and partial ones).
TEST(StaticLayer, TiledLayerMatchesADenseReferenceOnRandomMaps) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 24; ++trial) {
    const double w = 8 + rng() % 20, h = 5 + rng() % 15;
    MapData d;
    const int areas = 1 + static_cast<int>(rng() % 4);
    for (int i = 0; i < areas; ++i)
      d.areas.push_back(
          area(AreaKind::kPassage, "P" + std::to_string(i), random_polygon(rng, w, h)));
    for (int i = 0; i < 3; ++i)
      d.areas.push_back(
          area(AreaKind::kObstacle, "O" + std::to_string(i), random_polygon(rng, w, h)));
    d = finish(d);
    MapOptions o;
    o.grid_resolution = trial % 3 == 0 ? 0.05 : 0.1;
    o.robot_radius = 0.05 * static_cast<double>(rng() % 12);
    if (trial % 4 == 3) {  // a random occupancy grid instead of the areas
      OccupancyData occ;
      occ.frame.width = 70 + static_cast<int>(rng() % 90);
      occ.frame.height = 1 + static_cast<int>(rng() % 140);
      occ.frame.resolution = o.grid_resolution;
      occ.cells.resize(static_cast<std::size_t>(occ.frame.width) * occ.frame.height);
      for (std::size_t i = 0; i < occ.cells.size(); ++i)
        occ.cells[i] = (i / 97) % 3 == 0 ? 100 : (rng() % 50 == 0 ? -1 : 0);
      d.occupancy = occ;
    }
    const auto layer = detail::StaticLayer::build(d, o);
    const auto& g = layer.frame();
    const std::vector<std::uint8_t> want = dense_reference(d, g, o.robot_radius);
    for (int r = 0; r < g.height; ++r)
      for (int c = 0; c < g.width; ++c)
        ASSERT_EQ(static_cast<int>(layer.cell(c, r)),
                  want[static_cast<std::size_t>(r) * g.width + c])
            << "trial " << trial << " cell " << c << "," << r;
  }
}

// Two small areas 20 km apart at 5 cm: a box of 400 218 x 218 cells, but only the
// tiles near the areas hold cells.
TEST(StaticLayer, MemoryFollowsThePassableAreaNotTheBox) {
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "A", rect(0, 0, 10, 10)));
  d.areas.push_back(area(AreaKind::kPassage, "B", rect(20000, 0, 20010, 10)));
  d = finish(d);
  MapOptions o;
  o.grid_resolution = 0.05;
  const auto layer = detail::StaticLayer::build(d, o);
  EXPECT_GT(static_cast<double>(layer.frame().width) * layer.frame().height, 8e7);
  EXPECT_LT(layer.bytes(), std::size_t{1} << 20);  // the dense box: 87 MB
  EXPECT_EQ(layer.at({5, 5}), StaticCell::kFree);
  EXPECT_EQ(layer.at({20005, 5}), StaticCell::kFree);
  EXPECT_EQ(layer.at({10000, 5}), StaticCell::kObstacle);
  EXPECT_EQ(layer.at({0.1, 5}), StaticCell::kInflated);
}

TEST(Raster, FillsCellCentresInsideAndSkipsHoles) {
  GridFrame g{10, 10, 1.0, {0, 0}};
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
