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
  std::call_once(m.grids_once, [&m] {
    m.grids =
        std::make_shared<const GridCache>(m.intersections, m.static_layer, *m.network, m.options);
  });
  return *m.grids;
}

const PotentialMap& GridCache::fallback_grid() const {
  std::call_once(fallback_once_, [&] {
    fallback_ = build_fallback_grid(static_layer_, network_, options_);
    fallback_components_ = label_components(fallback_);
  });
  return fallback_;
}

const std::vector<std::uint32_t>& GridCache::fallback_components() const {
  fallback_grid();
  return fallback_components_;
}

PotentialMap build_fallback_grid(const StaticLayer& static_layer, const RoadNetwork& network,
                                 const MapOptions& options) {
  const GridSpec& g = static_layer.grid();
  PotentialMap m;
  m.id = "fallback";
  m.width = g.width;
  m.height = g.height;
  m.resolution = g.resolution;
  m.origin = g.origin;
  m.combined.assign(static_layer.cells().size(), kLethal);
  const double sigma = options.potential_sigma;
  for (int br = 0; br < g.height; br += kFallbackBlock) {
    for (int bc = 0; bc < g.width; bc += kFallbackBlock) {
      const int c1 = std::min(bc + kFallbackBlock, g.width);
      const int r1 = std::min(br + kFallbackBlock, g.height);
      bool any_free = false;
      for (int r = br; r < r1 && !any_free; ++r)
        for (int c = bc; c < c1 && !any_free; ++c)
          any_free =
              static_layer.cell(static_cast<std::size_t>(r) * g.width + c) == StaticCell::kFree;
      if (!any_free) continue;  // only lethal cells: no distance query
      const Point2 centre{g.origin.x + 0.5 * (bc + c1) * g.resolution,
                          g.origin.y + 0.5 * (br + r1) * g.resolution};
      const double d = network.distance(centre);
      const std::uint16_t p =
          std::isfinite(d) ? quantised_potential(d * d, sigma) : kPotentialScale;
      for (int r = br; r < r1; ++r) {
        for (int c = bc; c < c1; ++c) {
          const std::size_t i = static_cast<std::size_t>(r) * g.width + c;
          if (static_layer.cell(i) == StaticCell::kFree) m.combined[i] = p;
        }
      }
    }
  }
  return m;
}

std::vector<std::uint32_t> label_components(const PotentialMap& map) {
  const std::size_t n = map.combined.size();
  const std::uint16_t* v = map.combined.data();
  std::vector<std::uint32_t> label(n, 0);
  std::vector<std::int32_t> stack;
  const int w = map.width;
  std::uint32_t next = 0;
  for (std::size_t start = 0; start < n; ++start) {
    if (label[start] != 0 || v[start] == kLethal) continue;
    label[start] = ++next;
    stack.push_back(static_cast<std::int32_t>(start));
    while (!stack.empty()) {
      const std::int32_t u = stack.back();
      stack.pop_back();
      const int c = u % w, r = u / w;
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          if (dr == 0 && dc == 0) continue;
          const int nc = c + dc, nr = r + dr;
          if (!map.in_bounds(nc, nr)) continue;
          const std::size_t x = map.index(nc, nr);
          if (label[x] != 0 || v[x] == kLethal) continue;
          if (dc != 0 && dr != 0 &&
              (v[map.index(nc, r)] == kLethal || v[map.index(c, nr)] == kLethal))
            continue;
          label[x] = next;
          stack.push_back(static_cast<std::int32_t>(x));
        }
      }
    }
  }
  return label;
}

}  // namespace laneplan::detail

namespace laneplan {

// A Map method defined here, with the cache it fills: the map stage below knows
// nothing of grids.
void Map::prepare_grids() const {
  const detail::GridCache& grids = detail::grids_of(*this);
  for (std::size_t i = 0; i < impl_->intersections.size(); ++i) grids.fields(i);
  grids.fallback_grid();
}

}  // namespace laneplan
