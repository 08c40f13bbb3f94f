// Closures and blocked areas of one query: the lane mask, the segment test and
// the grid copies with the blocked cells lethal (docs/planning.md, "Requests").
#include "plan/query_limits.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

#include "core/geometry.hpp"
#include "grid/grid_cache.hpp"
#include "grid/grid_search.hpp"
#include "laneplan/error.hpp"
#include "map/map_impl.hpp"
#include "map/potential_map_access.hpp"

namespace laneplan::detail {

namespace {

/// True when segment ab comes within d of the area (inside included).
bool segment_near(const BlockedArea& area, Point2 a, Point2 b, double d) {
  const Bounds2& box = area.box;
  if (std::max(a.x, b.x) < box.min_x - d || std::min(a.x, b.x) > box.max_x + d ||
      std::max(a.y, b.y) < box.min_y - d || std::min(a.y, b.y) > box.max_y + d)
    return false;
  if (inside(area.ring, a) || inside(area.ring, b)) return true;
  const Ring& r = area.ring;
  for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++)
    if (std::sqrt(segment_segment_distance2(a, b, r[j], r[i])) <= d) return true;
  return false;
}

Bounds2 box_of(const Ring& ring) {
  Bounds2 b;
  for (const Point2& p : ring) b.extend(p);
  return b;
}

/// Marks lethal every cell of g whose centre is inside the area or within d of
/// its boundary: the inside by rows (even-odd crossings at the centre line),
/// the boundary edge by edge over each edge's box.
void set_lethal(PotentialMap& g, int c, int r) {
  PotentialMapAccess::combined(g)[g.frame().index(c, r)] = kLethal;
}
void set_lethal(TiledGrid& g, int c, int r) { g.combined.set(c, r, kLethal); }

template <typename Grid>
void mark_cells(Grid& g, const BlockedArea& area, double d) {
  const GridFrame& f = frame_of(g);
  const double res = f.resolution;
  // Clamped to [-1, size] before the cast: a polygon may reach far past the grid
  // (validate_blocked allows |x|, |y| up to 1e9 m, 2e10 cells of 0.05 m), where
  // the cell index overflowed an int.
  // The callers clamp to [0, size - 1], so only the overflow changes.
  auto cell_of = [&](double v, double origin, int size) {
    const double c = std::floor((v - origin) / res);
    return c >= -1.0 ? static_cast<int>(std::min(c, static_cast<double>(size))) : -1;
  };
  auto col_of = [&](double x) { return cell_of(x, f.origin.x, f.width); };
  auto row_of = [&](double y) { return cell_of(y, f.origin.y, f.height); };
  auto mark_near = [&](Point2 a, Point2 b) {
    const int c0 = std::max(0, col_of(std::min(a.x, b.x) - d));
    const int c1 = std::min(f.width - 1, col_of(std::max(a.x, b.x) + d));
    const int r0 = std::max(0, row_of(std::min(a.y, b.y) - d));
    const int r1 = std::min(f.height - 1, row_of(std::max(a.y, b.y) + d));
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c)
        if (point_segment_distance(f.cell_centre(c, r), a, b) <= d) set_lethal(g, c, r);
  };
  const Ring& ring = area.ring;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
    mark_near(ring[j], ring[i]);
  const int r0 = std::max(0, row_of(area.box.min_y)),
            r1 = std::min(f.height - 1, row_of(area.box.max_y));
  std::vector<double> xs;
  for (int r = r0; r <= r1; ++r) {
    const double y = f.cell_centre(0, r).y;
    xs.clear();
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
      const Point2 a = ring[i], b = ring[j];
      if ((a.y > y) != (b.y > y)) xs.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Centres strictly between the crossings; those on them are near the edge.
      const int c0 = std::max(0, col_of(xs[k] - 0.5 * res));
      const int c1 = std::min(f.width - 1, col_of(xs[k + 1] - 0.5 * res));
      for (int c = c0; c <= c1; ++c) {
        const double x = f.cell_centre(c, r).x;
        if (x >= xs[k] && x <= xs[k + 1]) set_lethal(g, c, r);
      }
    }
  }
}

template <typename Grid>
bool box_meets_grid(const Bounds2& box, const Grid& g, double d) {
  const GridFrame& f = frame_of(g);
  return box.max_x + d >= f.origin.x && box.min_x - d <= f.origin.x + f.width * f.resolution &&
         box.max_y + d >= f.origin.y && box.min_y - d <= f.origin.y + f.height * f.resolution;
}

/// The grid's frame and combined layer (all the searches read).
PotentialMap combined_copy(const PotentialMap& g) {
  PotentialMap out = PotentialMapAccess::make(g.area(), g.id(), g.frame());
  PotentialMapAccess::combined(out) = combined_cells(g);
  return out;
}

}  // namespace

struct QueryLimits::Cache {
  std::map<int, PotentialMap> grids;    ///< blocked intersections' copies
  std::unique_ptr<TiledGrid> fallback;  ///< the blocked query's copy
  struct Field {
    int x;
    std::int32_t cell;
    std::vector<std::uint32_t> cost;
  };
  std::deque<Field> fields;  ///< at most two; a deque keeps references valid
};

QueryLimits::QueryLimits(const Map& map) : map_(map), clearance_(map.options().robot_radius) {}

QueryLimits::Cache& QueryLimits::cache() const {
  if (!cache_) cache_ = std::make_unique<Cache>();
  return *cache_;
}

QueryLimits::QueryLimits(const Map& map, const std::vector<std::string>& closed_lanes,
                         const std::vector<Ring>& blocked)
    : QueryLimits(map) {
  close_lanes(closed_lanes);
  for (const Ring& ring : blocked) {
    blocks_.push_back({ring, box_of(ring)});
    block_lanes(blocks_.back());
  }
  std::sort(blocked_gaps_.begin(), blocked_gaps_.end());
}

QueryLimits::~QueryLimits() = default;

void QueryLimits::close_lanes(const std::vector<std::string>& ids) {
  for (const std::string& id : ids) {
    const std::vector<LaneIndex> lanes = map_.lanes_of(id);
    if (lanes.empty()) throw UsageError("closed lane \"" + id + "\": no lane feature has this id");
    if (closed_.empty()) closed_.assign(map_.lane_count(), 0);
    for (LaneIndex i : lanes) closed_[static_cast<std::size_t>(i)] = 1;
  }
}

/// Closes the lanes that come within robot_radius of the area and notes the
/// gaps that do. Every such lane or gap start lies within the area's radius
/// plus robot_radius (plus the longest gap) of its box centre.
void QueryLimits::block_lanes(const BlockedArea& area) {
  const Point2 centre{0.5 * (area.box.min_x + area.box.max_x),
                      0.5 * (area.box.min_y + area.box.max_y)};
  double radius = 0;
  for (const Point2& p : area.ring) radius = std::max(radius, distance(centre, p));
  const RoadNetwork& net = *impl_of(map_).network;
  const auto near = map_.lanes_within(centre, radius + clearance_ + net.max_gap() + 1e-9);
  for (const LaneDistance& d : near) {
    const Lane& l = map_.lanes()[static_cast<std::size_t>(d.lane)];
    if (segment_near(area, l.start, l.end, clearance_)) {
      if (closed_.empty()) closed_.assign(map_.lane_count(), 0);
      closed_[static_cast<std::size_t>(d.lane)] = 1;
    }
    for (LaneIndex j : map_.successors(d.lane))
      if (segment_near(area, l.end, map_.lanes()[static_cast<std::size_t>(j)].start, clearance_))
        blocked_gaps_.emplace_back(d.lane, j);
  }
}

bool QueryLimits::usable(LaneIndex i) const {
  const auto k = static_cast<std::size_t>(i);
  return map_.lanes()[k].usable() && (closed_.empty() || closed_[k] == 0);
}

bool QueryLimits::gap_open(LaneIndex from, LaneIndex to) const {
  return blocked_gaps_.empty() ||
         !std::binary_search(blocked_gaps_.begin(), blocked_gaps_.end(), std::make_pair(from, to));
}

bool QueryLimits::segment_free(Point2 a, Point2 b) const {
  if (!map_.segment_free(a, b)) return false;
  return std::none_of(blocks_.begin(), blocks_.end(), [&](const BlockedArea& area) {
    return segment_near(area, a, b, clearance_);
  });
}

int QueryLimits::blocked_at(Point2 p) const {
  for (std::size_t k = 0; k < blocks_.size(); ++k)
    if (segment_near(blocks_[k], p, p, clearance_)) return static_cast<int>(k);
  return -1;
}

bool QueryLimits::grid_changed(int x) const {
  const PotentialMap& g = *impl_of(map_).intersections[static_cast<std::size_t>(x)].potential;
  const double d = clearance_ + g.frame().resolution * std::sqrt(0.5);
  return std::any_of(blocks_.begin(), blocks_.end(),
                     [&](const BlockedArea& a) { return box_meets_grid(a.box, g, d); });
}

const PotentialMap& QueryLimits::intersection_grid(int x) const {
  const PotentialMap& g = *impl_of(map_).intersections[static_cast<std::size_t>(x)].potential;
  if (!grid_changed(x)) return g;
  auto it = cache().grids.find(x);
  if (it != cache().grids.end()) return it->second;
  PotentialMap copy = combined_copy(g);
  const double d = clearance_ + g.frame().resolution * std::sqrt(0.5);
  for (const BlockedArea& a : blocks_)
    if (box_meets_grid(a.box, g, d)) mark_cells(copy, a, d);
  return cache().grids.emplace(x, std::move(copy)).first->second;
}

const TiledGrid& QueryLimits::fallback_grid() const {
  const TiledGrid& g = grids_of(map_).fallback_grid();
  if (!has_blocks()) return g;
  if (!cache().fallback) {
    cache().fallback = std::make_unique<TiledGrid>(g);
    const double d = clearance_ + g.frame.resolution * std::sqrt(0.5);
    for (const BlockedArea& a : blocks_)
      if (box_meets_grid(a.box, g, d)) mark_cells(*cache().fallback, a, d);
  }
  return *cache().fallback;
}

const std::vector<std::uint32_t>& QueryLimits::point_field(int x, std::int32_t cell) const {
  const PotentialMap& g = intersection_grid(x);
  for (const Cache::Field& f : cache().fields)
    if (f.x == x && f.cell == cell) return f.cost;
  if (cache().fields.size() >= 2) cache().fields.pop_front();
  GridSearchOptions gopt;
  gopt.weight = map_.options().potential_weight;
  cache().fields.push_back({x, cell, grid_field32(g, cell, gopt)});
  return cache().fields.back().cost;
}

}  // namespace laneplan::detail

namespace laneplan {

namespace {

std::string polygon_problem(const Ring& ring) {
  using detail::cross;
  using detail::segments_meet;
  constexpr std::size_t kMaxVertices = 1000;  // the simplicity check is quadratic
  if (ring.size() < 3) return "needs at least 3 vertices, got " + std::to_string(ring.size());
  if (ring.size() > kMaxVertices)
    return "has " + std::to_string(ring.size()) + " vertices, more than " +
           std::to_string(kMaxVertices);
  for (std::size_t i = 0; i < ring.size(); ++i)
    if (!std::isfinite(ring[i].x) || !std::isfinite(ring[i].y) || std::abs(ring[i].x) > 1e9 ||
        std::abs(ring[i].y) > 1e9)
      return "vertex " + std::to_string(i) + " is not a finite point (|x|, |y| <= 1e9)";
  double area2 = 0;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) area2 += cross({0, 0}, ring[i], ring[(i + 1) % n]);
  if (!(std::abs(area2) > 0)) return "has zero area";
  for (std::size_t i = 0; i < n; ++i)
    if (ring[i] == ring[(i + 1) % n])
      return "vertex " + std::to_string((i + 1) % n) + " repeats the one before";
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 a = ring[i], b = ring[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const Point2 c = ring[j], d = ring[(j + 1) % n];
      const bool next = j == i + 1, wrap = i == 0 && j == n - 1;
      if (next || wrap) {
        // Neighbours share one vertex; they may not fold back onto each other.
        const Point2 shared = next ? b : a, p = next ? a : b, q = next ? d : c;
        const Point2 u{p.x - shared.x, p.y - shared.y}, v{q.x - shared.x, q.y - shared.y};
        if (cross({0, 0}, u, v) == 0 && u.x * v.x + u.y * v.y > 0)
          return "edges " + std::to_string(i) + " and " + std::to_string(j) + " overlap";
        continue;
      }
      if (segments_meet(a, b, c, d))
        return "edges " + std::to_string(i) + " and " + std::to_string(j) + " cross or touch";
    }
  }
  return "";
}

}  // namespace

void validate_blocked(const std::vector<Ring>& blocked) {
  // Every query tests its lanes, cuts and cells against every edge: bounded.
  constexpr std::size_t kMaxTotal = 10000;
  std::size_t total = 0;
  for (const Ring& ring : blocked) total += ring.size();
  if (total > kMaxTotal)
    throw UsageError("blocked polygons have " + std::to_string(total) +
                     " vertices in all, more than " + std::to_string(kMaxTotal));
  for (std::size_t k = 0; k < blocked.size(); ++k) {
    const std::string why = polygon_problem(blocked[k]);
    if (!why.empty()) throw UsageError("blocked polygon " + std::to_string(k) + " " + why);
  }
}

}  // namespace laneplan
