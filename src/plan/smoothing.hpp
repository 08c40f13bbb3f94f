// The reference line (PlannerOptions::smooth): the output points of one leg
// smoothed by a sparse least-squares problem under hard limits, and the discrete
// curvature every result reports (docs/planning.md, "Smoothing").
#pragma once

#include <functional>

#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"

namespace laneplan::detail {

/// True when the straight segment ab is clear for this query (static layer and
/// the request's blocked areas).
using SegmentTest = std::function<bool(Point2, Point2)>;

/// Where a leg meets another at a via-point: the point next to that end keeps its
/// raw position too, so the turn at the joint (which spans both legs) stays the
/// raw one and the whole path's maximum curvature stays within the raw path's.
struct LegJoints {
  bool before = false;  ///< a leg ends at this leg's first point
  bool after = false;   ///< a leg starts at this leg's last point
};

/// The points of one leg, smoothed: the first and last point unchanged, every
/// point within o.smooth_max_offset of the raw polyline, every segment passing
/// `free`, the heading of a point whose raw point runs along a lane within
/// o.smooth_max_heading of that lane's heading, the polyline no longer than the
/// raw one plus 1 %, the maximum curvature no larger than the raw one's. Where a
/// limit cannot be met the raw points are kept (the raw path meets them all).
/// theta is recomputed along the smoothed points; lane is kept from the raw point.
Path smooth_leg(const Map& map, const Path& raw, const PlannerOptions& o, const SegmentTest& free,
                LegJoints joints = {});

/// Maximum and RMS curvature of the path (PathCurvature).
PathCurvature curvature_of(const Path& path);

}  // namespace laneplan::detail
