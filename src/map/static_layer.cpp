#include "map/static_layer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/grid_walk.hpp"
#include "io/limits.hpp"
#include "laneplan/error.hpp"

namespace laneplan::detail {

namespace {

/// The byte a cell holds: the layer stores StaticCell values as bytes.
constexpr std::uint8_t byte(StaticCell c) { return static_cast<std::uint8_t>(c); }

bool is_passable(AreaKind kind) { return kind != AreaKind::kObstacle; }

GridSpec grid_from_areas(const MapData& data, double resolution, double margin) {
  Bounds2 b;
  for (const AreaData& area : data.areas)
    for (const PolygonData& poly : area.polygons)
      for (const Point2& p : poly.outer) b.extend(p);
  for (const LaneData& lane : data.lanes)
    for (const Point2& p : lane.points) b.extend(p);
  GridSpec grid;
  grid.resolution = resolution;
  if (b.empty()) return grid;
  grid.origin = {b.min_x - margin, b.min_y - margin};
  const double w = std::ceil((b.max_x - b.min_x + 2 * margin) / resolution);
  const double h = std::ceil((b.max_y - b.min_y + 2 * margin) / resolution);
  if (w * h > static_cast<double>(io::limits::kMaxRasterCells)) {
    std::ostringstream out;
    out << "map of " << (b.max_x - b.min_x) << " m x " << (b.max_y - b.min_y) << " m needs " << w
        << " x " << h << " cells at grid_resolution " << resolution << " m; more than "
        << io::limits::power_text(io::limits::kMaxRasterCells) << " cells";
    throw MapError(data.manifest_file, -1, "", out.str());
  }
  grid.width = std::max(1, static_cast<int>(w));
  grid.height = std::max(1, static_cast<int>(h));
  return grid;
}

}  // namespace

StaticLayer StaticLayer::build(const MapData& data, const MapOptions& options) {
  StaticLayer layer;
  if (data.occupancy) {
    const OccupancyData& occ = *data.occupancy;
    if (static_cast<std::size_t>(occ.width) * static_cast<std::size_t>(occ.height) !=
        occ.cells.size()) {
      throw MapError(occ.file, -1, "", "occupancy grid size does not match its cells");
    }
    layer.grid_ = {occ.width, occ.height, occ.resolution, occ.origin};
    layer.cells_.resize(occ.cells.size());
    for (std::size_t i = 0; i < occ.cells.size(); ++i) {
      // map_server values: 100 occupied, -1 unknown (an obstacle for us), anything
      // else below occupied_thresh, i.e. free.
      layer.cells_[i] = (occ.cells[i] >= 100 || occ.cells[i] < 0) ? byte(StaticCell::kObstacle)
                                                                  : byte(StaticCell::kFree);
    }
  } else {
    // A margin keeps the inflated rim of the outermost areas on the grid.
    const double margin = options.robot_radius + 2 * options.grid_resolution;
    layer.grid_ = grid_from_areas(data, options.grid_resolution, margin);
    layer.cells_.assign(static_cast<std::size_t>(layer.grid_.width) * layer.grid_.height,
                        byte(StaticCell::kObstacle));
    for (const AreaData& area : data.areas) {
      if (!is_passable(area.kind)) continue;
      for (const PolygonData& poly : area.polygons)
        fill_polygon(poly, layer.grid_, layer.cells_, byte(StaticCell::kFree));
    }
  }
  for (const AreaData& area : data.areas) {
    if (area.kind != AreaKind::kObstacle) continue;
    for (const PolygonData& poly : area.polygons)
      fill_polygon(poly, layer.grid_, layer.cells_, byte(StaticCell::kObstacle));
  }
  layer.inflate(options.robot_radius);
  return layer;
}

void StaticLayer::inflate(double radius) {
  const int w = grid_.width, h = grid_.height;
  if (w <= 0 || h <= 0 || radius <= 0) return;
  const double res = grid_.resolution;
  const int k = static_cast<int>(std::floor(radius / res + 1e-9));
  const double r2 = (radius / res) * (radius / res) + 1e-9;
  // Disc of cell offsets within the radius, as one half-width per row offset.
  std::vector<int> half(static_cast<std::size_t>(k) + 1);
  for (int dr = 0; dr <= k; ++dr) half[dr] = static_cast<int>(std::floor(std::sqrt(r2 - dr * dr)));
  // The nearest obstacle cell of a free cell always has a non-obstacle 4-neighbour,
  // so stamping from those boundary cells alone is exact.
  auto obstacle = [&](int c, int r) {
    return c < 0 || r < 0 || c >= w || r >= h ||
           cells_[static_cast<std::size_t>(r) * w + c] == byte(StaticCell::kObstacle);
  };
  auto stamp = [&](int c, int r) {
    for (int dr = -k; dr <= k; ++dr) {
      const int rr = r + dr;
      if (rr < 0 || rr >= h) continue;
      const int hw = half[std::abs(dr)];
      const int c0 = std::max(0, c - hw), c1 = std::min(w - 1, c + hw);
      std::uint8_t* line = cells_.data() + static_cast<std::size_t>(rr) * w;
      for (int cc = c0; cc <= c1; ++cc)
        if (line[cc] == byte(StaticCell::kFree)) line[cc] = byte(StaticCell::kInflated);
    }
  };
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      if (cells_[static_cast<std::size_t>(r) * w + c] != byte(StaticCell::kObstacle)) continue;
      if (obstacle(c - 1, r) && obstacle(c + 1, r) && obstacle(c, r - 1) && obstacle(c, r + 1))
        continue;
      stamp(c, r);
    }
  }
  // Outside the grid counts as obstacle: stamp from the virtual cells around it.
  for (int c = -1; c <= w; ++c) {
    stamp(c, -1);
    stamp(c, h);
  }
  for (int r = 0; r < h; ++r) {
    stamp(-1, r);
    stamp(w, r);
  }
}

bool StaticLayer::in_bounds(Point2 p) const {
  const double cx = (p.x - grid_.origin.x) / grid_.resolution;
  const double cy = (p.y - grid_.origin.y) / grid_.resolution;
  return cx >= 0 && cy >= 0 && cx < grid_.width && cy < grid_.height;
}

StaticCell StaticLayer::at(Point2 p) const {
  if (!in_bounds(p)) return StaticCell::kObstacle;
  const int c = static_cast<int>((p.x - grid_.origin.x) / grid_.resolution);
  const int r = static_cast<int>((p.y - grid_.origin.y) / grid_.resolution);
  return static_cast<StaticCell>(cells_[static_cast<std::size_t>(r) * grid_.width + c]);
}

bool StaticLayer::segment_free(Point2 a, Point2 b) const {
  // Every cell the closed segment touches must be free (core/grid_walk.hpp).
  return walk_segment(
      grid_.width, grid_.height, grid_.origin, grid_.resolution, a, b, [&](int c, int r, double) {
        return cells_[static_cast<std::size_t>(r) * grid_.width + c] == byte(StaticCell::kFree);
      });
}

}  // namespace laneplan::detail
