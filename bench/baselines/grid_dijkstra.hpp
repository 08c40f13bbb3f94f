// The two grid baselines of Sec. IV: "Dijkstra" (free-space grid Dijkstra) and
// "Dijkstra-in-SS" (the same grid plus a cost for the distance to the road network).
// Both search the static layer of the map at its own resolution (0.05 m on the demo
// garage), 8-connected, StaticCell::kFree cells only.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "baselines/common.hpp"
#include "baselines/lane_distance.hpp"
#include "laneplan/map.hpp"

namespace laneplan::baselines {

/// Dijkstra on the static layer grid: the engine of both grid baselines and of the
/// obstacle heuristic of hybrid A*. Moves: 8 neighbours; only StaticCell::kFree cells are entered;
/// a diagonal move needs both orthogonal neighbours free (no corner cutting past a
/// non-free cell). Step cost = step length x (1 + (f(a) + f(b)) / 2), f = per-cell
/// extra factor (0 everywhere for plain Dijkstra); averaging the two cells keeps the
/// cost symmetric, so a search from the goal gives the cost to the goal.
/// Binary heap with lazy deletion; the buffers are reused from query to query.
/// Costs are floats (relative error ~1e-7 a step, far below the 1 % a test allows) so
/// that a heap entry is one 64-bit integer: float bits of the cost, then the cell
/// (the bits of non-negative floats order like the floats).
class GridSearch {
 public:
  /// extra: one factor per cell (row-major, static layer size) or empty for none.
  explicit GridSearch(const Map& map, std::vector<float> extra = {});
  /// On any grid (e.g. a coarser copy of the static layer): is_free(col, row) tells
  /// the StaticCell::kFree cells, and is called here only.
  GridSearch(const GridFrame& grid, const std::function<bool(int, int)>& is_free,
             std::vector<float> extra = {});

  const GridFrame& grid() const { return grid_; }
  /// Cell index of p, or -1 outside the grid.
  std::int64_t cell_of(Point2 p) const;
  Point2 centre(std::int64_t cell) const;
  bool free_cell(std::int64_t cell) const { return cell >= 0 && free_[cell] != 0; }

  /// Runs from source until target is settled (target < 0: until the queue is empty).
  /// Returns true when the target was reached (always true when target < 0).
  bool run(std::int64_t source, std::int64_t target);
  /// Cost from the source of the last run; +inf when not reached.
  double cost(std::int64_t cell) const { return dist_[cell]; }
  /// Cells from source to target of the last run (target must have been reached).
  std::vector<std::int64_t> trace(std::int64_t target) const;
  /// Cells settled by the last run.
  std::size_t settled() const { return settled_; }

 private:
  GridFrame grid_;
  std::vector<std::uint8_t> free_;   ///< 1 for StaticCell::kFree cells
  std::vector<std::uint8_t> moves_;  ///< bit k: move k allowed from this cell
  std::vector<float> extra_;
  std::int64_t offset_[8] = {};
  float step_[8] = {};
  std::vector<float> dist_;
  std::vector<std::uint8_t> from_;  ///< move that reached the cell
  std::vector<std::uint64_t> heap_;
  std::size_t settled_ = 0;
};

/// "dijkstra": shortest path on the free grid, step cost = Euclidean step length.
class DijkstraPlanner : public BaselinePlanner {
 public:
  explicit DijkstraPlanner(std::shared_ptr<const Map> map);
  const char* name() const override { return "dijkstra"; }
  /// The cell-centre polyline, with the exact start and goal at its ends, densified
  /// to 0.1 m. Start or goal not on a StaticCell::kFree cell: kInvalidStart / kInvalidGoal.
  PlanOutput plan(const Pose2& start, const Pose2& goal) override;

 protected:
  DijkstraPlanner(std::shared_ptr<const Map> map, std::vector<float> extra);

 private:
  std::shared_ptr<const Map> map_;
  GridSearch search_;
};

struct DijkstraSsOptions {
  /// w_ss: weight of the road-network term; a cell at d_max or farther from every
  /// lane costs (1 + w_ss) times its length. Range: [0, inf). DEFAULT: 1
  double weight = 1.0;
  /// d_max: distance to the nearest lane where the term saturates. Unit: metres.
  /// Range: (0, inf). DEFAULT: 2
  double d_max = 2.0;
};

/// "dijkstra_ss": step cost = len x (1 + w_ss min(d, d_max) / d_max), with d the exact
/// distance from the cell centre to the nearest lane (averaged over the two cells of
/// the step). The distances are computed once, at construction.
class DijkstraSsPlanner : public DijkstraPlanner {
 public:
  /// field: a precomputed lane distance field with band >= d_max, or null to compute
  /// one here.
  DijkstraSsPlanner(std::shared_ptr<const Map> map, DijkstraSsOptions options = {},
                    std::shared_ptr<const LaneDistanceField> field = nullptr);
  const char* name() const override { return "dijkstra_ss"; }
  const DijkstraSsOptions& options() const { return options_; }

 private:
  DijkstraSsOptions options_;
};

/// The per-cell factor of DijkstraSsPlanner: w_ss min(d, d_max) / d_max.
std::vector<float> ss_factors(const LaneDistanceField& field, const DijkstraSsOptions& options);

}  // namespace laneplan::baselines
