// A raster stored as 64 x 64-cell tiles, each either uniform (one value, no cell
// storage) or dense (its 4096 cells): memory follows the cells that differ, not
// the bounding box (docs/design.md §2.3). Plain C++, header-only.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace laneplan::detail {

inline constexpr int kTileShift = 6;
inline constexpr int kTileSize = 1 << kTileShift;
inline constexpr int kTileMask = kTileSize - 1;
inline constexpr std::size_t kTileCells = std::size_t{1} << (2 * kTileShift);

/// Tiles needed along a side of `cells` cells.
inline std::size_t tiles_along(std::uint64_t cells) {
  return static_cast<std::size_t>((cells + kTileMask) >> kTileShift);
}

template <typename T>
class TiledRaster {
 public:
  TiledRaster() = default;
  TiledRaster(int width, int height, T fill)
      : width_(std::max(0, width)),
        height_(std::max(0, height)),
        tiles_x_(tiles_along(static_cast<std::uint64_t>(width_))),
        data_(tiles_x_ * tiles_along(static_cast<std::uint64_t>(height_)), nullptr),
        fill_(data_.size(), fill) {}
  TiledRaster(const TiledRaster& o)
      : width_(o.width_),
        height_(o.height_),
        tiles_x_(o.tiles_x_),
        data_(o.data_.size(), nullptr),
        fill_(o.fill_) {
    for (std::size_t t = 0; t < data_.size(); ++t) {
      if (!o.data_[t]) continue;
      data_[t] = new T[kTileCells];
      std::copy_n(o.data_[t], kTileCells, data_[t]);
    }
  }
  TiledRaster(TiledRaster&& o) noexcept { swap(o); }
  TiledRaster& operator=(TiledRaster o) noexcept {
    swap(o);
    return *this;
  }
  ~TiledRaster() {
    for (T* p : data_) delete[] p;
  }

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t tiles_x() const { return tiles_x_; }
  std::size_t tiles_y() const { return tiles_x_ ? data_.size() / tiles_x_ : 0; }
  std::size_t tile_count() const { return data_.size(); }

  static std::size_t offset(int c, int r) {
    return (static_cast<std::size_t>(r & kTileMask) << kTileShift) |
           static_cast<std::size_t>(c & kTileMask);
  }
  std::size_t tile_of(int c, int r) const {
    return static_cast<std::size_t>(r >> kTileShift) * tiles_x_ +
           static_cast<std::size_t>(c >> kTileShift);
  }

  /// Cell (c, r), which must be in the grid.
  T get(int c, int r) const {
    const std::size_t t = tile_of(c, r);
    const T* p = data_[t];
    return p ? p[offset(c, r)] : fill_[t];
  }
  /// Materialises the cell's tile only when v differs from its uniform value.
  void set(int c, int r, T v) {
    const std::size_t t = tile_of(c, r);
    T* p = data_[t];
    if (!p) {
      if (fill_[t] == v) return;
      p = materialise(t);
    }
    p[offset(c, r)] = v;
  }
  /// Every cell holding `from` holds `to` afterwards.
  void replace(T from, T to) {
    for (std::size_t t = 0; t < data_.size(); ++t) {
      if (!data_[t]) {
        if (fill_[t] == from) fill_[t] = to;
        continue;
      }
      T* p = data_[t];
      for (std::size_t k = 0; k < kTileCells; ++k)
        if (p[k] == from) p[k] = to;
    }
  }
  /// Sets cells c0..c1 (inclusive, in the grid) of row r.
  void fill_row(int r, int c0, int c1, T v) {
    while (c0 <= c1) {
      const int end = std::min(c1, c0 | kTileMask);
      const std::size_t t = tile_of(c0, r);
      if (data_[t] || fill_[t] != v) {
        T* line = materialise(t) + offset(0, r);
        std::fill(line + (c0 & kTileMask), line + (end & kTileMask) + 1, v);
      }
      c0 = end + 1;
    }
  }

  bool dense(std::size_t t) const { return data_[t] != nullptr; }
  /// The uniform value of tile t (meaningless while it is dense).
  T fill(std::size_t t) const { return fill_[t]; }
  const T* tile(std::size_t t) const { return data_[t]; }
  /// Tile t's cells, allocated (from its uniform value) if it had none.
  T* materialise(std::size_t t) {
    if (!data_[t]) {
      data_[t] = new T[kTileCells];
      std::fill_n(data_[t], kTileCells, fill_[t]);
    }
    return data_[t];
  }
  /// Makes tile t uniform with value v, dropping its cells.
  void make_uniform(std::size_t t, T v) {
    delete[] data_[t];
    data_[t] = nullptr;
    fill_[t] = v;
  }
  /// The columns and rows of tile t that lie in the grid: [c0, c1) x [r0, r1).
  void tile_box(std::size_t t, int& c0, int& r0, int& c1, int& r1) const {
    c0 = static_cast<int>(t % tiles_x_) << kTileShift;
    r0 = static_cast<int>(t / tiles_x_) << kTileShift;
    c1 = std::min(width_, c0 + kTileSize);
    r1 = std::min(height_, r0 + kTileSize);
  }
  /// Dense tiles whose in-grid cells all hold one value become uniform.
  void collapse() {
    for (std::size_t t = 0; t < data_.size(); ++t)
      if (data_[t]) collapse_tile(t);
  }
  bool collapse_tile(std::size_t t) {
    const T* p = data_[t];
    int c0, r0, c1, r1;
    tile_box(t, c0, r0, c1, r1);
    const T v = p[0];
    for (int r = r0; r < r1; ++r) {
      const T* line = p + offset(0, r);
      for (int i = 0; i < c1 - c0; ++i)
        if (line[i] != v) return false;
    }
    make_uniform(t, v);
    return true;
  }

  /// Memory held: the tile index and the dense tiles' cells.
  std::size_t bytes() const {
    std::size_t n = data_.capacity() * sizeof(T*) + fill_.capacity() * sizeof(T);
    for (const T* p : data_)
      if (p) n += kTileCells * sizeof(T);
    return n;
  }
  std::size_t dense_tiles() const {
    return static_cast<std::size_t>(
        std::count_if(data_.begin(), data_.end(), [](const T* p) { return p != nullptr; }));
  }
  /// Per-tile cell pointers (null = uniform) and uniform values, for views.
  const T* const* tile_pointers() const { return data_.data(); }
  const T* fills() const { return fill_.data(); }

 private:
  void swap(TiledRaster& o) noexcept {
    std::swap(width_, o.width_);
    std::swap(height_, o.height_);
    std::swap(tiles_x_, o.tiles_x_);
    data_.swap(o.data_);
    fill_.swap(o.fill_);
  }
  int width_ = 0;
  int height_ = 0;
  std::size_t tiles_x_ = 0;
  std::vector<T*> data_;  ///< owned; null for a uniform tile
  std::vector<T> fill_;
};

}  // namespace laneplan::detail
