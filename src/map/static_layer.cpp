#include "map/static_layer.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <vector>

#include "core/geometry.hpp"
#include "core/grid_walk.hpp"
#include "core/tolerance.hpp"
#include "io/grid_limits.hpp"
#include "laneplan/error.hpp"
#include "map/lane_buckets.hpp"

namespace laneplan::detail {

namespace {

/// The byte a cell holds: the layer stores StaticCell values as bytes.
constexpr std::uint8_t byte(StaticCell c) { return static_cast<std::uint8_t>(c); }
constexpr std::uint8_t kFreeByte = byte(StaticCell::kFree);
constexpr std::uint8_t kObstacleByte = byte(StaticCell::kObstacle);
/// While the layer is built: a cell inside an obstacle polygon (not a StaticCell).
constexpr std::uint8_t kPolygonByte = 0xfe;
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

bool is_passable(AreaKind kind) { return kind != AreaKind::kObstacle; }

GridFrame grid_from_areas(const MapData& data, double resolution, double margin) {
  const io::limits::StaticGridEstimate e =
      io::limits::estimate_static_grid(data, resolution, margin);
  const std::string why = io::limits::static_grid_problem(e, resolution);
  if (!why.empty()) throw MapError(data.manifest_file, -1, "", why);
  GridFrame grid;
  grid.resolution = resolution;
  if (e.bounds.empty()) return grid;
  grid.origin = e.origin;
  grid.width = static_cast<int>(e.width);
  grid.height = static_cast<int>(e.height);
  return grid;
}

}  // namespace

/// The obstacle polygons' edges and a bucket grid over them, for the exact
/// tests. Edges of one polygon (outer ring and holes) are consecutive, so the
/// even-odd rule over them is the polygon's inside test.
struct StaticLayer::Obstacles {
  struct Edge {
    Point2 start, end;
  };
  double radius = 0.0;
  std::vector<Edge> edges;
  std::vector<std::size_t> polygon_of;  ///< per edge, its polygon's number
  std::vector<std::size_t> first_edge;  ///< per polygon, then the edge count
  LaneBuckets buckets;

  Obstacles(const MapData& data, double r) : radius(r), buckets(collect(data), 2.0) {}

  /// Fills edges and their polygons; returns the edges for the buckets.
  const std::vector<Edge>& collect(const MapData& data) {
    for (const AreaData& area : data.areas) {
      if (area.kind != AreaKind::kObstacle) continue;
      for (const PolygonData& poly : area.polygons) {
        const std::size_t number = first_edge.size();
        const auto add = [&](const Ring& ring) {
          for (std::size_t i = 0; i < ring.size(); ++i) {
            edges.push_back({ring[i], ring[(i + 1) % ring.size()]});
            polygon_of.push_back(number);
          }
        };
        first_edge.push_back(edges.size());
        add(poly.outer);
        for (const Ring& h : poly.holes) add(h);
      }
    }
    first_edge.push_back(edges.size());
    return edges;
  }

  /// p lies inside polygon k (its holes excluded).
  bool inside_polygon(std::size_t k, Point2 p) const {
    bool in = false;
    for (std::size_t e = first_edge[k]; e < first_edge[k + 1]; ++e)
      if (crosses_ray(p, edges[e].start, edges[e].end)) in = !in;
    return in;
  }
};

void StaticLayer::from_occupancy(const OccupancyData& occ) {
  if (static_cast<std::size_t>(occ.frame.width) * static_cast<std::size_t>(occ.frame.height) !=
      occ.cells.size()) {
    throw MapError(occ.file, -1, "", "occupancy grid size does not match its cells");
  }
  frame_ = occ.frame;
  cells_ = TiledRaster<std::uint8_t>(frame_.width, frame_.height, kObstacleByte);
  // Tile by tile, each collapsed at once: at most one dense tile too many is held.
  for (std::size_t t = 0; t < cells_.tile_count(); ++t) {
    int c0, r0, c1, r1;
    cells_.tile_box(t, c0, r0, c1, r1);
    std::uint8_t* tile = cells_.materialise(t);
    for (int r = r0; r < r1; ++r) {
      const std::int8_t* src = occ.cells.data() + frame_.index(0, r);
      std::uint8_t* line = tile + TiledRaster<std::uint8_t>::offset(0, r);
      // map_server values: 100 occupied, -1 unknown (an obstacle for us), anything
      // else below occupied_thresh, i.e. free.
      for (int c = c0; c < c1; ++c)
        line[c - c0] = (src[c] >= 100 || src[c] < 0) ? kObstacleByte : kFreeByte;
    }
    cells_.collapse_tile(t);
  }
}

StaticLayer StaticLayer::build(const MapData& data, const MapOptions& options) {
  StaticLayer layer;
  if (data.occupancy) {
    layer.from_occupancy(*data.occupancy);
  } else {
    // A margin keeps the inflated rim of the outermost areas on the grid.
    const double margin = options.robot_radius + 2 * options.grid_resolution;
    layer.frame_ = grid_from_areas(data, options.grid_resolution, margin);
    layer.cells_ =
        TiledRaster<std::uint8_t>(layer.frame_.width, layer.frame_.height, kObstacleByte);
    for (const AreaData& area : data.areas) {
      if (!is_passable(area.kind)) continue;
      for (const PolygonData& poly : area.polygons)
        fill_polygon(poly, layer.frame_, layer.cells_, kFreeByte);
    }
  }
  // The obstacle polygons' cells are filled first with a byte inflate() does not
  // stamp from: the image's cells and the outside of the passable areas (where no
  // polygon covers it) are inflated by centre distance, the polygons by their
  // squares' exact distance alone (a superset of what centre distance from their
  // cells gives), so that every cell only they make lethal is marked and points
  // and segments there are judged exactly (a wall drawn as a polygon round the
  // passable areas included).
  for (const AreaData& area : data.areas) {
    if (area.kind != AreaKind::kObstacle) continue;
    for (const PolygonData& poly : area.polygons)
      fill_polygon(poly, layer.frame_, layer.cells_, kPolygonByte);
  }
  layer.inflate(options.robot_radius);
  layer.cells_.replace(kPolygonByte, kObstacleByte);
  layer.keep_clear_of_obstacles(data, options.robot_radius);
  layer.cells_.collapse();
  layer.near_polygon_.collapse();
  return layer;
}

void StaticLayer::inflate(double radius) {
  const int w = frame_.width, h = frame_.height;
  if (w <= 0 || h <= 0 || radius <= 0) return;
  const double res = frame_.resolution;
  const int k = static_cast<int>(std::floor(radius / res + 1e-9));
  const double r2 = (radius / res) * (radius / res) + 1e-9;
  // Disc of cell offsets within the radius, as one half-width per row offset.
  std::vector<int> half(static_cast<std::size_t>(k) + 1);
  for (int dr = 0; dr <= k; ++dr) half[dr] = static_cast<int>(std::floor(std::sqrt(r2 - dr * dr)));
  TiledRaster<std::uint8_t>& cells = cells_;
  const auto obstacle = [&](int c, int r) {
    return c < 0 || r < 0 || c >= w || r >= h || cells.get(c, r) == kObstacleByte;
  };
  // Tiles that may hold free cells: only those can change.
  const auto may_free = [&](std::size_t t) { return cells.dense(t) || cells.fill(t) == kFreeByte; };
  const auto may_free_box = [&](int c0, int r0, int c1, int r1) {
    c0 = std::max(c0, 0), r0 = std::max(r0, 0), c1 = std::min(c1, w - 1), r1 = std::min(r1, h - 1);
    for (int tr = r0 >> kTileShift; tr <= r1 >> kTileShift && c0 <= c1; ++tr)
      for (int tc = c0 >> kTileShift; tc <= c1 >> kTileShift; ++tc)
        if (may_free(cells.tile_of(tc << kTileShift, tr << kTileShift))) return true;
    return false;
  };
  const auto stamp_row = [&](int r, int c0, int c1) {
    while (c0 <= c1) {
      const int end = std::min(c1, c0 | kTileMask);
      const std::size_t t = cells.tile_of(c0, r);
      if (may_free(t)) {
        std::uint8_t* line = cells.materialise(t) + TiledRaster<std::uint8_t>::offset(0, r);
        for (int cc = c0 & kTileMask; cc <= (end & kTileMask); ++cc)
          if (line[cc] == kFreeByte) line[cc] = byte(StaticCell::kInflated);
      }
      c0 = end + 1;
    }
  };
  const auto stamp = [&](int c, int r) {
    for (int dr = -k; dr <= k; ++dr) {
      const int rr = r + dr;
      if (rr < 0 || rr >= h) continue;
      const int hw = half[std::abs(dr)];
      stamp_row(rr, std::max(0, c - hw), std::min(w - 1, c + hw));
    }
  };
  // The nearest obstacle cell of a free cell always has a non-obstacle 4-neighbour,
  // so stamping from those boundary cells alone is exact.
  const auto stamp_if_boundary = [&](int c, int r) {
    if (!obstacle(c - 1, r) || !obstacle(c + 1, r) || !obstacle(c, r - 1) || !obstacle(c, r + 1))
      stamp(c, r);
  };
  for (std::size_t t = 0; t < cells.tile_count(); ++t) {
    int c0, r0, c1, r1;
    cells.tile_box(t, c0, r0, c1, r1);
    if (cells.dense(t)) {
      for (int r = r0; r < r1; ++r)
        for (int c = c0; c < c1; ++c)
          if (cells.get(c, r) == kObstacleByte) stamp_if_boundary(c, r);
    } else if (cells.fill(t) == kObstacleByte) {
      // A uniform obstacle tile: only its edge cells can touch anything else.
      if (may_free_box(c0 - 1, r0, c0 - 1, r1 - 1))
        for (int r = r0; r < r1; ++r) stamp_if_boundary(c0, r);
      if (may_free_box(c1, r0, c1, r1 - 1))
        for (int r = r0; r < r1; ++r) stamp_if_boundary(c1 - 1, r);
      if (may_free_box(c0, r0 - 1, c1 - 1, r0 - 1))
        for (int c = c0; c < c1; ++c) stamp_if_boundary(c, r0);
      if (may_free_box(c0, r1, c1 - 1, r1))
        for (int c = c0; c < c1; ++c) stamp_if_boundary(c, r1 - 1);
    }
  }
  // Outside the grid counts as obstacle: stamp from the virtual cells around it
  // that can reach a free cell.
  for (int c = -1; c <= w; ++c) {
    if (may_free_box(c - k, 0, c + k, k - 1)) stamp(c, -1);
    if (may_free_box(c - k, h - k, c + k, h - 1)) stamp(c, h);
  }
  for (int r = 0; r < h; ++r) {
    if (may_free_box(0, r - k, k - 1, r + k)) stamp(-1, r);
    if (may_free_box(w - k, r - k, w - 1, r + k)) stamp(w, r);
  }
}

void StaticLayer::keep_clear_of_obstacles(const MapData& data, double radius) {
  near_polygon_ = TiledRaster<std::uint8_t>(frame_.width, frame_.height, 0);
  obstacles_ = std::make_shared<const Obstacles>(data, radius);
  for (const AreaData& area : data.areas) {
    if (area.kind != AreaKind::kObstacle) continue;
    for (const PolygonData& poly : area.polygons)
      cells_near_edges(
          poly, frame_, radius, [&](int c, int r) { return cells_.get(c, r) == kFreeByte; },
          [&](int c, int r) {
            cells_.set(c, r, byte(StaticCell::kInflated));
            near_polygon_.set(c, r, 1);
          });
  }
}

bool StaticLayer::in_bounds(Point2 p) const {
  const double cx = (p.x - frame_.origin.x) / frame_.resolution;
  const double cy = (p.y - frame_.origin.y) / frame_.resolution;
  return cx >= 0 && cy >= 0 && cx < frame_.width && cy < frame_.height;
}

bool StaticLayer::cell_of(Point2 p, int& c, int& r) const {
  if (!in_bounds(p)) return false;
  // A point on a cell edge (within kCellEdgeTolerance) is in the cell above it,
  // as in the grids of grid/grid_search.cpp, whatever the frame rounds.
  const double res = frame_.resolution;
  c = cell_in_grid((p.x - frame_.origin.x) / res, res, frame_.width);
  r = cell_in_grid((p.y - frame_.origin.y) / res, res, frame_.height);
  return true;
}

StaticCell StaticLayer::at(Point2 p) const {
  int c = 0, r = 0;
  return cell_of(p, c, r) ? cell(c, r) : StaticCell::kObstacle;
}

bool StaticLayer::box_free(const Box2& box) const {
  const double res = frame_.resolution;
  const double c0 = std::floor((box.x0 - frame_.origin.x) / res);
  const double r0 = std::floor((box.y0 - frame_.origin.y) / res);
  const double c1 = std::floor((box.x1 - frame_.origin.x) / res);
  const double r1 = std::floor((box.y1 - frame_.origin.y) / res);
  // Comparisons are false for NaN: such boxes are not free.
  if (!(c0 >= 0 && r0 >= 0 && c1 < frame_.width && r1 < frame_.height)) return false;
  for (int r = static_cast<int>(r0); r <= static_cast<int>(r1); ++r)
    for (int c = static_cast<int>(c0); c <= static_cast<int>(c1); ++c)
      if (cells_.get(c, r) != kFreeByte) return false;
  return true;
}

bool StaticLayer::segment_free(Point2 a, Point2 b) const {
  // Every cell the closed segment touches must be free (core/grid_walk.hpp), or
  // marked for a polygon alone: then the exact distance decides.
  bool exact = false;
  const bool cells_ok = walk_segment(frame_, a, b, [&](int c, int r, double) {
    if (cells_.get(c, r) == kFreeByte) return true;
    if (near_polygon_.get(c, r) == 0) return false;
    exact = true;
    return true;
  });
  return cells_ok && (!exact || clear_of_obstacles(a, b));
}

StaticCell StaticLayer::at_point(Point2 p) const {
  int c = 0, r = 0;
  if (!cell_of(p, c, r)) return StaticCell::kObstacle;
  const StaticCell raw = cell(c, r);
  if (raw != StaticCell::kInflated || near_polygon_.get(c, r) == 0) return raw;
  return clear_of_obstacles(p, p) ? StaticCell::kFree : raw;
}

bool StaticLayer::clear_of_obstacles(Point2 a, Point2 b) const {
  if (!obstacles_) return true;
  const Obstacles& o = *obstacles_;
  // Wide enough that a polygon holding a or b has an edge in it: a and b lie in
  // cells whose squares keep the radius (free) or come within it of an edge.
  const double m = o.radius + 2 * frame_.resolution;
  const double x0 = std::min(a.x, b.x) - m, y0 = std::min(a.y, b.y) - m;
  const double x1 = std::max(a.x, b.x) + m, y1 = std::max(a.y, b.y) + m;
  const bool apart = o.buckets.for_each(x0, y0, x1, y1, [&](std::size_t k) {
    const Obstacles::Edge& e = o.edges[k];
    const double d2 = segment_segment_distance2(a, b, e.start, e.end);
    if (d2 == 0.0 && o.radius <= kLengthTolerance) return false;
    return !below(std::sqrt(d2), o.radius);
  });
  if (!apart) return false;
  // No edge comes near ab: it lies wholly inside a polygon or wholly outside.
  // The polygons seen last are remembered, so a polygon is rarely tested twice.
  std::size_t seen[4] = {kNone, kNone, kNone, kNone}, next = 0;
  return o.buckets.for_each(x0, y0, x1, y1, [&](std::size_t k) {
    const std::size_t poly = o.polygon_of[k];
    if (std::find(std::begin(seen), std::end(seen), poly) != std::end(seen)) return true;
    seen[next++ % 4] = poly;
    return !o.inside_polygon(poly, a);
  });
}

}  // namespace laneplan::detail
