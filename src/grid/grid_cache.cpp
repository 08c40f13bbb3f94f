#include "grid/grid_cache.hpp"

#include <algorithm>
#include <cmath>

#include "grid/grid_search.hpp"
#include "map/potential_map.hpp"

namespace laneplan::detail {

GridCache::GridCache(const std::vector<Intersection>& intersections,
                     const StaticLayer& static_layer, const RoadNetwork& network,
                     const MapOptions& options)
    : intersections_(intersections),
      static_layer_(static_layer),
      network_(network),
      options_(options),
      field_once_(new std::once_flag[intersections.size()]),
      fields_(intersections.size()) {}

const IntersectionFields& GridCache::fields(std::size_t i) const {
  std::call_once(field_once_[i], [&] {
    IntersectionFields& out = fields_[i];
    const IntersectionCrossings& ic = intersections_[i].crossings;
    const PotentialMap* pm = intersections_[i].potential;
    GridSearchOptions gopt;
    gopt.weight = options_.potential_weight;
    out.fields.resize(ic.crossings.size());
    for (std::size_t k = 0; k < ic.crossings.size(); ++k) {
      const BoundaryCrossing& c = ic.crossings[k];
      CrossingField& f = out.fields[k];
      if (!pm) continue;
      f.cell = cell_of(*pm, c.point);
      // Crossings of closed or blocked lanes are never travelled: no field.
      if (f.cell >= 0 && c.usable) f.cost = grid_field32(*pm, f.cell, gopt);
    }
  });
  return fields_[i];
}

const GridCache& grids_of(const Map& map) {
  const MapImpl& m = impl_of(map);
  std::call_once(m.cache_once, [&m] {
    m.cache =
        std::make_shared<const GridCache>(m.intersections, m.static_layer, *m.network, m.options);
  });
  // The slot holds nothing but a GridCache: this function alone fills it.
  return *static_cast<const GridCache*>(m.cache.get());
}

const TiledGrid& GridCache::fallback_grid() const {
  std::call_once(fallback_once_, [&] {
    fallback_ = build_fallback_grid(static_layer_, network_, options_);
    fallback_components_ = label_components(fallback_);
  });
  return fallback_;
}

const TiledRaster<std::uint32_t>& GridCache::fallback_components() const {
  fallback_grid();
  return fallback_components_;
}

namespace {

/// Fills the fallback grid's blocks inside tile t of the static layer.
void fill_fallback_tile(const StaticLayer& static_layer, const RoadNetwork& network, double sigma,
                        std::size_t t, TiledGrid& m) {
  const TiledRaster<std::uint8_t>& cells = static_layer.cells();
  const auto free = [&](int c, int r) { return static_layer.cell(c, r) == StaticCell::kFree; };
  int c0, r0, c1, r1;
  cells.tile_box(t, c0, r0, c1, r1);
  for (int br = r0; br < r1; br += kFallbackBlock) {
    for (int bc = c0; bc < c1; bc += kFallbackBlock) {
      const int bc1 = std::min(bc + kFallbackBlock, m.frame.width);
      const int br1 = std::min(br + kFallbackBlock, m.frame.height);
      bool any_free = false;
      for (int r = br; r < br1 && !any_free; ++r)
        for (int c = bc; c < bc1 && !any_free; ++c) any_free = free(c, r);
      if (!any_free) continue;  // only lethal cells: no distance query
      const Point2 centre{m.frame.origin.x + 0.5 * (bc + bc1) * m.frame.resolution,
                          m.frame.origin.y + 0.5 * (br + br1) * m.frame.resolution};
      const double d = network.distance(centre);
      const std::uint16_t p =
          std::isfinite(d) ? quantised_potential(d * d, sigma) : kPotentialScale;
      for (int r = br; r < br1; ++r)
        for (int c = bc; c < bc1; ++c)
          if (free(c, r)) m.combined.set(c, r, p);
    }
  }
}

}  // namespace

TiledGrid build_fallback_grid(const StaticLayer& static_layer, const RoadNetwork& network,
                              const MapOptions& options) {
  const GridFrame& g = static_layer.frame();
  TiledGrid m;
  m.id = "fallback";
  m.frame = g;
  m.combined = TiledRaster<std::uint16_t>(g.width, g.height, kLethal);
  const TiledRaster<std::uint8_t>& cells = static_layer.cells();
  // The tiles share the static layer's: one without a free cell stays uniform kLethal.
  for (std::size_t t = 0; t < cells.tile_count(); ++t)
    if (cells.dense(t) || cells.fill(t) == static_cast<std::uint8_t>(StaticCell::kFree))
      fill_fallback_tile(static_layer, network, options.potential_sigma, t, m);
  return m;
}

TiledRaster<std::uint32_t> label_components(const TiledGrid& grid) {
  const TiledRaster<std::uint16_t>& v = grid.combined;
  const GridFrame& f = grid.frame;
  const int w = f.width, h = f.height;
  TiledRaster<std::uint32_t> label(w, h, 0);
  std::vector<std::int32_t> stack;
  std::uint32_t next = 0;
  const auto open = [&](int c, int r) { return label.get(c, r) == 0 && v.get(c, r) != kLethal; };
  for (int r0 = 0; r0 < h; ++r0) {
    for (int c0 = 0; c0 < w; ++c0) {
      const std::size_t t = v.tile_of(c0, r0);
      if (!v.dense(t) && v.fill(t) == kLethal) {
        c0 |= kTileMask;  // a lethal tile's row: skip it
        continue;
      }
      if (!open(c0, r0)) continue;
      label.set(c0, r0, ++next);
      stack.push_back(static_cast<std::int32_t>(f.index(c0, r0)));
      while (!stack.empty()) {
        const std::int32_t u = stack.back();
        stack.pop_back();
        const int c = u % w, r = u / w;
        for (int dr = -1; dr <= 1; ++dr) {
          for (int dc = -1; dc <= 1; ++dc) {
            if (dr == 0 && dc == 0) continue;
            const int nc = c + dc, nr = r + dr;
            if (!f.in_bounds(nc, nr) || !open(nc, nr)) continue;
            if (dc != 0 && dr != 0 && (v.get(nc, r) == kLethal || v.get(c, nr) == kLethal))
              continue;
            label.set(nc, nr, next);
            stack.push_back(static_cast<std::int32_t>(f.index(nc, nr)));
          }
        }
      }
    }
  }
  label.collapse();
  return label;
}

}  // namespace laneplan::detail
