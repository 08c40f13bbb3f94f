// Rigid motions of a whole map: turned, moved and mirrored copies of MapData, for
// the metamorphic tests (a plan must not depend on how the map is drawn) and for
// users who want to try a map in another frame.
#pragma once

#include "laneplan/map_data.hpp"
#include "laneplan/planner.hpp"

namespace laneplan {

/// p -> R(angle) * M * p + shift, where M mirrors x -> -x when mirror is set.
struct RigidMotion {
  /// Unit: radians. DEFAULT: 0
  double angle = 0.0;
  /// Applied after the turn. Unit: metres. DEFAULT: (0, 0)
  Point2 shift;
  /// Mirror x -> -x before the turn. DEFAULT: false
  bool mirror = false;

  Point2 apply(Point2 p) const;
  /// A pose: its position moved and its heading turned (and mirrored).
  Pose2 apply(const Pose2& p) const;
};

/// The map moved by m: lanes, areas (outer rings and holes) and obstacles. A
/// mirror reverses every ring's orientation (Map::build normalises it), never a
/// lane's direction. Throws UsageError for a map with an occupancy image, which
/// cannot be turned without resampling.
MapData transformed(const MapData& data, const RigidMotion& m);

/// The request moved by m: start, goal, via-points and blocked polygons.
PlanRequest transformed(const PlanRequest& request, const RigidMotion& m);

}  // namespace laneplan
