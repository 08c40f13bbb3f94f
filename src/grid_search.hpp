// Grid search inside an intersection (DESIGN.md §3 "Case 2", issue 3): an
// 8-connected Dijkstra over the combined layer of a PotentialMap.
//
// Step cost between neighbouring passable cells u, v:
//   len(u, v) * (1 + w * (p_u + p_v) / (2 * kPotentialScale))
// with len = resolution or resolution * sqrt(2). It depends on u and v only
// through len and the sum p_u + p_v, both symmetric, so cost(u -> v) ==
// cost(v -> u) exactly, and so does every path cost read backwards (up to the
// rounding of the sum's order). A field computed from A therefore also gives the
// exact cost *to* A from any cell: the "reversed steps" search from the goal is the
// same search, and fields can be precomputed per boundary crossing (§7).
#pragma once

#include <cstdint>
#include <vector>

#include "laneplan/potential_map.hpp"
#include "laneplan/types.hpp"

namespace laneplan::detail {

struct GridSearchOptions {
  /// w of the step cost: length x (1 + w * p/p0). 0 gives plain Euclidean
  /// 8-connected lengths. Must be >= 0 (a negative weight could make steps
  /// negative and Dijkstra wrong). DEFAULT: 1
  double weight = 1.0;
};

/// The result of one search: cost-to-come from the nearest source, per cell.
struct GridField {
  /// Metres weighted by the potential; +inf where unreached or lethal.
  std::vector<double> cost;
  /// Index of the predecessor cell on a cheapest path; -1 for sources and
  /// unreached cells.
  std::vector<std::int32_t> parent;
};

/// 8-connected Dijkstra over map.combined from the given source cells (cost 0).
/// Sources that are lethal or out of range are ignored. If `targets` is not empty
/// the search stops once every passable in-range target is settled (costs of the
/// targets and of every cell settled before them are final; other cells may hold
/// upper bounds or +inf; if no target is passable and in range, only the sources are
/// set). A diagonal step may not cut the corner of a lethal cell:
/// both orthogonal neighbours it passes must be passable.
/// Throws std::invalid_argument if map.combined.size() != width * height or
/// options.weight is negative or not finite.
GridField grid_dijkstra(const PotentialMap& map, const std::vector<std::int32_t>& sources,
                        const std::vector<std::int32_t>& targets,
                        const GridSearchOptions& options = {});

/// The index of the cell containing p (cells are half-open, [x, x + res)), or -1
/// outside the grid (or for a NaN coordinate).
std::int32_t cell_of(const PotentialMap& map, Point2 p);

/// The cell path from a source to `target` by following parents, source first;
/// empty if target is out of range or unreached.
std::vector<std::int32_t> extract_cells(const GridField& field, std::int32_t target);

}  // namespace laneplan::detail
