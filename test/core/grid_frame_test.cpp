// GridFrame: cell numbering, bounds and centres, near the origin, at negative
// origins and 2e7 m out (UTM northings), and agreeing with the grids' own cell
// lookup (grid/grid_search.hpp cell_of, the 1e-9 m edge policy).
#include "laneplan/grid_frame.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "grid/grid_search.hpp"
#include "map/potential_map_access.hpp"

namespace laneplan {
namespace {

// Near 0, negative, far out (2e7 m: a UTM northing), and a coarse grid far out.
const GridFrame kFrames[] = {
    {7, 5, 0.05, {0.0, 0.0}},
    {9, 4, 0.05, {-12.5, -3.25}},
    {6, 8, 0.05, {2e7, -2e7}},
    {5, 3, 0.5, {-2e7, 4.0e6}},
};

TEST(GridFrame, DefaultHasNoCells) {
  const GridFrame f;
  EXPECT_EQ(f.width, 0);
  EXPECT_EQ(f.height, 0);
  EXPECT_EQ(f.resolution, 0.05);
  EXPECT_EQ(f.origin, (Point2{0.0, 0.0}));
  EXPECT_EQ(f.cell_count(), 0u);
  EXPECT_FALSE(f.in_bounds(0, 0));
}

TEST(GridFrame, CellCountIsZeroUnlessBothSidesArePositive) {
  EXPECT_EQ((GridFrame{3, 4, 0.1, {}}).cell_count(), 12u);
  EXPECT_EQ((GridFrame{0, 4, 0.1, {}}).cell_count(), 0u);
  EXPECT_EQ((GridFrame{3, 0, 0.1, {}}).cell_count(), 0u);
  EXPECT_EQ((GridFrame{-3, -4, 0.1, {}}).cell_count(), 0u);
  EXPECT_EQ((GridFrame{-3, 4, 0.1, {}}).cell_count(), 0u);
  // Beyond 2^31 cells the count does not overflow.
  EXPECT_EQ((GridFrame{70000, 70000, 0.05, {}}).cell_count(), std::size_t{70000} * 70000);
}

TEST(GridFrame, InBoundsIsTheHalfOpenBox) {
  const GridFrame f{4, 3, 0.05, {1.0, 2.0}};
  EXPECT_TRUE(f.in_bounds(0, 0));
  EXPECT_TRUE(f.in_bounds(3, 2));
  EXPECT_FALSE(f.in_bounds(4, 0));
  EXPECT_FALSE(f.in_bounds(0, 3));
  EXPECT_FALSE(f.in_bounds(-1, 0));
  EXPECT_FALSE(f.in_bounds(0, -1));
}

TEST(GridFrame, IndexIsRowMajorBottomRowFirst) {
  for (const GridFrame& f : kFrames) {
    std::vector<int> seen(f.cell_count(), 0);
    for (int r = 0; r < f.height; ++r)
      for (int c = 0; c < f.width; ++c) {
        const std::size_t i = f.index(c, r);
        ASSERT_EQ(i, static_cast<std::size_t>(r) * f.width + c);
        ASSERT_LT(i, f.cell_count());
        ++seen[i];
      }
    for (int n : seen) EXPECT_EQ(n, 1);
    EXPECT_EQ(f.index(0, 0), 0u);  // the bottom-left cell first
    EXPECT_EQ(f.index(f.width - 1, f.height - 1), f.cell_count() - 1);
  }
}

TEST(GridFrame, CellCentresLieInTheirCellsHalfACellFromTheCorner) {
  for (const GridFrame& f : kFrames) {
    // Rounding of a coordinate of this size (an ulp at 2e7 m is 3.7e-9 m).
    const double far = std::max(std::abs(f.origin.x), std::abs(f.origin.y)) + 1.0;
    const double tol = 8 * (std::nextafter(far, 2 * far) - far);
    for (int r = 0; r < f.height; ++r)
      for (int c = 0; c < f.width; ++c) {
        const Point2 p = f.cell_centre(c, r);
        const double x0 = f.origin.x + c * f.resolution, y0 = f.origin.y + r * f.resolution;
        ASSERT_NEAR(p.x - x0, 0.5 * f.resolution, tol) << c << "," << r;
        ASSERT_NEAR(p.y - y0, 0.5 * f.resolution, tol) << c << "," << r;
        // Back to the same cell by plain flooring: far from any edge.
        ASSERT_EQ(static_cast<int>(std::floor((p.x - f.origin.x) / f.resolution)), c);
        ASSERT_EQ(static_cast<int>(std::floor((p.y - f.origin.y) / f.resolution)), r);
        if (c > 0) {
          ASSERT_NEAR(p.x - f.cell_centre(c - 1, r).x, f.resolution, tol);
        }
        if (r > 0) {
          ASSERT_NEAR(p.y - f.cell_centre(c, r - 1).y, f.resolution, tol);
        }
      }
    // Row 0 is the bottom row: y grows with r, x with c.
    EXPECT_LT(f.cell_centre(0, 0).y, f.cell_centre(0, 1).y);
    EXPECT_LT(f.cell_centre(0, 0).x, f.cell_centre(1, 0).x);
  }
}

// The grids' point lookup (with its edge tolerance) finds every centre in its own
// cell, and the cell's index is the frame's, on both kinds of grid.
TEST(GridFrame, AgreesWithTheGridsCellLookup) {
  for (const GridFrame& f : kFrames) {
    PotentialMap dense = detail::PotentialMapAccess::make(0, "x", f);
    detail::PotentialMapAccess::combined(dense).assign(f.cell_count(), 0);
    detail::TiledGrid tiled;
    tiled.frame = f;
    tiled.combined = detail::TiledRaster<std::uint16_t>(f.width, f.height, 0);
    ASSERT_EQ(detail::frame_of(dense), f);
    ASSERT_EQ(detail::frame_of(tiled), f);
    for (int r = 0; r < f.height; ++r)
      for (int c = 0; c < f.width; ++c) {
        const auto i = static_cast<std::int32_t>(f.index(c, r));
        ASSERT_EQ(detail::cell_of(dense, f.cell_centre(c, r)), i) << c << "," << r;
        ASSERT_EQ(detail::cell_of(tiled, f.cell_centre(c, r)), i) << c << "," << r;
      }
    // Off the grid: outside on every side.
    const Point2 lo = f.cell_centre(-1, -1), hi = f.cell_centre(f.width, f.height);
    EXPECT_EQ(detail::cell_of(dense, lo), -1);
    EXPECT_EQ(detail::cell_of(dense, hi), -1);
    EXPECT_EQ(detail::cell_of(tiled, {lo.x, f.cell_centre(0, 0).y}), -1);
    EXPECT_EQ(detail::cell_of(tiled, {f.cell_centre(0, 0).x, hi.y}), -1);
  }
}

TEST(GridFrame, Equality) {
  const GridFrame a{3, 4, 0.1, {1.0, 2.0}};
  EXPECT_EQ(a, (GridFrame{3, 4, 0.1, {1.0, 2.0}}));
  EXPECT_NE(a, (GridFrame{4, 4, 0.1, {1.0, 2.0}}));
  EXPECT_NE(a, (GridFrame{3, 5, 0.1, {1.0, 2.0}}));
  EXPECT_NE(a, (GridFrame{3, 4, 0.2, {1.0, 2.0}}));
  EXPECT_NE(a, (GridFrame{3, 4, 0.1, {1.0, 2.5}}));
}

}  // namespace
}  // namespace laneplan
