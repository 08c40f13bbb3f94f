// The limits of one query (PlanRequest::closed_lanes and ::blocked): which lanes
// and connection gaps it may travel, which straight segments are clear, and the
// grids with the blocked cells lethal. The Map is not changed: a QueryLimits
// lives for one plan() on one thread and makes its grid copies on first use.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "grid/grid_search.hpp"
#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"
#include "laneplan/potential_map.hpp"

namespace laneplan::detail {

/// A blocked area of a request and its bounding box.
struct BlockedArea {
  Ring ring;
  Bounds2 box;
};

class QueryLimits {
 public:
  /// No closures and no blocked areas: the map's own lanes and grids.
  explicit QueryLimits(const Map& map);
  /// Throws UsageError naming an unknown lane id. `blocked` must have passed
  /// validate_blocked.
  QueryLimits(const Map& map, const std::vector<std::string>& closed_lanes,
              const std::vector<Ring>& blocked);
  ~QueryLimits();
  QueryLimits(const QueryLimits&) = delete;
  QueryLimits& operator=(const QueryLimits&) = delete;

  const Map& map() const { return map_; }
  /// True when the query adds nothing to the map (the fast path).
  bool none() const { return closed_.empty() && blocks_.empty(); }
  bool has_blocks() const { return !blocks_.empty(); }

  /// The map allows lane i and the query neither closes nor blocks it.
  bool usable(LaneIndex i) const;
  /// The connection gap from the end of lane `from` to the start of lane `to`
  /// is clear of the blocked areas (the map's own check is in its graph).
  bool gap_open(LaneIndex from, LaneIndex to) const;
  /// Map::segment_free, and ab stays farther than robot_radius from every
  /// blocked area.
  bool segment_free(Point2 a, Point2 b) const;
  /// The index of a blocked area p lies within robot_radius of, or -1.
  int blocked_at(Point2 p) const;

  /// The potential map of intersection x (an index into the map's
  /// intersections) for this query: the map's own, or a copy (only `combined`)
  /// with every cell whose centre is within robot_radius + half a cell diagonal
  /// of a blocked area lethal, so a step between two passable cell centres stays
  /// clear of the inflated area.
  const PotentialMap& intersection_grid(int x) const;
  /// True when a blocked area reaches intersection x's grid.
  bool grid_changed(int x) const;
  /// The whole-map fallback grid for this query, by the same rule.
  const TiledGrid& fallback_grid() const;
  bool fallback_changed() const { return has_blocks(); }
  /// grid_field32 from `cell` on intersection_grid(x): the exact cost between
  /// the cell and every cell, both ways (the step costs are symmetric). Kept for
  /// the last cells asked (a query asks for its start's and its goal's).
  const std::vector<std::uint32_t>& point_field(int x, std::int32_t cell) const;

 private:
  void close_lanes(const std::vector<std::string>& ids);
  void block_lanes(const BlockedArea& area);

  const Map& map_;
  double clearance_;          ///< robot_radius
  std::vector<char> closed_;  ///< per lane; empty when the query closes none
  std::vector<std::pair<LaneIndex, LaneIndex>> blocked_gaps_;  ///< sorted
  std::vector<BlockedArea> blocks_;
  struct Cache;
  Cache& cache() const;  ///< made on first use: an open query allocates nothing
  mutable std::unique_ptr<Cache> cache_;
};

}  // namespace laneplan::detail
