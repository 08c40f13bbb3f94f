// The local frame (docs/design.md §3.15): a map far from the origin is built and
// planned relative to one offset near its centre, so that it rounds like a map
// near the origin; points go in moved by -offset and come out moved back.
#pragma once

#include "laneplan/map_data.hpp"
#include "laneplan/types.hpp"

namespace laneplan::detail {

/// Beyond this, a map is built in its local frame. Unit: metres.
inline constexpr double kLocalFrameReach = 1e5;

/// (0, 0) when every coordinate of the data lies within kLocalFrameReach of the
/// origin (or one is not finite: the build refuses it by name); otherwise the
/// centre of its bounds rounded to whole kilometres, which every double holds
/// exactly, so that a coordinate minus it is exact where the map lies.
Point2 frame_offset(const MapData& data);

Point2 moved(Point2 p, Point2 by);

/// Every point of the ring (or polyline) moved by `by`, in place.
void move(Ring& ring, Point2 by);

/// The data with every point (lanes, rings, the occupancy origin) moved by `by`.
MapData moved(MapData data, Point2 by);

Bounds2 moved(Bounds2 b, Point2 by);

}  // namespace laneplan::detail
