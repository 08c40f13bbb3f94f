// The drivable reference line (PlannerOptions::min_turn_radius): the planned
// path rebuilt from arcs of at least the radius and straight pieces through
// poses along it, the cheapest such chain by dynamic programming over those
// poses (docs/planning.md, "Drivable reference line").
#pragma once

#include <functional>
#include <vector>

#include "laneplan/planner.hpp"
#include "plan/smoothing.hpp"

namespace laneplan::detail {

/// True when p lies inside a passable area of the map.
using PointTest = std::function<bool(Point2)>;

struct DrivableQuery {
  double radius = 0.0;      ///< > 0, metres
  double spacing = 0.1;     ///< output point distance on straight pieces
  double max_offset = 0.3;  ///< a curve may leave the planned path by max(this, 2 radius)
  Pose2 start, goal;        ///< their theta is met when the flag says so
  bool start_heading = false;
  bool goal_heading = false;
  SegmentTest free;
  PointTest passable;
};

struct DrivableLine {
  Path path;
  /// For every index of `joints` given, the output index of the same point.
  std::vector<std::size_t> joints;
  std::vector<PlanWarning> warnings;
  TurnInPlace turn_in_place;  ///< left where no curve meets a given heading
};

/// The drivable line along `raw` (the whole planned path, every leg). `joints`
/// are raw indices the line must pass through (the via-points), each with a
/// heading of its choice. Every curve lies on `free` segments and `passable`
/// points and within max(max_offset, 2 radius) of the raw path; where none does,
/// the raw geometry between two poses is kept, with a warning.
DrivableLine drivable_line(const Path& raw, const std::vector<std::size_t>& joints,
                           const DrivableQuery& q);

}  // namespace laneplan::detail
