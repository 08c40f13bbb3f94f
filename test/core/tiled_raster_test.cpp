// TiledRaster against a plain dense vector on random writes, row fills and
// collapses, on grids that are not multiples of the tile size.
#include "core/tiled_raster.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

namespace laneplan::detail {
namespace {

template <typename T>
void expect_same(const TiledRaster<T>& t, const std::vector<T>& oracle, int w, int h) {
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      ASSERT_EQ(t.get(c, r), oracle[static_cast<std::size_t>(r) * w + c]) << c << "," << r;
}

template <typename T>
void random_writes(int w, int h, std::uint32_t seed) {
  std::mt19937 rng(seed);
  TiledRaster<T> t(w, h, T{7});
  std::vector<T> oracle(static_cast<std::size_t>(w) * h, T{7});
  EXPECT_EQ(t.dense_tiles(), 0u);
  std::uniform_int_distribution<int> uc(0, w - 1), ur(0, h - 1), uv(6, 9);
  for (int round = 0; round < 4; ++round) {
    for (int k = 0; k < 300; ++k) {
      const int c = uc(rng), r = ur(rng);
      const T v = static_cast<T>(uv(rng));
      t.set(c, r, v);
      oracle[static_cast<std::size_t>(r) * w + c] = v;
    }
    for (int k = 0; k < 20; ++k) {
      int c0 = uc(rng), c1 = uc(rng);
      if (c0 > c1) std::swap(c0, c1);
      const int r = ur(rng);
      const T v = static_cast<T>(uv(rng));
      t.fill_row(r, c0, c1, v);
      for (int c = c0; c <= c1; ++c) oracle[static_cast<std::size_t>(r) * w + c] = v;
    }
    expect_same(t, oracle, w, h);
    if (round == 2) {
      // Rows of one value across the whole grid: most tiles become uniform.
      for (int r = 0; r < h; ++r) t.fill_row(r, 0, w - 1, T{8});
      std::fill(oracle.begin(), oracle.end(), T{8});
    }
    t.collapse();
    expect_same(t, oracle, w, h);
    const TiledRaster<T> copy = t;
    expect_same(copy, oracle, w, h);
    EXPECT_EQ(copy.bytes(), t.bytes());
  }
}

TEST(TiledRaster, MatchesADenseVectorOnRandomWrites) {
  random_writes<std::uint8_t>(200, 131, 1);
  random_writes<std::uint16_t>(64, 64, 2);
  random_writes<std::uint32_t>(65, 3, 3);
  random_writes<std::uint8_t>(1, 1, 4);
  random_writes<std::uint8_t>(1, 300, 5);
}

TEST(TiledRaster, UniformTilesHoldNoCells) {
  TiledRaster<std::uint8_t> t(1000, 1000, 2);
  const std::size_t empty = t.bytes();
  EXPECT_EQ(t.tile_count(), 16u * 16u);
  EXPECT_LT(empty, 4096u);
  t.set(5, 5, 2);  // the uniform value: nothing to store
  EXPECT_EQ(t.bytes(), empty);
  t.set(999, 999, 0);  // the last, partial tile
  EXPECT_EQ(t.bytes(), empty + kTileCells);
  EXPECT_EQ(t.get(999, 999), 0);
  EXPECT_EQ(t.get(998, 999), 2);
  t.set(999, 999, 2);
  t.collapse();
  EXPECT_EQ(t.bytes(), empty);
  // A partial tile collapses on its in-grid cells alone.
  t.fill_row(999, 960, 999, 1);
  for (int r = 960; r < 1000; ++r) t.fill_row(r, 960, 999, 1);
  t.collapse();
  EXPECT_EQ(t.bytes(), empty);
  EXPECT_EQ(t.get(970, 970), 1);
}

TEST(TiledRaster, OneByOneAndEmptyGrids) {
  TiledRaster<std::uint16_t> one(1, 1, 3);
  EXPECT_EQ(one.tile_count(), 1u);
  one.set(0, 0, 4);
  EXPECT_EQ(one.get(0, 0), 4);
  one.collapse();
  EXPECT_FALSE(one.dense(0));
  EXPECT_EQ(one.get(0, 0), 4);
  const TiledRaster<std::uint16_t> none(0, 0, 0);
  EXPECT_EQ(none.tile_count(), 0u);
}

}  // namespace
}  // namespace laneplan::detail
