// Cleaning plans planned in a map's local frame (map/local_frame.hpp) and
// handed out in the map frame: options go in by -offset, results out by +offset.
#pragma once

#include <optional>

#include "laneplan/coverage.hpp"
#include "map/map_impl.hpp"

namespace laneplan::detail {

/// The path and the legs to and from the start.
void move(LaneTour& tour, Point2 by);

/// The path, the transits, and every area's cells, swaths and uncovered centres.
void move(Mission& mission, Point2 by);

/// A start moved by `by` (when there is one).
void move(std::optional<Pose2>& start, Point2 by);

/// For a planner whose map is far from the origin: `plan` run on the local
/// frame, its options' start moved in and its result moved out. Nothing near
/// the origin, where the map is its own local frame.
template <class Result, class Options>
std::optional<Result> in_local_frame(const Planner& planner, const Options& options,
                                     Result (*plan)(const Planner&, const Options&)) {
  const std::shared_ptr<const Map>& local = MapAccess::local_frame(planner.map());
  if (!local) return std::nullopt;
  const Point2 offset = impl_of(planner.map()).offset;
  Options o = options;
  move(o.start, {-offset.x, -offset.y});
  Result r = plan(Planner(local, planner.options()), o);
  move(r, offset);
  return r;
}

}  // namespace laneplan::detail
