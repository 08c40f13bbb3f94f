// Boustrophedon sweep of one area (src/cover/area_sweep.hpp). Coverage is
// checked by the test's own rasterisation (own point-in-polygon, own distances
// from cell centres to the path), not by measure_coverage, which is only
// compared with it.
#include "cover/area_sweep.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "demo_garage.hpp"
#include "laneplan/demo/garage.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"
#include "test_maps.hpp"

namespace laneplan {
namespace {

using test::demo_garage;

using test::kPi;

using detail::AreaSweep;
using detail::SweepParams;

constexpr double kW = 0.7;

// --- oracle -------------------------------------------------------------------

bool in_ring(const Ring& ring, Point2 p) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Point2 a = ring[i], b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (b.x - a.x) * (p.y - a.y) / (b.y - a.y)) in = !in;
  }
  return in;
}

bool in_area(const AreaData& area, Point2 p) {
  for (const PolygonData& poly : area.polygons) {
    if (!in_ring(poly.outer, p)) continue;
    if (std::none_of(poly.holes.begin(), poly.holes.end(),
                     [&](const Ring& h) { return in_ring(h, p); }))
      return true;
  }
  return false;
}

double segment_distance(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double t =
      len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

struct Oracle {
  std::size_t cells = 0, covered = 0;
  double ratio() const { return cells == 0 ? 1.0 : static_cast<double>(covered) / cells; }
};

/// Cells whose centre is in the area and not kObstacle; covered when a path
/// segment passes within width/2 of the centre.
Oracle own_coverage(const Map& map, std::size_t index, const std::vector<Point2>& path,
                    double width) {
  const AreaData& area = map.data().areas[index];
  const GridView g = map.static_layer();
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const PolygonData& poly : area.polygons)
    for (const Point2& p : poly.outer)
      x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
      y1 = std::max(y1, p.y);
  const int c0 =
      std::max(0, static_cast<int>((x0 - g.frame().origin.x) / g.frame().resolution) - 1);
  const int r0 =
      std::max(0, static_cast<int>((y0 - g.frame().origin.y) / g.frame().resolution) - 1);
  const int c1 = std::min(g.frame().width,
                          static_cast<int>((x1 - g.frame().origin.x) / g.frame().resolution) + 2);
  const int r1 = std::min(g.frame().height,
                          static_cast<int>((y1 - g.frame().origin.y) / g.frame().resolution) + 2);
  Oracle o;
  for (int r = r0; r < r1; ++r) {
    for (int c = c0; c < c1; ++c) {
      const Point2 p{g.frame().origin.x + (c + 0.5) * g.frame().resolution,
                     g.frame().origin.y + (r + 0.5) * g.frame().resolution};
      if (g.at(c, r) == StaticCell::kObstacle || !in_area(area, p)) continue;
      ++o.cells;
      for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        const Point2 a = path[i], b = path[i + 1];
        // A cheap box test first: the path has hundreds of segments.
        if (p.x < std::min(a.x, b.x) - width || p.x > std::max(a.x, b.x) + width ||
            p.y < std::min(a.y, b.y) - width || p.y > std::max(a.y, b.y) + width)
          continue;
        if (segment_distance(p, a, b) <= width / 2 + 1e-9) {
          ++o.covered;
          break;
        }
      }
    }
  }
  return o;
}

/// The uncovered cells of `path` that no path in free space could cover either:
/// no free cell comes within width/2 of their centre (a gap between two parked
/// cars narrower than the inflated robot, a corner behind a pillar).
std::size_t out_of_reach(const Map& map, std::size_t index, const std::vector<Point2>& path,
                         double width) {
  const GridView g = map.static_layer();
  const int k = static_cast<int>(std::ceil(width / 2 / g.frame().resolution)) + 1;
  std::size_t n = 0;
  for (const Point2& p : detail::measure_coverage(map, index, path, width).uncovered) {
    const int c = static_cast<int>((p.x - g.frame().origin.x) / g.frame().resolution);
    const int r = static_cast<int>((p.y - g.frame().origin.y) / g.frame().resolution);
    bool reach = false;
    for (int dr = -k; dr <= k && !reach; ++dr)
      for (int dc = -k; dc <= k && !reach; ++dc) {
        if (!g.frame().in_bounds(c + dc, r + dr) || g.at(c + dc, r + dr) != StaticCell::kFree)
          continue;
        // Distance from p to the free cell's square.
        const double x0 = g.frame().origin.x + (c + dc) * g.frame().resolution,
                     y0 = g.frame().origin.y + (r + dr) * g.frame().resolution;
        const double dx = std::max({x0 - p.x, 0.0, p.x - x0 - g.frame().resolution});
        const double dy = std::max({y0 - p.y, 0.0, p.y - y0 - g.frame().resolution});
        reach = std::hypot(dx, dy) <= width / 2;
      }
    if (!reach) ++n;
  }
  return n;
}

/// Every property the sweep promises, but coverage; returns the own coverage.
double check_sweep(const Map& map, std::size_t index, const AreaSweep& s, double width) {
  const std::string what =
      "area " + map.data().areas[index].id + " angle " + std::to_string(s.angle);
  EXPECT_FALSE(s.path.empty()) << what;
  EXPECT_FALSE(s.free.empty()) << what;
  EXPECT_FALSE(s.cells.empty()) << what;
  EXPECT_EQ(s.unreachable_cells, 0u) << what;
  EXPECT_GE(s.angle, 0.0) << what;
  EXPECT_LT(s.angle, kPi) << what;
  EXPECT_EQ(s.swaths.size(), s.swath_cell.size()) << what;
  EXPECT_EQ(s.repairs, 0u) << what;
  for (std::size_t i = 0; i < s.path.size(); ++i) {
    EXPECT_EQ(map.static_cell(s.path[i]), StaticCell::kFree) << what << " point " << i;
    if (i > 0) {
      EXPECT_TRUE(map.segment_free(s.path[i - 1], s.path[i])) << what << " segment " << i;
    }
  }
  double len = 0.0;
  for (std::size_t i = 1; i < s.path.size(); ++i)
    len += std::hypot(s.path[i].x - s.path[i - 1].x, s.path[i].y - s.path[i - 1].y);
  EXPECT_NEAR(len, s.length, 1e-6 * (1 + len)) << what;
  // Consecutive swaths of a cell: parallel to the swath direction, at most W apart.
  const Point2 dir{std::cos(s.angle), std::sin(s.angle)};
  for (std::size_t i = 0; i < s.swaths.size(); ++i) {
    const auto& sw = s.swaths[i];
    EXPECT_EQ(sw.size(), 2u) << what;
    const double across = (sw[1].x - sw[0].x) * dir.y - (sw[1].y - sw[0].y) * dir.x;
    EXPECT_NEAR(across, 0.0, 1e-6) << what << " swath " << i << " not along the direction";
    if (i == 0 || s.swath_cell[i] != s.swath_cell[i - 1]) continue;
    const auto& prev = s.swaths[i - 1];
    const double gap = std::abs((sw[0].x - prev[0].x) * -dir.y + (sw[0].y - prev[0].y) * dir.x);
    EXPECT_LE(gap, width + 1e-6) << what << " swaths " << i - 1 << ", " << i;
  }
  // The turn count is the joins between swaths and the spurs' reversals.
  EXPECT_EQ(s.turns, std::max(0, static_cast<int>(s.swaths.size()) - 1) + 2 * s.spurs) << what;
  const Oracle own = own_coverage(map, index, s.path, width);
  const detail::CoverageFigures fig = detail::measure_coverage(map, index, s.path, width);
  EXPECT_EQ(fig.cells, own.cells) << what;
  EXPECT_LE(std::max(fig.covered, own.covered) - std::min(fig.covered, own.covered), 2u) << what;
  EXPECT_EQ(fig.uncovered.size(), fig.cells - fig.covered) << what;
  return own.ratio();
}

std::vector<std::size_t> parking_areas(const Map& map) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < map.data().areas.size(); ++i)
    if (map.data().areas[i].kind == AreaKind::kParking) out.push_back(i);
  return out;
}

SweepParams params(std::optional<double> angle, double width = kW) {
  SweepParams p;
  p.width = width;
  p.angle = angle;
  return p;
}

/// Every parking area at auto, 0 and pi/2: the properties, coverage >= min_ratio,
/// and auto no worse in turns than either axis.
void check_parking(const Map& map, double min_ratio, const std::string& label,
                   bool of_reachable = false) {
  const std::vector<std::size_t> areas = parking_areas(map);
  ASSERT_FALSE(areas.empty());
  std::vector<std::pair<double, std::string>> ratios;
  for (const std::size_t i : areas) {
    const std::string id = map.data().areas[i].id;
    const AreaSweep a = detail::sweep_area(map, i, params(std::nullopt));
    const AreaSweep zero = detail::sweep_area(map, i, params(0.0));
    const AreaSweep half = detail::sweep_area(map, i, params(kPi / 2));
    EXPECT_EQ(a.area, i);
    const double ra = check_sweep(map, i, a, kW);
    const double r0 = check_sweep(map, i, zero, kW);
    check_sweep(map, i, half, kW);
    const detail::CoverageFigures fig = detail::measure_coverage(map, i, a.path, kW);
    const std::size_t lost = out_of_reach(map, i, a.path, kW);
    const double reachable =
        fig.cells == lost ? 1.0 : static_cast<double>(fig.covered) / (fig.cells - lost);
    if (ra < min_ratio)
      std::printf(
          "  %s: %.4f of %zu cells, %zu uncovered of which %zu out of reach, %.4f of the "
          "reachable, %zu cells unreachable\n",
          id.c_str(), ra, fig.cells, fig.cells - fig.covered, lost, reachable, a.unreachable_cells);
    EXPECT_GE(of_reachable ? reachable : ra, min_ratio) << label << " " << id << " auto";
    if (!of_reachable) {
      EXPECT_GE(r0, min_ratio) << label << " " << id << " angle 0";
    }
    EXPECT_LE(a.turns, zero.turns) << label << " " << id;
    EXPECT_LE(a.turns, half.turns) << label << " " << id;
    ratios.push_back({ra, id + " (" + std::to_string(a.turns) + " turns, " +
                              std::to_string(a.cells.size()) + " cells)"});
  }
  std::sort(ratios.begin(), ratios.end());
  std::printf("%s: %zu parking areas, coverage min %.4f (%s), median %.4f\n", label.c_str(),
              ratios.size(), ratios.front().first, ratios.front().second.c_str(),
              ratios[ratios.size() / 2].first);
}

// --- tests ------------------------------------------------------------------------

TEST(AreaSweep, DemoParkingAreasAreCovered) { check_parking(*demo_garage(), 0.95, "demo"); }

// Oblique directions on the demo's staircases (straightened for them): still
// free, still covered.
TEST(AreaSweep, DemoAtObliqueAngles) {
  const Map& map = *demo_garage();
  const std::vector<std::size_t> areas = parking_areas(map);
  for (std::size_t k = 0; k < areas.size(); k += 5) {
    for (const double angle : {0.3, 2.5}) {
      const AreaSweep s = detail::sweep_area(map, areas[k], params(angle));
      EXPECT_NEAR(s.angle, angle, 1e-12);
      EXPECT_GE(check_sweep(map, areas[k], s, kW), 0.95)
          << map.data().areas[areas[k]].id << " " << angle;
    }
  }
}

TEST(AreaSweep, GeneratedGaragesWithParkedCars) {
#ifdef LANEPLAN_SANITIZED
  const std::uint64_t seeds[] = {3};  // 46 s a garage under ASan (test/CMakeLists.txt)
#else
  const std::uint64_t seeds[] = {0, 3, 7};
#endif
  for (const std::uint64_t seed : seeds) {
    GarageSpec spec;
    spec.seed = seed;
    spec.parked_fraction = 0.4;
    spec.parked_seed = seed + 1;
    const auto map = Map::build(generate_garage(spec));
    check_parking(*map, 0.95, "garage seed " + std::to_string(seed), true);
  }
}

// One parking area rotated by 30 degrees with a pillar in it, no occupancy grid:
// outside the area is obstacle, so the free region is the area shrunk by the
// robot radius (a staircase on the grid) minus the inflated pillar.
MapData rotated_map(bool pillar_everywhere = false) {
  const double t = kPi / 6, c = std::cos(t), s = std::sin(t);
  const auto rot = [&](double x, double y) {
    return Point2{10 + c * x - s * y, 5 + s * x + c * y};
  };
  MapData d;
  PolygonData lot{{rot(0, 0), rot(12, 0), rot(12, 5), rot(0, 5)}, {}};
  PolygonData pillar{{rot(5.6, 2.1), rot(6.4, 2.1), rot(6.4, 2.9), rot(5.6, 2.9)}, {}};
  if (pillar_everywhere)
    pillar = PolygonData{{rot(-1, -1), rot(13, -1), rot(13, 6), rot(-1, 6)}, {}};
  d.areas.push_back(test::area(AreaKind::kParking, "LOT", lot));
  d.areas.push_back(test::area(AreaKind::kObstacle, "PILLAR", pillar));
  return test::finish(std::move(d));
}

TEST(AreaSweep, RotatedAreaWithPillar) {
  const auto map = test::build(rotated_map());
  const AreaSweep a = detail::sweep_area(*map, 0, params(std::nullopt));
  const double ra = check_sweep(*map, 0, a, kW);
  const AreaSweep along = detail::sweep_area(*map, 0, params(kPi / 6));
  const double rl = check_sweep(*map, 0, along, kW);
  const AreaSweep zero = detail::sweep_area(*map, 0, params(0.0));
  const double rz = check_sweep(*map, 0, zero, kW);
  std::printf(
      "rotated: auto %.3f rad %d turns %zu cells %.4f; 30 deg %d turns %zu cells %.4f; "
      "0: %d turns %.4f\n",
      a.angle, a.turns, a.cells.size(), ra, along.turns, along.cells.size(), rl, zero.turns, rz);
  EXPECT_GE(ra, 0.95);
  EXPECT_GE(rl, 0.95);
  EXPECT_GE(rz, 0.95);
  EXPECT_LE(a.turns, zero.turns);
  // The pillar splits the region: more than one cell along the area.
  EXPECT_GE(along.cells.size(), 3u);
}

void expect_usage_error(const Map& map, std::size_t index, const SweepParams& p,
                        const std::string& part) {
  try {
    detail::sweep_area(map, index, p);
    ADD_FAILURE() << "no error for " << part;
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(AreaSweep, BadInput) {
  const Map& map = *demo_garage();
  std::size_t obstacle = 0;
  while (map.data().areas[obstacle].kind != AreaKind::kObstacle) ++obstacle;
  const std::size_t parking = parking_areas(map).front();
  const std::string id = map.data().areas[parking].id;
  expect_usage_error(map, obstacle, params(std::nullopt), map.data().areas[obstacle].id);
  expect_usage_error(map, obstacle, params(std::nullopt), "obstacle");
  expect_usage_error(map, map.data().areas.size(), params(std::nullopt),
                     std::to_string(map.data().areas.size()));
  for (const double w : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), 1e9})
    expect_usage_error(map, parking, params(std::nullopt, w), id);
  expect_usage_error(map, parking, params(std::nullopt, 0.0), "(0, 100]");
  // Wider than the area: both numbers in the message.
  expect_usage_error(map, parking, params(std::nullopt, 50.0), "50 m is larger than");
  const auto covered = test::build(rotated_map(true));
  expect_usage_error(*covered, 0, params(std::nullopt), "\"LOT\" has no free space");
  // An area without an id is named by its feature index.
  MapData unnamed = rotated_map(true);
  unnamed.areas[0].id.clear();
  expect_usage_error(*test::build(std::move(unnamed)), 0, params(std::nullopt),
                     "area #0 has no free space");
}

TEST(AreaSweep, MeasureCoverageOfNothing) {
  const Map& map = *demo_garage();
  const std::size_t parking = parking_areas(map).front();
  const detail::CoverageFigures none = detail::measure_coverage(map, parking, {}, kW);
  EXPECT_GT(none.cells, 0u);
  EXPECT_EQ(none.covered, 0u);
  EXPECT_EQ(none.ratio, 0.0);
  EXPECT_EQ(none.uncovered.size(), none.cells);
}

// Timing, printed only (no assertion: machines differ).
TEST(AreaSweep, TimePerArea) {
  const Map& map = *demo_garage();
  const std::vector<std::size_t> areas = parking_areas(map);
  for (const bool automatic : {true, false}) {
    const auto t0 = std::chrono::steady_clock::now();
    int turns = 0;
    for (const std::size_t i : areas)
      turns += detail::sweep_area(map, i,
                                  params(automatic ? std::nullopt : std::optional<double>(kPi / 2)))
                   .turns;
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s: %zu areas in %.1f ms (%.2f ms per area), %d turns in all\n",
                automatic ? "auto" : "angle pi/2", areas.size(), ms, ms / areas.size(), turns);
  }
}

}  // namespace
}  // namespace laneplan
