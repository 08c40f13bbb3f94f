// Grid search on a PotentialMap (docs/design.md §3.9): a 16-connected
// Dijkstra (or A*) over the combined layer, on integer costs.
//
// Costs are integers in units of resolution / kCostScale, so that a search is
// exact and fast (a radix heap instead of a binary heap, docs/design.md §3.9), and a
// path can be read back from a stored field by comparing integers. A cell's 16
// neighbours are the 8 around it and the 8 a knight's move away (two cells one
// way, one the other): an 8-connected path's length depends on its direction by
// up to 8.2 % (at 22.5°), a 16-connected one's by up to 2.8 % (at 13.3°), so a
// turned map's grid costs move less. The step cost between neighbouring passable
// cells u, v is
//   base + round(base * w * (mean potential of the cells the step crosses) / S)
// with base = kCostScale (orthogonal), kDiagonalUnits = ceil(kCostScale sqrt 2)
// or kKnightUnits = ceil(kCostScale sqrt 5): never less than the Euclidean step
// (the planner's straight-line heuristic stays admissible). An orthogonal or
// diagonal step is charged the mean of p_u and p_v (the corner cells a diagonal
// touches carry none of its length), a knight's move the mean of its four cells
// (it runs a quarter of its length in each). The cost depends on u and v only
// through the step kind and that sum, so cost(u -> v) == cost(v -> u) exactly: a
// field computed from a cell A gives the exact cost *to* A from every cell, which
// lets Map::build store one field per boundary crossing (docs/design.md §3.9).
//
// A diagonal step may not cut the corner of a lethal cell (both orthogonal
// neighbours it passes must be passable) and a knight's move may not cross one:
// a step is open exactly when its centre-to-centre segment is (the same walk as
// segment_passable and Map::segment_free).
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/tiled_raster.hpp"
#include "laneplan/potential_map.hpp"
#include "laneplan/types.hpp"

namespace laneplan::detail {

using GridCost = std::uint64_t;
inline constexpr GridCost kUnreached = std::numeric_limits<GridCost>::max();
/// Cost units per cell edge.
inline constexpr std::uint32_t kCostScale = 4096;
/// ceil(kCostScale * sqrt(2)).
inline constexpr std::uint32_t kDiagonalUnits = 5793;
/// ceil(kCostScale * sqrt(5)): a knight's move, two cells one way and one the other.
inline constexpr std::uint32_t kKnightUnits = 9159;

/// The three kinds of step between a cell and its 16 neighbours.
enum class StepKind : int { kOrthogonal = 0, kDiagonal = 1, kKnight = 2 };

/// A whole-map grid (the fallback's): a PotentialMap's frame and its combined
/// layer in 64 x 64-cell tiles, uniform kLethal away from the free space. Cells
/// are indexed frame.index(c, r) like a PotentialMap's; the searches on it allocate
/// per-cell state only for the tiles they touch.
struct TiledGrid {
  std::string id;
  GridFrame frame;
  TiledRaster<std::uint16_t> combined;  ///< frame.width x frame.height cells
};

/// The frame of either kind of grid, for code written once for both.
inline const GridFrame& frame_of(const PotentialMap& map) { return map.frame(); }
inline const GridFrame& frame_of(const TiledGrid& map) { return map.frame; }

struct GridSearchOptions {
  /// w of the step cost: length x (1 + w * p/p0). 0 gives plain 16-connected
  /// lengths. Range: [0, 1000]. DEFAULT: 1
  double weight = 1.0;
  /// grid_path only: the search gives up (no path) once every path it has left
  /// would cost more than this, as when a cheaper way is known already.
  /// Unit: cost units. DEFAULT: kUnreached (no bound)
  GridCost max_cost = kUnreached;
};

/// The step costs of one weight, precomputed. The potential part is fixed point:
/// round(base * w * sum / (n S)) over the n cells of the step (2, a knight 4)
/// computed as (sum * per_potential + 2^31) >> 32 with per_potential =
/// llround(base * w / (n S) * 2^32), all integers (exact, symmetric, and no
/// floating point in the search's inner loop).
struct StepCosts {
  std::uint32_t base[3] = {kCostScale, kDiagonalUnits, kKnightUnits};  ///< by StepKind
  std::uint64_t per_potential[3] = {0, 0, 0};

  explicit StepCosts(double weight);
  GridCost step(StepKind kind, std::uint32_t potential_sum) const {
    const auto k = static_cast<int>(kind);
    return base[k] + ((potential_sum * per_potential[k] + (GridCost{1} << 31)) >> 32);
  }
};

/// Metres per cost unit on a map of this resolution.
inline double metres_per_unit(double resolution) { return resolution / kCostScale; }

/// The result of one search.
struct GridField {
  /// Cost-to-come from the nearest source, in units; kUnreached where unreached
  /// or lethal.
  std::vector<GridCost> cost;
  /// Predecessor on a cheapest path; -1 for sources and unreached cells.
  std::vector<std::int32_t> parent;
  double unit = 0.0;  ///< metres per cost unit

  /// cost[i] in metres (weighted), +inf when unreached.
  double metres(std::int32_t i) const {
    return cost[i] == kUnreached ? std::numeric_limits<double>::infinity()
                                 : static_cast<double>(cost[i]) * unit;
  }
};

/// Dijkstra over map.combined from the given source cells (cost 0). Sources
/// that are lethal or out of range are ignored. If `targets` is not empty the
/// search stops once every passable in-range target is settled (their costs and
/// those of every cell settled before them are final; other cells may hold upper
/// bounds or kUnreached; if no target is passable and in range, only the sources
/// are set). With exactly one target and `astar`, the search is A* with the
/// 16-connected lattice distance (consistent with these step costs): the target's cost and
/// path are exact and optimal, other cells are not final.
/// Throws std::invalid_argument if map.combined.size() != width * height or the
/// weight is out of range.
GridField grid_dijkstra(const PotentialMap& map, const std::vector<std::int32_t>& sources,
                        const std::vector<std::int32_t>& targets,
                        const GridSearchOptions& options = {}, bool astar = false);

/// The full cost field of one source, as 32-bit units (saturated at
/// UINT32_MAX, which also marks unreached cells): what Map::build stores per
/// boundary crossing. Empty if the source is lethal or out of range.
std::vector<std::uint32_t> grid_field32(const PotentialMap& map, std::int32_t source,
                                        const GridSearchOptions& options = {});

/// A cheapest path between two cells and its cost.
struct GridPath {
  std::vector<std::int32_t> cells;  ///< from first to last; empty when unreachable
  GridCost cost = kUnreached;       ///< units
};

/// The cheapest path from `from` to `to` by A* (lattice distance heuristic; none
/// when it would cost more than options.max_cost), with 32-bit
/// costs and no parent array when the costs fit (a third of grid_dijkstra's
/// memory on a whole-map grid). Same cost as grid_dijkstra(map, {from}, {to});
/// among equal-cost paths it may pick another.
GridPath grid_path(const PotentialMap& map, std::int32_t from, std::int32_t to,
                   const GridSearchOptions& options = {});
/// The same on a tiled grid: same cost and same cells as on its dense copy.
GridPath grid_path(const TiledGrid& map, std::int32_t from, std::int32_t to,
                   const GridSearchOptions& options = {});

/// The index of the cell containing p (cells are half-open, [x, x + res)), or -1
/// outside the grid (or for a NaN coordinate).
std::int32_t cell_of(const PotentialMap& map, Point2 p);
std::int32_t cell_of(const TiledGrid& map, Point2 p);

/// The cell path from a source to `target` by following parents, source first;
/// empty if target is out of range or unreached.
std::vector<std::int32_t> extract_cells(const GridField& field, std::int32_t target);

/// The cell path from `from` down a stored field to its source (cost 0), `from`
/// first: at each cell the first neighbour (orthogonal, diagonal, knight, fixed
/// order) whose cost plus the step equals the cell's cost. Empty if `from` is
/// unreached or the field does not fit the map.
std::vector<std::int32_t> descend_field(const PotentialMap& map, const StepCosts& steps,
                                        const std::vector<std::uint32_t>& field, std::int32_t from);

/// True when both end points and every cell the closed segment ab touches (a
/// corner crossing touches both side cells) lie in the grid and are passable.
bool segment_passable(const PotentialMap& map, Point2 a, Point2 b);
bool segment_passable(const TiledGrid& map, Point2 a, Point2 b);

/// The continuous counterpart of a grid path's cost: the integral of
/// (1 + w p/p0) along ab, p read per cell, in metres. ab must be passable.
double segment_cost(const PotentialMap& map, Point2 a, Point2 b, double weight);
double segment_cost(const TiledGrid& map, Point2 a, Point2 b, double weight);

}  // namespace laneplan::detail
