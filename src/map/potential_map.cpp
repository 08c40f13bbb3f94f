#include "map/potential_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/tolerance.hpp"
#include "io/limits.hpp"
#include "laneplan/error.hpp"
#include "map/lane_buckets.hpp"
#include "map/potential_map_access.hpp"

namespace laneplan::detail {

namespace {

/// Eq. (4) saturates: for d >= 6 sigma, p0 exp(-18) ~ 1.5e-8 p0 is far below one
/// quantisation step (p0 / 65534), so such cells read kPotentialScale exactly and
/// only lanes within 6 sigma of the grid can change a cell.
constexpr double kSaturationSigmas = 6.0;

/// A lane segment as the per-cell loop wants it: start, direction, 1 / |dir|^2.
struct Segment {
  double ax, ay, dx, dy, inv_len2;
};

/// Squared distance from (px, py) to the segment, with the foot clamped the way
/// RoadNetwork::distance_to does, so both agree up to rounding (far below one
/// quantisation step).
inline double distance2(const Segment& s, double px, double py) {
  double t = s.inv_len2 > 0 ? ((px - s.ax) * s.dx + (py - s.ay) * s.dy) * s.inv_len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double fx = px - (s.ax + t * s.dx), fy = py - (s.ay + t * s.dy);
  return fx * fx + fy * fy;
}

/// Squared gap between two axis-aligned boxes: a lower bound of the squared distance
/// between any point of one and any point of the other.
inline double box_gap2(double ax0, double ay0, double ax1, double ay1, double bx0, double by0,
                       double bx1, double by1) {
  const double gx = std::max({0.0, bx0 - ax1, ax0 - bx1});
  const double gy = std::max({0.0, by0 - ay1, ay0 - by1});
  return gx * gx + gy * gy;
}

/// Cells per tile side of the distance pruning.
constexpr int kTile = 16;

/// Eq. (4) on every passable cell, exact: the grid is cut into kTile x kTile tiles; per tile
/// U = min over segments of the largest distance from a tile corner to the segment
/// (distance to a segment is convex, so its maximum over the tile is at a corner)
/// bounds the nearest distance of every cell centre in it, and a segment whose
/// bounding box is farther than min(U, 6 sigma) from the tile cannot be the nearest
/// one (or is saturated). Most cells then test one to three segments.
void fill_semantic_layer(const GridFrame& f, const std::vector<Segment>& near,
                         const std::vector<std::uint8_t>& passable, double sigma, double reach,
                         std::vector<std::uint16_t>& semantic_layer) {
  const double reach2 = reach * reach;
  std::vector<Segment> kept;
  kept.reserve(near.size());
  for (int tr = 0; tr < f.height; tr += kTile) {
    for (int tc = 0; tc < f.width; tc += kTile) {
      const int c_end = std::min(tc + kTile, f.width), r_end = std::min(tr + kTile, f.height);
      const Point2 lo = f.cell_centre(tc, tr), hi = f.cell_centre(c_end - 1, r_end - 1);
      double upper2 = std::numeric_limits<double>::infinity();
      for (const Segment& s : near) {
        const double worst = std::max({distance2(s, lo.x, lo.y), distance2(s, hi.x, lo.y),
                                       distance2(s, lo.x, hi.y), distance2(s, hi.x, hi.y)});
        upper2 = std::min(upper2, worst);
      }
      // The slack only keeps more segments: rounding in U cannot drop the nearest.
      const double bound2 = std::min(upper2, reach2) * (1 + 1e-9) + 1e-12;
      kept.clear();
      for (const Segment& s : near) {
        if (box_gap2(std::min(s.ax, s.ax + s.dx), std::min(s.ay, s.ay + s.dy),
                     std::max(s.ax, s.ax + s.dx), std::max(s.ay, s.ay + s.dy), lo.x, lo.y, hi.x,
                     hi.y) <= bound2)
          kept.push_back(s);
      }
      for (int r = tr; r < r_end; ++r) {
        const double py = f.origin.y + (r + 0.5) * f.resolution;
        for (int c = tc; c < c_end; ++c) {
          const std::size_t i = f.index(c, r);
          if (!passable[i]) continue;  // stays 0: outside every passable area
          const double px = f.origin.x + (c + 0.5) * f.resolution;
          double best = std::numeric_limits<double>::infinity();
          for (const Segment& s : kept) best = std::min(best, distance2(s, px, py));
          semantic_layer[i] = best >= reach2 ? kPotentialScale : quantised_potential(best, sigma);
        }
      }
    }
  }
}

/// An edge of a passable area's ring.
struct Edge {
  double x0, y0, x1, y1;
};

/// The ring edges of the passable areas whose polygons' boxes meet the grid.
std::vector<Edge> edges_near(const MapData& data, const GridFrame& f) {
  std::vector<Edge> out;
  const double gx1 = f.origin.x + f.width * f.resolution,
               gy1 = f.origin.y + f.height * f.resolution;
  for (const AreaData& a : data.areas) {
    if (a.kind == AreaKind::kObstacle) continue;
    for (const PolygonData& poly : a.polygons) {
      Bounds2 b;
      for (const Point2& p : poly.outer) b.extend(p);
      if (b.empty() || b.max_x < f.origin.x || b.min_x > gx1 || b.max_y < f.origin.y ||
          b.min_y > gy1)
        continue;
      const auto add = [&out](const Ring& ring) {
        for (std::size_t i = 0; i < ring.size(); ++i) {
          const Point2& p = ring[i];
          const Point2& q = ring[(i + 1) % ring.size()];
          out.push_back({p.x, p.y, q.x, q.y});
        }
      };
      add(poly.outer);
      for (const Ring& h : poly.holes) add(h);
    }
  }
  return out;
}

/// passable[i] = SemanticMap::locate_all(centre of cell i) is non-empty, with few
/// calls: along a row, membership in every polygon is constant between two edge
/// crossings, so one call per run of cells between crossings is exact; cells within
/// kTol of a crossing (or rows along a horizontal edge) ask locate_all themselves.
void fill_passable_mask(const GridFrame& f, const SemanticMap& semantic,
                        const std::vector<Edge>& edges, std::vector<std::uint8_t>& passable) {
  constexpr double kTol = kLengthTolerance;  // far above the rounding of a crossing
  passable.assign(static_cast<std::size_t>(f.width) * f.height, 0);
  std::vector<double> xs;
  for (int r = 0; r < f.height; ++r) {
    const double py = f.origin.y + (r + 0.5) * f.resolution;
    xs.clear();
    bool probe_all = false;
    for (const Edge& e : edges) {
      if (py < std::min(e.y0, e.y1) - kTol || py > std::max(e.y0, e.y1) + kTol) continue;
      if (std::abs(e.y1 - e.y0) < kTol) {
        probe_all = true;  // the row runs along (or next to) a horizontal edge
        continue;
      }
      xs.push_back(e.x0 + (py - e.y0) * (e.x1 - e.x0) / (e.y1 - e.y0));
    }
    std::sort(xs.begin(), xs.end());
    std::size_t k = 0;  // crossings left of the current centre (by more than kTol)
    auto run = static_cast<std::size_t>(-1);
    std::uint8_t state = 0;
    for (int c = 0; c < f.width; ++c) {
      const Point2 p = f.cell_centre(c, r);
      while (k < xs.size() && xs[k] < p.x - kTol) ++k;
      const bool on_edge = probe_all || (k < xs.size() && xs[k] <= p.x + kTol);
      if (on_edge || k != run) {
        state = semantic.locate_all(p).empty() ? 0 : 1;
        run = on_edge ? static_cast<std::size_t>(-1) : k;
      }
      passable[f.index(c, r)] = state;
    }
  }
}

/// MapData built in code skips the loader's check of the grid sizes (io::read_map),
/// so it is repeated here before an intersection's three layers are allocated.
void check_cells(const MapData& data, const AreaData& a, const Bounds2& box, double cells,
                 double res) {
  if (cells <= static_cast<double>(io::limits::kMaxRasterCells)) return;
  throw MapError(data.semantic_file, a.feature_index, a.id,
                 "intersection of " + std::to_string(box.max_x - box.min_x) + " m x " +
                     std::to_string(box.max_y - box.min_y) + " m needs " + std::to_string(cells) +
                     " potential-map cells at grid_resolution " + std::to_string(res) +
                     " m; more than " + io::limits::power_text(io::limits::kMaxRasterCells));
}

/// Cell (c, r) of f is clear when the static cells under it are free: then every
/// point of its square keeps the clearance the static layer guarantees. On an
/// aligned grid that is the one static cell at its centre.
bool cell_clear(const StaticLayer& layer, const GridFrame& f, bool aligned, int c, int r) {
  if (aligned) return layer.at(f.cell_centre(c, r)) == StaticCell::kFree;
  const double x0 = f.origin.x + c * f.resolution, y0 = f.origin.y + r * f.resolution;
  return layer.box_free({x0, y0, x0 + f.resolution, y0 + f.resolution});
}

}  // namespace

std::uint16_t quantised_potential(double d2, double sigma) {
  const double v = (1.0 - std::exp(-d2 / (2.0 * sigma * sigma))) * kPotentialScale;
  // v is in [0, kPotentialScale]: adding 0.5 and truncating rounds half up, without
  // llround's cost (a tenth of the builder's time).
  return static_cast<std::uint16_t>(std::min(v + 0.5, double{kPotentialScale}));
}

std::vector<PotentialMap> build_potential_maps(const MapData& data, const MapOptions& map_options,
                                               const StaticLayer& static_layer,
                                               const SemanticMap& semantic,
                                               const RoadNetwork& network,
                                               const PotentialMapOptions& options) {
  std::vector<PotentialMap> out;
  const double res = map_options.grid_resolution;
  const double sigma = map_options.potential_sigma;
  const double reach = kSaturationSigmas * sigma;
  std::vector<Segment> near;           // reused across grids
  std::vector<std::uint8_t> passable;  // reused across grids
  const LaneBuckets buckets(network.lanes(), 8.0);
  for (std::size_t ai = 0; ai < data.areas.size(); ++ai) {
    const AreaData& a = data.areas[ai];
    if (a.kind != AreaKind::kIntersection) continue;
    Bounds2 box;
    for (const PolygonData& poly : a.polygons)
      for (const Point2& p : poly.outer) box.extend(p);
    if (box.empty()) continue;
    GridFrame f;
    f.resolution = res;
    // Cell edges on multiples of res from the static layer's origin when it has the
    // same resolution (then every grid cell is exactly one static cell and the grid
    // search, the planner's checks and the fallback grid agree cell for cell), else
    // from (0, 0). The 1e-9 slack keeps a bound that is already on a multiple
    // (6.0 / 0.05 = 120.00000000000001) from gaining a cell.
    const GridFrame& sg = static_layer.frame();
    const bool aligned = std::abs(sg.resolution - res) <= 1e-12 * res;
    const double ax = aligned ? sg.origin.x : 0.0, ay = aligned ? sg.origin.y : 0.0;
    const long c0 = static_cast<long>(std::floor((box.min_x - options.margin - ax) / res + 1e-9));
    const long r0 = static_cast<long>(std::floor((box.min_y - options.margin - ay) / res + 1e-9));
    const long c1 = static_cast<long>(std::ceil((box.max_x + options.margin - ax) / res - 1e-9));
    const long r1 = static_cast<long>(std::ceil((box.max_y + options.margin - ay) / res - 1e-9));
    check_cells(data, a, box, static_cast<double>(std::max(c1 - c0, 1L)) * std::max(r1 - r0, 1L),
                res);
    f.width = static_cast<int>(std::max(c1 - c0, 1L));
    f.height = static_cast<int>(std::max(r1 - r0, 1L));
    f.origin = {ax + c0 * res, ay + r0 * res};
    const std::size_t n = static_cast<std::size_t>(f.width) * f.height;
    PotentialMap m = PotentialMapAccess::make(ai, a.id, f);
    std::vector<std::uint16_t>& static_cells = PotentialMapAccess::static_layer(m);
    std::vector<std::uint16_t>& semantic_cells = PotentialMapAccess::semantic_layer(m);
    std::vector<std::uint16_t>& combined_cells = PotentialMapAccess::combined(m);
    static_cells.assign(n, 0);
    semantic_cells.assign(n, 0);
    combined_cells.assign(n, 0);

    // Lanes that can come within 6 sigma of a cell centre: those whose bounding box
    // meets the grid's box grown by 6 sigma (a superset; the exact per-cell distance
    // decides), from a bucket grid of lane boxes (a scan of every lane per grid would
    // make a garage of 10^5 lanes and 10^3 intersections quadratic).
    const double gx0 = f.origin.x - reach, gy0 = f.origin.y - reach;
    const double gx1 = f.origin.x + f.width * res + reach,
                 gy1 = f.origin.y + f.height * res + reach;
    near.clear();
    for (std::size_t li : buckets.query(gx0, gy0, gx1, gy1)) {
      const Lane& l = network.lanes()[li];
      if (std::max(l.start.x, l.end.x) < gx0 || std::min(l.start.x, l.end.x) > gx1 ||
          std::max(l.start.y, l.end.y) < gy0 || std::min(l.start.y, l.end.y) > gy1)
        continue;
      const double dx = l.end.x - l.start.x, dy = l.end.y - l.start.y;
      const double len2 = dx * dx + dy * dy;
      near.push_back({l.start.x, l.start.y, dx, dy, len2 > 0 ? 1.0 / len2 : 0.0});
    }

    fill_passable_mask(f, semantic, edges_near(data, f), passable);
    fill_semantic_layer(f, near, passable, sigma, reach, semantic_cells);
    for (int r = 0; r < f.height; ++r) {
      for (int c = 0; c < f.width; ++c) {
        const std::size_t i = f.index(c, r);
        const std::uint16_t st = cell_clear(static_layer, f, aligned, c, r) ? 0 : kLethal;
        static_cells[i] = st;
        combined_cells[i] = std::max(st, semantic_cells[i]);
      }
    }
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace laneplan::detail
