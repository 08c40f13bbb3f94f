// Access inside an intersection: candidates from the crossing fields, their grid
// paths, and the direct path between two points of one intersection.
#include "plan/intersection_access.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry.hpp"
#include "grid/grid_cache.hpp"
#include "grid/grid_path.hpp"
#include "grid/grid_search.hpp"
#include "map/map_impl.hpp"
#include "map/potential_map_access.hpp"

namespace laneplan::detail {

int intersection_index(const Map& map, Point2 p) {
  const auto a = map.locate(p);
  if (!a || a->kind != AreaKind::kIntersection) return -1;
  const MapImpl& m = impl_of(map);
  const Intersection* x = m.intersection_at(a->index);
  if (!x || !x->potential) return -1;
  return static_cast<int>(x - m.intersections.data());
}

namespace {
template <typename Grid>
double offset_on(const Grid& grid, std::int32_t cell, Point2 p, double weight) {
  const GridFrame& f = frame_of(grid);
  const Point2 centre = f.cell_centre(cell % f.width, cell / f.width);
  const double cost = segment_cost(grid, p, centre, weight);
  return cost < std::numeric_limits<double>::infinity() ? cost : distance(p, centre);
}
}  // namespace

double centre_offset(const PotentialMap& pm, std::int32_t cell, Point2 p, double weight) {
  return offset_on(pm, cell, p, weight);
}

double centre_offset(const TiledGrid& grid, std::int32_t cell, Point2 p, double weight) {
  return offset_on(grid, cell, p, weight);
}

std::function<bool(Point2, Point2)> query_free(const QueryLimits& q) {
  return [&q](Point2 a, Point2 b) { return q.segment_free(a, b); };
}

std::int32_t access_cell(const QueryLimits& q, int x, Point2 p) {
  const PotentialMap& pm = q.intersection_grid(x);
  const std::int32_t own = cell_of(pm, p);
  const std::vector<std::uint16_t>& combined = combined_cells(pm);
  if (own < 0 || combined[own] != kLethal) return own;
  // p keeps robot_radius exactly in a cell made lethal for an obstacle
  // polygon's square (or a blocked area's): the nearest passable centre within
  // two cells that p reaches by a free segment, lowest index on a tie.
  const GridFrame& f = pm.frame();
  const int c0 = own % f.width, r0 = own / f.width;
  std::int32_t best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (int r = std::max(0, r0 - 2); r <= std::min(f.height - 1, r0 + 2); ++r)
    for (int c = std::max(0, c0 - 2); c <= std::min(f.width - 1, c0 + 2); ++c) {
      const std::int32_t i = r * f.width + c;
      if (combined[i] == kLethal) continue;
      const Point2 centre = f.cell_centre(c, r);
      const double d = distance(p, centre);
      if (d < best_d && q.segment_free(p, centre)) {
        best = i;
        best_d = d;
      }
    }
  return best;
}

namespace {

/// The cost of the straight segment ab inside intersection grid pm when it is in
/// line of sight (passable on pm, obstacle-free for the query), +inf otherwise.
double sight_cost(const QueryLimits& q, const PotentialMap& pm, Point2 a, Point2 b) {
  const double cost = segment_cost(pm, a, b, q.map().options().potential_weight);
  return cost < kInf && q.segment_free(a, b) ? cost : kInf;
}

/// The direction an access path from p arrives at its crossing: along the lane for
/// a start (it drives on), against it for a goal (whose path, reversed, leaves it).
Point2 arrival(const Lane& lane, End end) {
  const Point2 dir{std::cos(lane.heading), std::sin(lane.heading)};
  return end == End::kStart ? dir : Point2{-dir.x, -dir.y};
}

/// A straight candidate's path from p to its crossing: the segment, blended into
/// the lane where the blend costs no more than the grid path (c.budget).
std::vector<Point2> straight_access(const QueryLimits& q, const PotentialMap& pm, Point2 p,
                                    const Candidate& c, End end) {
  return blend_into(pm, {p, c.match}, arrival(q.map().lane(c.lane), end),
                    q.map().options().potential_weight, c.budget, query_free(q));
}

/// The cells from p's cell to the crossing of candidate c, p's first.
std::vector<std::int32_t> access_cells(const QueryLimits& q, Point2 p, int x, const Candidate& c) {
  const auto i = static_cast<std::size_t>(x);
  const PotentialMap& pm = q.intersection_grid(x);
  const CrossingField& f = grids_of(q.map()).fields(i).fields[c.field];
  const StepCosts steps(q.map().options().potential_weight);
  const std::int32_t cell = access_cell(q, x, p);
  if (!q.grid_changed(x)) return descend_field(pm, steps, f.cost, cell);
  std::vector<std::int32_t> cells = descend_field(pm, steps, q.point_field(x, cell), f.cell);
  std::reverse(cells.begin(), cells.end());
  return cells;
}

/// A grid candidate's path as driven, from p towards its crossing: the cells down
/// the field, shortened, and blended into the lane where the blend costs no more
/// than the staircase (grid/grid_path.hpp).
std::vector<Point2> grid_access(const QueryLimits& q, Point2 p, int x, const Candidate& c,
                                End end) {
  const PotentialMap& pm = q.intersection_grid(x);
  const double w = q.map().options().potential_weight;
  const std::vector<std::int32_t> cells = access_cells(q, p, x, c);
  const auto free = query_free(q);
  const double budget = polyline_cost(pm, staircase(pm, cells, p, c.match), w);
  std::vector<Point2> poly = smooth_cells(pm, cells, p, c.match, w, free);
  return blend_into(pm, poly, arrival(q.map().lane(c.lane), end), w, budget, free);
}

/// PlannerOptions::line_of_sight: a crossing in sight is reached by the segment
/// (blended within the grid path's cost) where that is cheaper, and then costs
/// exactly the path access_polyline gives. A crossing out of sight keeps the grid's
/// cost: its shortened path depends on which of the equal-cost staircases a field
/// gives, and that changes with blocked areas anywhere on the grid.
void line_of_sight(const QueryLimits& q, const PotentialMap& pm, Point2 p, End end,
                   Candidate& cand) {
  if (!(sight_cost(q, pm, p, cand.match) < cand.grid)) return;
  cand.straight = true;
  cand.budget = cand.grid;
  cand.grid =
      polyline_cost(pm, straight_access(q, pm, p, cand, end), q.map().options().potential_weight);
}

/// The crossings of `want` kind the query may use, with their grid cost from p's
/// cell: from each crossing's stored field, or under blocked areas from the one
/// field of p's cell on the query's grid (the same number: steps are symmetric).
template <typename CostAt>
void add_crossings(const QueryLimits& q, const PlannerOptions& o, Point2 p, std::int32_t cell,
                   int x, End end, const CostAt& cost_at, std::vector<Candidate>& out) {
  const Map& map = q.map();
  const Intersection& record = impl_of(map).intersections[static_cast<std::size_t>(x)];
  const PotentialMap& pm = q.intersection_grid(x);
  const IntersectionFields& fields = grids_of(map).fields(static_cast<std::size_t>(x));
  const double unit = metres_per_unit(pm.frame().resolution);
  const double w = map.options().potential_weight;
  const double own = centre_offset(pm, cell, p, w);  // the same for every crossing
  const CrossingKind want = end == End::kStart ? CrossingKind::kExit : CrossingKind::kEntry;
  constexpr std::uint32_t kMax32 = std::numeric_limits<std::uint32_t>::max();
  for (std::size_t k = 0; k < record.crossings.crossings.size(); ++k) {
    const BoundaryCrossing& c = record.crossings.crossings[k];
    const CrossingField& f = fields.fields[k];
    if (c.kind != want || !c.usable || f.cost.empty() || !q.usable(c.lane)) continue;
    const std::uint32_t units = cost_at(f, cell);
    if (units == kMax32) continue;
    const Lane& l = map.lane(c.lane);
    Candidate cand;
    cand.lane = c.lane;
    cand.t = c.t;
    cand.match = c.point;
    cand.field = static_cast<int>(k);
    cand.grid = units * unit + own + centre_offset(pm, f.cell, c.point, w);
    if (o.line_of_sight) line_of_sight(q, pm, p, end, cand);
    cand.cut = o.intersection_mode == IntersectionMode::kExact ? cand.grid : 0.0;
    cand.cost = end == End::kStart ? cand.cut + (1 - c.t) * l.cost : c.t * l.cost + cand.cut;
    out.push_back(cand);
  }
}

}  // namespace

std::vector<Candidate> intersection_candidates(const QueryLimits& q, const PlannerOptions& o,
                                               Point2 p, int x, End end) {
  std::vector<Candidate> out;
  const std::int32_t cell = access_cell(q, x, p);
  if (cell < 0) return out;
  if (!q.grid_changed(x)) {
    add_crossings(
        q, o, p, cell, x, end, [](const CrossingField& f, std::int32_t at) { return f.cost[at]; },
        out);
    return out;
  }
  const std::vector<std::uint32_t>& field = q.point_field(x, cell);
  add_crossings(
      q, o, p, cell, x, end,
      [&field](const CrossingField& f, std::int32_t) {
        return f.cell < 0 ? std::numeric_limits<std::uint32_t>::max() : field[f.cell];
      },
      out);
  return out;
}

/// The smoothed grid path between p and a crossing of intersection x, in
/// travel order (p first for a start, the crossing first for a goal), joined to
/// the lane without a kink where the budget allows (grid/grid_path.hpp).
std::vector<Point2> access_polyline(const QueryLimits& q, Point2 p, int x, const Candidate& c,
                                    End end) {
  const PotentialMap& pm = q.intersection_grid(x);
  if (c.straight) {
    std::vector<Point2> poly = straight_access(q, pm, p, c, end);
    if (end == End::kGoal) std::reverse(poly.begin(), poly.end());
    return poly;
  }
  // From p towards the crossing; a goal's path is the reverse, arriving at p
  // after leaving the lane: blended against the lane, then turned.
  std::vector<Point2> poly = grid_access(q, p, x, c, end);
  if (end == End::kGoal) std::reverse(poly.begin(), poly.end());
  return poly;
}

DirectPath direct_path(const QueryLimits& q, int x, Point2 a, Point2 b, bool line_of_sight) {
  const PotentialMap& pm = q.intersection_grid(x);
  const std::int32_t ca = access_cell(q, x, a), cb = access_cell(q, x, b);
  DirectPath out;
  if (ca < 0 || cb < 0) return out;
  GridSearchOptions gopt;
  gopt.weight = q.map().options().potential_weight;
  const double unit = metres_per_unit(pm.frame().resolution);
  const double offsets =
      centre_offset(pm, ca, a, gopt.weight) + centre_offset(pm, cb, b, gopt.weight);
  // In sight, the segment is the path unless the grid is cheaper: the search
  // gives up beyond its cost (one unit over, so that rounding never prunes a
  // grid path that would win).
  const double straight = line_of_sight ? sight_cost(q, pm, a, b) : kInf;
  if (straight < kInf)
    gopt.max_cost =
        static_cast<GridCost>(std::max(0.0, std::ceil((straight - offsets) / unit))) + 1;
  GridPath gp = grid_path(pm, ca, cb, gopt);
  out.cells = std::move(gp.cells);
  if (!out.cells.empty()) out.cost = static_cast<double>(gp.cost) * unit + offsets;
  out.straight = straight < kInf && straight <= out.cost;
  if (out.straight) out.cost = straight;
  return out;
}

std::vector<Point2> direct_polyline(const QueryLimits& q, int x, const DirectPath& path, Point2 a,
                                    Point2 b) {
  if (path.straight) return {a, b};
  const PotentialMap& pm = q.intersection_grid(x);
  return smooth_cells(pm, path.cells, a, b, q.map().options().potential_weight, query_free(q));
}

}  // namespace laneplan::detail
