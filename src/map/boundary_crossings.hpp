// Boundary crossings: where the two-node lanes cross or reach the boundary of
// each intersection area (docs/design.md §3.7). Computed once in Map::build;
// the planner takes the exits as candidates for a start inside an
// intersection and the entries for a goal. The CGAL types stay in the .cpp.
//
// The rule, per intersection area A (all its polygons, holes included) and
// per lane (usable or not; `usable` is recorded so the planner can skip):
//
//  * "Inside A" means inside one of its polygons, boundary included (a point
//    in a hole is outside, a point on a hole's boundary is inside). A point
//    within kBoundaryTolerance of the boundary counts as on it.
//  * Candidates are the points where the lane segment meets the boundary:
//    proper crossings, touches, the ends of a part that runs along an edge,
//    and the lane's own end points when they lie on the boundary. Candidates
//    closer than kMergeTolerance along the lane are one point.
//  * Each candidate at parameter t (point = start + t (end - start)) is
//    classified by the side of the lane just before and just after it (the
//    limit of t - eps and t + eps; in practice the midpoint of the stretch to
//    the neighbouring candidate, or the segment end). Before outside, after
//    inside: entry. Before inside, after outside: exit. Same side (a tangent
//    touch, e.g. at a corner): no crossing.
//  * At t = 0 and t = 1 "before" and "after" are clamped to the segment (the
//    point itself, which is on the boundary, hence inside), except between
//    consecutive pieces of one polyline, where the side is read on the
//    neighbouring piece (for a closed polyline, whose last vertex is its
//    first, the last and first pieces are neighbours too): a polyline vertex
//    on the boundary is then a single crossing (or none, if the polyline only
//    touches). It is attached to the piece that makes the transition: an
//    entry to the piece arriving from outside (t = 1 of piece k), an exit to
//    the piece leaving to the outside (t = 0 of piece k + 1).
//  * Consequences in a drawn map such as the demo garage, where a passage
//    lane ends exactly on an intersection boundary and an intersection lane
//    starts there: the passage lane has the entry (t = 1); the intersection
//    lane, travelling inside from a point inside, has none. Likewise the
//    passage lane leaving the intersection has the exit (t = 0). Lanes wholly
//    inside an intersection (turning lanes) produce no crossing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/tolerance.hpp"
#include "laneplan/map.hpp"
#include "laneplan/map_data.hpp"

namespace laneplan::detail {

/// Distance (m) within which a point counts as on a boundary: the geometry
/// tolerance (docs/design.md §3.15).
inline constexpr double kBoundaryTolerance = kLengthTolerance;
/// Distance (m) along a lane within which two candidates are one point.
inline constexpr double kMergeTolerance = kLengthTolerance;

enum class CrossingKind : std::uint8_t {
  kEntry,  ///< the lane goes from outside to inside the intersection here
  kExit,   ///< the lane goes from inside to outside here
};

struct BoundaryCrossing {
  LaneIndex lane = kNoLane;
  double t = 0.0;  ///< point = start + t (end - start), t in [0, 1]
  Point2 point;
  CrossingKind kind = CrossingKind::kEntry;
  bool usable = true;  ///< Lane::usable() of the lane
};

/// The crossings of one intersection area, sorted by lane index, then t.
struct IntersectionCrossings {
  std::size_t area = 0;  ///< index into MapData::areas
  std::string id;        ///< AreaData::id
  std::vector<BoundaryCrossing> crossings;

  std::size_t count(CrossingKind kind) const {
    std::size_t n = 0;
    for (const BoundaryCrossing& c : crossings) n += c.kind == kind ? 1 : 0;
    return n;
  }
};

/// One entry per intersection area, in MapData::areas order. `lanes` are the
/// two-node lanes of the road network (consecutive pieces of one polyline have
/// consecutive indices and the same `source`).
std::vector<IntersectionCrossings> build_boundary_crossings(const MapData& data,
                                                            const std::vector<Lane>& lanes);

}  // namespace laneplan::detail
